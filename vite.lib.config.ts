import { defineConfig, type Plugin } from 'vite';
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';

// The npm package's browser entry points, one per job, as ES modules with the shaders
// inlined; dependencies stay dependencies. Chunks sit beside the entries in dist/, where
// fbx-parser.js (vite.parser.config.ts) is.
const src = (p: string) => fileURLToPath(new URL(`./src/${p}`, import.meta.url));

/**
 * The FBX parser comes from one self-contained file, dist/fbx-parser.js, for the worker
 * and for in-thread loads alike: a bundler copies it as an asset (new URL(…, import.meta.url)),
 * so an app ships FBXLoader once.
 */
function packagedParser(): Plugin {
  const parser = src('fbx/parser.ts');
  return {
    name: 'valo-packaged-parser',
    enforce: 'pre',
    load(id) {
      if (id !== parser) return null;
      return `const url = __VALO_PARSER_URL__;
export function startWorker() { return new Worker(url, { type: 'module', name: 'valo-fbx' }); }
export function loadParser() { return import(/* @vite-ignore */ url.href); }`;
    },
    // After this build's own asset handling, which would inline the file: the app's bundler is to copy it.
    renderChunk(code) {
      if (!code.includes('__VALO_PARSER_URL__')) return null;
      return { code: code.replace('__VALO_PARSER_URL__', "new URL('./fbx-parser.js', import.meta.url)"), map: null };
    },
  };
}

/**
 * The core's shaders inlined without their comments: they are most of its text, and a
 * browser compiles them, not reads them (the commented files ship in shaders/). Each
 * comment leaves its line breaks, so compile errors keep the files' line numbers.
 */
function bareShaders(): Plugin {
  const dir = fileURLToPath(new URL('./shaders/', import.meta.url));
  return {
    name: 'valo-bare-shaders',
    enforce: 'pre',
    async load(id) {
      const [path, query] = id.split('?');
      // The top of shaders/ only: the stage examples (shaders/stages/) are read as well as run.
      if (query !== 'raw' || !path!.startsWith(dir) || path!.slice(dir.length).includes('/')) return null;
      const text = (await readFile(path!, 'utf8'))
        .replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (c) => c.replace(/[^\n]/g, ''))
        .replace(/[ \t]+$/gm, '');
      return `export default ${JSON.stringify(text)};`;
    },
  };
}

export default defineConfig({
  publicDir: false,
  plugins: [packagedParser(), bareShaders()],
  build: {
    outDir: fileURLToPath(new URL('./dist', import.meta.url)),
    emptyOutDir: false,
    sourcemap: 'hidden', // kept out of the package; no sourceMappingURL to a missing file
    minify: false,
    lib: {
      entry: {
        valo: src('index.ts'),
        fbx: src('fbx/index.ts'),
        stages: src('stages/index.ts'),
        format: src('format/index.ts'),
      },
      formats: ['es'],
      fileName: (_format, name) => `${name}.js`,
    },
    rollupOptions: {
      external: [/^gl-matrix/, /^three/, /^fflate/, /^@shaderfrog\/glsl-parser/],
      output: { chunkFileNames: '[name]-[hash].js' },
    },
  },
});

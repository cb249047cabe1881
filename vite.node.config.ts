import { defineConfig, type Plugin } from 'vite';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

// The package's Node modules: dist/cli.js (the `valo` command), dist/testing.js
// (valo/testing) and dist/node.js (valo/node). They reach the library through its own entry points (`valo`, `valo/fbx`,
// …), so a Scene a user builds with 'valo' is the class valo/testing writes, and the
// library's code is in the package once.
const src = (p: string) => fileURLToPath(new URL(`./src/${p}`, import.meta.url));
const ENTRIES: Record<string, string> = {
  valo: src('index.ts'),
  'valo/fbx': src('fbx/index.ts'),
  'valo/stages': src('stages/index.ts'),
  'valo/format': src('format/index.ts'),
  'valo/node': src('node/index.ts'),
};

/** Each library module an entry re-exports, mapped to that entry's name. */
function entryOf(): Map<string, string> {
  const map = new Map<string, string>();
  for (const [name, file] of Object.entries(ENTRIES)) {
    map.set(file, name);
    for (const m of readFileSync(file, 'utf8').matchAll(/from '(\.[^']+)\.js'/g))
      if (!map.has(resolve(dirname(file), `${m[1]}.ts`))) map.set(resolve(dirname(file), `${m[1]}.ts`), name);
  }
  return map;
}

function throughEntries(): Plugin {
  const map = entryOf();
  const parser = src('fbx/worker.ts');
  const own = [src('cli/'), src('testing/')];
  return {
    name: 'valo-through-entries',
    enforce: 'pre',
    resolveId(source, importer) {
      if (!importer || !source.startsWith('.')) return null;
      const file = resolve(dirname(importer), source.replace(/\.js$/, '.ts'));
      if (own.some((d) => file.startsWith(d))) return null;
      // The load thread imports the parser as the page's worker does: the one self-contained file.
      if (file === parser) return { id: './fbx-parser.js', external: true };
      // valo/node's own modules are bundled into dist/node.js; the others reach them through it.
      if (file.startsWith(src('node/')) && importer.startsWith(src('node/'))) return null;
      const entry = map.get(file);
      if (!entry) throw new Error(`${importer}: ${source} is not re-exported by a package entry point`);
      return { id: entry, external: true };
    },
  };
}

/**
 * The load thread (src/node/load-thread.ts) is an entry of its own, dist/node-load-thread.js;
 * src/node/thread.ts, which starts it from the sources through tsx, is swapped for one that
 * starts that file. Its address is written after vite's own asset handling, which would
 * otherwise take the file for an asset.
 */
function packagedThread(): Plugin {
  const thread = src('node/thread.ts');
  return {
    name: 'valo-packaged-thread',
    enforce: 'pre',
    load(id) {
      if (id !== thread) return null;
      return `import { Worker } from 'node:worker_threads';
export function startLoadThread(options) { return new Worker(__VALO_THREAD_URL__, options); }`;
    },
    renderChunk(code) {
      if (!code.includes('__VALO_THREAD_URL__')) return null;
      return {
        code: code.replace('__VALO_THREAD_URL__', "new URL('./node-load-thread.js', import.meta.url)"),
        map: null,
      };
    },
  };
}

export default defineConfig({
  publicDir: false,
  plugins: [throughEntries(), packagedThread()],
  build: {
    outDir: fileURLToPath(new URL('./dist', import.meta.url)),
    emptyOutDir: false,
    ssr: true,
    target: 'node20',
    sourcemap: 'hidden', // kept out of the package; no sourceMappingURL to a missing file
    minify: false,
    rollupOptions: {
      input: {
        cli: src('cli/valo.ts'),
        testing: src('testing/index.ts'),
        node: src('node/index.ts'),
        'node-load-thread': src('node/load-thread.ts'),
      },
      output: {
        format: 'es',
        entryFileNames: '[name].js',
        chunkFileNames: 'node-[name]-[hash].js',
        banner: (chunk) => (chunk.name === 'cli' ? '#!/usr/bin/env node' : ''),
      },
    },
  },
});

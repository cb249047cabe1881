import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// dist/fbx-parser.js: the FBX parser (src/fbx/worker.ts) with FBXLoader, three's parts it
// uses, fflate and valo's own code in one file that imports nothing, so a browser can start
// it as a module worker and a page or Node can import it, from wherever a bundler copies it.
export default defineConfig({
  publicDir: false,
  build: {
    outDir: fileURLToPath(new URL('./dist', import.meta.url)),
    emptyOutDir: false,
    sourcemap: 'hidden', // kept out of the package; no sourceMappingURL to a missing file
    // Copied into apps as it is, so minified here.
    minify: true,
    lib: {
      entry: fileURLToPath(new URL('./src/fbx/worker.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'fbx-parser.js',
    },
    rollupOptions: { output: { codeSplitting: false, minify: true } },
  },
});

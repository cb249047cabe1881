import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { VALO_ALIASES } from './aliases.ts';

// The viewer page: `npm start` serves it, `npm run build` writes it to dist/web.
export default defineConfig({
  root: fileURLToPath(new URL('./web', import.meta.url)),
  publicDir: fileURLToPath(new URL('./public', import.meta.url)),
  resolve: { alias: VALO_ALIASES },
  server: { host: '127.0.0.1', port: 5173, fs: { allow: [fileURLToPath(new URL('.', import.meta.url))] } },
  // Bundled when the server starts: found later, vite would re-optimise and reload the page.
  optimizeDeps: {
    include: [
      'three',
      'three/examples/jsm/libs/fflate.module.js',
      'three/examples/jsm/curves/NURBSCurve.js',
      'fflate',
      'gl-matrix',
    ],
  },
  preview: { host: '127.0.0.1', port: 4173 },
  build: { outDir: fileURLToPath(new URL('./dist/web', import.meta.url)), emptyOutDir: true },
});

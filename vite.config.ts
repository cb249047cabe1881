import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import { PREBUNDLED, VALO_ALIASES } from './aliases.ts';

// The viewer page: `npm start` serves it, `npm run build` writes it to dist/web.
export default defineConfig({
  root: fileURLToPath(new URL('./web', import.meta.url)),
  publicDir: fileURLToPath(new URL('./public', import.meta.url)),
  resolve: { alias: VALO_ALIASES },
  server: { host: '127.0.0.1', port: 5173, fs: { allow: [fileURLToPath(new URL('.', import.meta.url))] } },
  optimizeDeps: { include: PREBUNDLED },
  preview: { host: '127.0.0.1', port: 4173 },
  build: { outDir: fileURLToPath(new URL('./dist/web', import.meta.url)), emptyOutDir: true },
});

import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The npm package: one ES module with the shaders inlined; gl-matrix stays a dependency.
export default defineConfig({
  publicDir: false,
  build: {
    outDir: fileURLToPath(new URL('./dist', import.meta.url)),
    emptyOutDir: false,
    sourcemap: true,
    lib: {
      entry: fileURLToPath(new URL('./src/index.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'valo.js',
    },
    rollupOptions: { external: ['gl-matrix'] },
  },
});

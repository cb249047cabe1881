import { defineConfig } from 'vitest/config';
import { playwright } from '@vitest/browser-playwright';
import { PREBUNDLED, VALO_ALIASES } from './aliases.ts';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from './tests/chromium.ts';

export default defineConfig({
  resolve: { alias: VALO_ALIASES },
  test: {
    projects: [
      {
        extends: true,
        test: {
          // Runs in Node: pure maths and decoders, the command line, the native twin, the GL
          // layer on headless-gl, and the served page driven through puppeteer.
          name: 'node',
          include: [
            'tests/unit/**/*.test.ts',
            'tests/e2e/**/*.test.ts',
            'tests/corpus/**/*.test.ts',
            'tests/parity/**/*.test.ts',
            'tests/package/**/*.test.ts',
            // The GL layer on headless-gl; the browser project runs the same files in Chromium.
            'tests/gl/**/*.test.ts',
          ],
          environment: 'node',
          // An X display for headless-gl, where none is set.
          globalSetup: ['tests/xvfb.ts'],
          // One file at a time: the page tests each run a vite server and Chromium, and on two
          // cores they would starve one another (and share vite's dependency cache).
          fileParallelism: false,
        },
      },
      {
        extends: true,
        optimizeDeps: { include: PREBUNDLED },
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts', 'tests/gl/**/*.test.ts'],
          browser: {
            enabled: true,
            headless: true,
            provider: playwright({
              launchOptions: { executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS },
            }),
            instances: [{ browser: 'chromium', viewport: { width: 800, height: 600 } }],
          },
        },
      },
    ],
  },
});

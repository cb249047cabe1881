// Where the load thread's module comes from. Here, the TypeScript source beside this file,
// run through tsx's loader (the repository's own tests and scripts); the package build swaps
// this module for one that starts dist/node-load-thread.js (vite.node.config.ts).
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { Worker, type WorkerOptions } from 'node:worker_threads';

export function startLoadThread(options: WorkerOptions): Worker {
  // tsx's loader is registered in the thread itself: Node 20 does not carry --import hooks into workers.
  // require.resolve finds the package's CommonJS build; its ES module build is beside it.
  const api = pathToFileURL(
    createRequire(import.meta.url)
      .resolve('tsx/esm/api')
      .replace(/\.cjs$/, '.mjs'),
  ).href;
  const entry = new URL('./load-thread.ts', import.meta.url).href;
  const code = `import(${JSON.stringify(api)}).then((t) => { t.register(); return import(${JSON.stringify(entry)}); });`;
  return new Worker(code, { ...options, eval: true });
}

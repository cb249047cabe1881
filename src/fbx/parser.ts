// Where the FBX parser (worker.ts, which holds FBXLoader) comes from. Here, from the sources,
// which vite serves and bundles; the package build swaps this module for one that points
// both functions at the one self-contained dist/fbx-parser.js (vite.lib.config.ts), so an
// app ships FBXLoader once, for its worker and its in-thread loads alike.
export function startWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module', name: 'valo-fbx' });
}

export function loadParser(): Promise<typeof import('./worker.js')> {
  return import('./worker.js');
}

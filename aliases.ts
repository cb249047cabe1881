import { fileURLToPath } from 'node:url';

// Inside this repository `valo` and its subpaths resolve to the sources, as the package's
// exports resolve them to dist/ for its users.
const src = fileURLToPath(new URL('./src/', import.meta.url));
export const VALO_ALIASES = [
  { find: /^valo$/, replacement: `${src}index.ts` },
  { find: /^valo\/(fbx|stages|format|testing|node)$/, replacement: `${src}$1/index.ts` },
];

// Dependencies the vite configs bundle when a server starts: found later, vite would
// re-optimise and reload the page. The three paths are what the vendored FBXLoader imports.
export const PREBUNDLED = [
  'three',
  'three/examples/jsm/libs/fflate.module.js',
  'three/examples/jsm/curves/NURBSCurve.js',
  'fflate',
  'gl-matrix',
];

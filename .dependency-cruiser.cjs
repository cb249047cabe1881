// The layer rule and the no-cycle rule (npm run lint). Layers, lowest first: a module in
// src/ imports only from its own layer and those below. Where the issue pairs two layers
// (render and stages, fbx and format), the code orders them: the renderer makes its
// programs with the stage factory, and the loader reads .valo files dropped with FBX ones.
// docs/architecture.md draws the same order.
const LAYERS = ['errors', 'gl', 'image', 'scene', 'stages', 'render', 'format', 'fbx', 'cli'];
const layer = (names) => `^src/(${names.join('|')})(/|\\.ts$)`;

module.exports = {
  forbidden: [
    ...LAYERS.slice(0, -1).map((name, i) => ({
      name: `layer-${name}`,
      comment: `src/${name} imports only from ${LAYERS.slice(0, i + 1).join(', ')}`,
      severity: 'error',
      from: { path: layer([name]) },
      to: { path: layer(LAYERS.slice(i + 1)) },
    })),
    {
      name: 'no-package-entry',
      comment: 'modules import what they use from its module, not from the package entry (src/index.ts)',
      severity: 'error',
      from: { path: '^src/' },
      to: { path: '^src/index\\.ts$' },
    },
    {
      name: 'no-circular',
      comment:
        'no runtime import cycles; a type-only back-reference may stay where the data points back (say why beside it)',
      severity: 'error',
      from: { path: '^src/' },
      // The worker's module is imported as `./worker.ts?worker&inline`: Vite bundles it on its
      // own, to run in another thread, so the edge into it starts a new graph.
      to: { circular: true, viaOnly: { pathNot: ['^src/fbx/worker\\.ts$'], dependencyTypesNot: ['type-only'] } },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
  },
};

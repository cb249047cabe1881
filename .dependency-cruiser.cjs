// The layer rule and the no-cycle rule (npm run lint). Layers, lowest first: a module in
// src/ imports only from its own layer and those below. Where the issue pairs two layers
// (render and stages, fbx and format), the code orders them: the stage emulation builds on the
// renderer's shader library and is handed to a Renderer (RendererOptions.createProgram), so the
// core carries no GLSL parser; and the loader reads .valo files dropped with FBX ones.
// valo/node (the Renderer on headless-gl) sits above fbx and below valo/testing, whose gl engine
// draws through it. valo/testing writes .valo files for scenes built in code, and the command
// line renders through it. docs/architecture.md draws the same order.
const LAYERS = ['errors', 'gl', 'image', 'scene', 'render', 'stages', 'format', 'fbx', 'node', 'testing', 'cli'];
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
      // The parser's module (worker.ts) is started as a worker or imported when first needed
      // (parser.ts): the package ships it as a file of its own, so the edge into it starts a new graph.
      to: { circular: true, viaOnly: { pathNot: ['^src/fbx/worker\\.ts$'], dependencyTypesNot: ['type-only'] } },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
  },
};

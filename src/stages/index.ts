/**
 * valo/stages: tessellation and geometry stages on WebGL2 by emulation, the GLSL parser that rewrites them, and the example stage sets. Pass createProgram to a Renderer to use them.
 *
 * @module valo/stages
 */
export { StagePipeline, type StageDrawStats } from './pipeline.js';
export { createProgram, linkProgram, linkProgramAsync, needsEmulation } from './create-program.js';
export {
  generateDomain,
  tessellate,
  type TessDomain,
  type TessLevels,
  type TessMode,
  type TessOrder,
  type TessSpacing,
} from './tessellator.js';
export { STAGE_EXAMPLES, type StageExample } from './examples.js';
export { STAGE_FILES, stageFile } from './stage-files.js';

/**
 * The FBX bridge: FBX bytes → preflight → three's FBXLoader → a valo Scene with diagnostics.
 *
 * @module valo/fbx
 */
export { loadFBX, loadInProcess } from './load.js';
export { DEFAULT_TIMEOUT_MS } from './inputs.js';
export type { LoadInput, LoadOptions, LoadProgress, LoadResult, LoadedFile, NamedFile } from './inputs.js';
export { Diagnostics, FBXLoadError, type Diagnostic, type DiagnosticLevel } from './diagnostics.js';
export { preflight, type FileInfo, type AxisSystem, type PreflightResult } from './preflight.js';
export type { ClipInfo } from './animation.js';
export { axisConversion, type UpAxisOption } from './axes.js';
export type { TextureReport, TextureStatus } from './textures.js';
export { buildFBX, boxMesh, type BuildScene, type BuildNode, type BuildMesh, type BuildMaterial } from './fbx-build.js';
/** @internal For valo/node's load thread (src/node/load-file.ts): another thread's load, rebuilt here. */
export { fromError, fromPacked, workerOptions } from './worker-client.js';
export { abortError, loadLimits, readInputs, timeoutError } from './inputs.js';

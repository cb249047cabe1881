/**
 * valo/node (Node only): the Renderer on headless-gl, frames as PNG bytes without a browser,
 * and the Node-side decoders and file lookups the command line uses.
 *
 * @module valo/node
 */
export { createNodeRenderer, encodePNG, type NodeRenderer, type NodeRendererOptions } from './node-renderer.js';
export {
  createHeadlessSurface,
  HEADLESS_GL_VERSION,
  type HeadlessSurface,
  type SurfaceOptions,
} from './headless-gl.js';
export { decodeImageNode } from './images.js';
export { diskResolver, fileInside, TEXTURE_FOLDER_RULE } from './files.js';
export { loadFile, type FileLoadOptions } from './load-file.js';
export { writeFileAtomic, writeFileAtomicSync, isOneOf } from './write-file.js';

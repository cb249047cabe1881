// Counts live GL objects by their create and delete calls, so a test can check what the
// renderer says it holds (gpuBytes) against what the context really holds. One source, kept
// as plain JavaScript text: a page gets it as an init script before any of its own code
// runs, and a test in the browser runs the same text on a context it made.

export interface GLObjectCounts {
  buffers: number;
  textures: number;
  vertexArrays: number;
  programs: number;
  shaders: number;
  framebuffers: number;
  renderbuffers: number;
  queries: number;
  samplers: number;
  syncs: number;
}

/** The body of `function (target) { … }`: wraps target's create and delete calls, returns a counts() function. */
const COUNTER_BODY = String.raw`
  const kinds = { Buffer: 'buffers', Texture: 'textures', VertexArray: 'vertexArrays', Program: 'programs', Shader: 'shaders',
    Framebuffer: 'framebuffers', Renderbuffer: 'renderbuffers', Query: 'queries', Sampler: 'samplers' };
  const live = { syncs: new Set() };
  for (const [type, key] of Object.entries(kinds)) {
    live[key] = new Set();
    const create = target['create' + type];
    const remove = target['delete' + type];
    if (typeof create !== 'function') continue;
    target['create' + type] = function (...args) {
      const o = create.apply(this, args);
      if (o) live[key].add(o);
      return o;
    };
    target['delete' + type] = function (o) {
      if (o) live[key].delete(o);
      return remove.call(this, o);
    };
  }
  if (typeof target.fenceSync === 'function') {
    const fence = target.fenceSync;
    const removeSync = target.deleteSync;
    target.fenceSync = function (...args) {
      const s = fence.apply(this, args);
      if (s) live.syncs.add(s);
      return s;
    };
    target.deleteSync = function (s) {
      if (s) live.syncs.delete(s);
      return removeSync.call(this, s);
    };
  }
  return () => Object.fromEntries(Object.entries(live).map(([k, v]) => [k, v.size]));
`;

/**
 * An init script for a page: every WebGL2 context the page makes (canvas, offscreen or the
 * wasm core's) is counted, and `window.__valoGLObjects()` gives the counts.
 */
export const GL_OBJECT_COUNTER_SCRIPT = `window.__valoGLObjects = (function (target) {${COUNTER_BODY}})(WebGL2RenderingContext.prototype);`;

/** Counts the live objects of one context from now on. */
export function countGLObjects(gl: WebGL2RenderingContext): () => GLObjectCounts {
  return new Function('target', COUNTER_BODY)(gl) as () => GLObjectCounts;
}

/** All objects, summed. */
export function totalGLObjects(c: GLObjectCounts): number {
  return Object.values(c).reduce((n, v) => n + v, 0);
}

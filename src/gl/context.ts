import { ValoError } from '../errors.js';
import type { BlockFlattening } from './flat-blocks.js';
import { StateCache } from './state.js';
import type { GLStats } from './stats.js';

/** Something that owns GL objects and can rebuild them from what it kept after a context loss. */
export interface GLResource {
  /** Recreate the GL objects; called in creation order once the context is back. */
  restore(): void;
  dispose(): void;
}

export interface GLCapabilities {
  maxTextureSize: number;
  maxAnisotropy: number;
  maxTextureUnits: number;
  maxUniformBlockSize: number;
  /** Vertex-to-fragment rows of four (at least 15 in WebGL2). */
  maxVaryingVectors: number;
  /** KHR_parallel_shader_compile is there: programs can compile while the page works. */
  parallelCompile: boolean;
  anisotropic: boolean;
  /** S3TC (BC1, BC3) textures, linear and sRGB, and ETC2: what `Texture`'s `compress` uses. */
  s3tc: boolean;
  s3tcSrgb: boolean;
  etc: boolean;
  /**
   * Uniform blocks and uniform buffers. Every conformant WebGL2 has them; headless-gl's
   * flattens blocks into members without locations, and there programs set them as plain
   * uniforms from the bound buffer's bytes (src/gl/flat-blocks.ts).
   */
  uniformBlocks: boolean;
  /** Transform feedback buffers bind (not on headless-gl): the stage emulation captures through them. */
  transformFeedback: boolean;
  /** Tessellation and geometry stages in hardware. Never on WebGL2. */
  tessellation: boolean;
  geometry: boolean;
  /** The driver's name for the device (unmasked where the browser allows). */
  renderer: string;
  /**
   * Triangles are rasterised on the CPU (SwiftShader, llvmpipe, softpipe, WARP): each one
   * costs its setup even when it is culled, so culling before the draw pays.
   */
  softwareRasterizer: boolean;
}

/** Renderer strings of rasterisers that run on the CPU. */
const SOFTWARE_RENDERERS = /swiftshader|llvmpipe|softpipe|software|basic render|microsoft basic/i;

/**
 * What a context is made from: a canvas, or anything with its getContext and its two
 * listener methods (valo/node wraps a headless-gl context so).
 */
export type CanvasLike =
  | HTMLCanvasElement
  | OffscreenCanvas
  | {
      width: number;
      height: number;
      getContext(kind: 'webgl2', attributes?: WebGLContextAttributes): WebGL2RenderingContext | null;
      addEventListener(type: string, listener: EventListener): void;
      removeEventListener(type: string, listener: EventListener): void;
    };

let flattening: BlockFlattening | null = null;

/**
 * Lets contexts without uniform blocks run programs that declare them, by rewriting them as
 * plain uniforms (`blockFlattening`, src/gl/flat-blocks.ts). valo/node calls it for its
 * headless-gl contexts; a browser build never needs it.
 */
export function useBlockFlattening(f: BlockFlattening | null): void {
  flattening = f;
}

/** The CPU bytes a buffer holds, where the context has no uniform buffers to hold them. */
export interface BlockBytes {
  readonly bytes: Uint8Array;
  /** Grows with every change, so a program sets its members again only after one. */
  readonly version: number;
}

export interface ContextOptions {
  antialias?: boolean;
  alpha?: boolean;
  /**
   * Give the canvas a stencil buffer. valo draws without one, so the default is false: a
   * software rasteriser pays for clearing it every frame. Offscreen targets have their own.
   */
  stencil?: boolean;
  /** Keep the canvas contents after compositing, so snapshots can be read at any time. */
  preserveDrawingBuffer?: boolean;
  /** Where warnings go (downscaled textures, fallbacks). Defaults to console.warn. */
  onWarning?: (message: string) => void;
}

/**
 * One WebGL2 context, its state cache, and every resource made on it. On
 * `webglcontextlost` / `webglcontextrestored` it rebuilds them all (PicoGL.js does the same),
 * so callers keep their objects and the next frame matches the last one.
 */
export class GLContext {
  gl: WebGL2RenderingContext;
  readonly state: StateCache;
  caps!: GLCapabilities;
  private resources = new Set<GLResource>();
  private listeners = { lost: new Set<() => void>(), restored: new Set<() => void>() };
  private lost = false;
  private anisotropyExt: EXT_texture_filter_anisotropic | null = null;
  /** Without uniform blocks: what is bound at each block binding (see GLCapabilities.uniformBlocks). */
  readonly blockBytes = new Map<number, BlockBytes>();

  /** How programs flatten uniform blocks where the context has none; null where none was given (useBlockFlattening). */
  get blockFlattening(): BlockFlattening | null {
    return flattening;
  }
  parallelExt: KHR_parallel_shader_compile | null = null;
  readonly warn: (message: string) => void;

  constructor(
    readonly canvas: CanvasLike,
    options: ContextOptions = {},
  ) {
    const attrs: WebGLContextAttributes = {
      antialias: options.antialias ?? false,
      alpha: options.alpha ?? true,
      depth: true,
      stencil: options.stencil ?? false,
      premultipliedAlpha: false,
      preserveDrawingBuffer: options.preserveDrawingBuffer ?? false,
    };
    const gl = canvas.getContext('webgl2', attrs) as WebGL2RenderingContext | null;
    if (!gl) {
      throw new ValoError(
        'WEBGL2_UNAVAILABLE',
        'This browser or device gave no WebGL2 context. Enable hardware acceleration, or try a current Chrome, Firefox or Safari.',
      );
    }
    this.gl = gl;
    this.state = new StateCache(gl);
    this.warn = options.onWarning ?? ((m) => console.warn(`valo: ${m}`));
    this.readCapabilities();
    canvas.addEventListener('webglcontextlost', this.onLost as EventListener);
    canvas.addEventListener('webglcontextrestored', this.onRestored as EventListener);
  }

  get stats(): GLStats {
    return this.state.stats;
  }

  get isLost(): boolean {
    return this.lost || this.gl.isContextLost();
  }

  private readCapabilities(): void {
    const gl = this.gl;
    this.anisotropyExt = gl.getExtension('EXT_texture_filter_anisotropic');
    this.parallelExt = gl.getExtension('KHR_parallel_shader_compile');
    // Needed for float render targets used by later stages; harmless if absent.
    gl.getExtension('EXT_color_buffer_float');
    const s3tc = gl.getExtension('WEBGL_compressed_texture_s3tc') !== null;
    const s3tcSrgb = gl.getExtension('WEBGL_compressed_texture_s3tc_srgb') !== null;
    const etc = gl.getExtension('WEBGL_compressed_texture_etc') !== null;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const renderer = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
    const uniformBlocks = bindsTo(gl, gl.UNIFORM_BUFFER);
    this.caps = {
      maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE) as number,
      maxAnisotropy: this.anisotropyExt
        ? (gl.getParameter(this.anisotropyExt.MAX_TEXTURE_MAX_ANISOTROPY_EXT) as number)
        : 1,
      maxTextureUnits: gl.getParameter(gl.MAX_COMBINED_TEXTURE_IMAGE_UNITS) as number,
      maxUniformBlockSize: gl.getParameter(gl.MAX_UNIFORM_BLOCK_SIZE) as number,
      maxVaryingVectors: (gl.getParameter(gl.MAX_VARYING_VECTORS) as number) || 15,
      parallelCompile: this.parallelExt !== null,
      anisotropic: this.anisotropyExt !== null,
      s3tc,
      s3tcSrgb,
      etc,
      uniformBlocks,
      transformFeedback: bindsTo(gl, gl.TRANSFORM_FEEDBACK_BUFFER),
      tessellation: false,
      geometry: false,
      renderer,
      softwareRasterizer: SOFTWARE_RENDERERS.test(renderer),
    };
  }

  get anisotropyEnum(): number | null {
    return this.anisotropyExt ? this.anisotropyExt.TEXTURE_MAX_ANISOTROPY_EXT : null;
  }

  /** Registers a resource so it is rebuilt after a context loss. */
  track(resource: GLResource): void {
    this.resources.add(resource);
  }

  untrack(resource: GLResource): void {
    this.resources.delete(resource);
  }

  on(event: 'lost' | 'restored', fn: () => void): () => void {
    this.listeners[event].add(fn);
    return () => this.listeners[event].delete(fn);
  }

  private onLost = (e: Event): void => {
    // Without preventDefault the browser never restores the context.
    e.preventDefault();
    this.lost = true;
    for (const fn of this.listeners.lost) fn();
  };

  private onRestored = (): void => {
    this.lost = false;
    this.state.reset();
    this.readCapabilities();
    // Set iteration is insertion order: programs and buffers come back before the vertex
    // arrays and framebuffers that refer to them.
    // One resource that cannot come back (a program the new device cannot link) must not
    // keep the rest from coming back: it is reported; the renderer makes such programs anew.
    for (const r of this.resources) {
      try {
        r.restore();
      } catch (e) {
        this.warn(`after the context came back, a resource could not be restored: ${(e as Error).message}`);
      }
    }
    for (const fn of this.listeners.restored) fn();
  };

  dispose(): void {
    for (const r of [...this.resources]) r.dispose();
    this.resources.clear();
    this.canvas.removeEventListener('webglcontextlost', this.onLost as EventListener);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored as EventListener);
  }
}

/** Whether a buffer binds to `target` (headless-gl answers INVALID_ENUM for some). Leaves it unbound. */
function bindsTo(gl: WebGL2RenderingContext, target: number): boolean {
  while (gl.getError() !== gl.NO_ERROR && !gl.isContextLost());
  const b = gl.createBuffer();
  gl.bindBuffer(target, b);
  const ok = gl.getError() === gl.NO_ERROR;
  gl.bindBuffer(target, null);
  gl.deleteBuffer(b);
  while (gl.getError() !== gl.NO_ERROR && !gl.isContextLost());
  return ok;
}

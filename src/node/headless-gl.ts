// A WebGL2 context in a plain Node process, from headless-gl (the `gl` package): ANGLE's
// GLES behind an X display. It is an optional peer of valo, loaded only when asked for.
import { createRequire } from 'node:module';
import { ValoError } from '../errors.js';
import { useBlockFlattening, type CanvasLike } from '../gl/context.js';
import { blockFlattening } from '../gl/flat-blocks.js';

/** The version valo is tested against; its "WebGL2" is a preview (see docs/node.md). */
export const HEADLESS_GL_VERSION = '9.0.0-rc.10';

type CreateGL = (
  width: number,
  height: number,
  attributes: WebGLContextAttributes & { createWebGL2Context: true },
) => (WebGL2RenderingContext & { getExtension(name: string): unknown }) | null;

interface StackGLResize {
  resize(width: number, height: number): void;
}
interface StackGLDestroy {
  destroy(): void;
}

/** A drawing surface on headless-gl: what GLContext takes as its canvas, and the context's own end. */
export interface HeadlessSurface {
  readonly canvas: CanvasLike;
  readonly gl: WebGL2RenderingContext;
  /** Frees the context's native memory; the surface draws no more. */
  destroy(): void;
}

let createGL: CreateGL | null = null;

function loadGL(): CreateGL {
  if (createGL) return createGL;
  try {
    createGL = createRequire(import.meta.url)('gl') as CreateGL;
  } catch (e) {
    throw new ValoError(
      'GL_MISSING',
      `valo/node draws through headless-gl, which is not installed here: npm install gl@${HEADLESS_GL_VERSION} (it builds a small native module, so it needs python3, make and g++). ${(e as Error).message.split('\n')[0]}`,
      { cause: e },
    );
  }
  return createGL;
}

/** What the headless-gl context is asked for: valo's own canvas attributes. */
export interface SurfaceOptions {
  antialias?: boolean;
  alpha?: boolean;
  stencil?: boolean;
}

/**
 * A headless-gl WebGL2 context of width × height, wrapped as a canvas. Throws a ValoError
 * that says what to do where there is no X display, or no headless-gl.
 */
export function createHeadlessSurface(width: number, height: number, o: SurfaceOptions = {}): HeadlessSurface {
  const create = loadGL();
  // headless-gl has no uniform blocks: programs on it rewrite theirs as plain uniforms.
  useBlockFlattening(blockFlattening);
  const needsDisplay = process.platform === 'linux' || process.platform === 'freebsd';
  if (needsDisplay && !process.env.DISPLAY) {
    throw new ValoError(
      'NO_DISPLAY',
      'valo/node needs an X display for headless-gl, and DISPLAY is not set: run under xvfb-run -a (Debian: apt-get install xvfb), or set DISPLAY to a running X server.',
    );
  }
  const w = Math.max(1, Math.floor(width));
  const h = Math.max(1, Math.floor(height));
  const gl = create(w, h, {
    createWebGL2Context: true,
    antialias: o.antialias ?? false,
    alpha: o.alpha ?? true,
    depth: true,
    stencil: o.stencil ?? false,
    premultipliedAlpha: false,
    preserveDrawingBuffer: true,
  });
  if (!gl) {
    throw new ValoError(
      'WEBGL2_UNAVAILABLE',
      needsDisplay
        ? `headless-gl made no WebGL2 context on display ${process.env.DISPLAY}: is that X server running? (xvfb-run -a starts one.)`
        : 'headless-gl made no WebGL2 context on this machine.',
    );
  }
  const resize = gl.getExtension('STACKGL_resize_drawingbuffer') as StackGLResize | null;
  const end = gl.getExtension('STACKGL_destroy_context') as StackGLDestroy | null;
  let size = [w, h];
  let destroyed = false;
  const setSize = (nw: number, nh: number) => {
    if (nw === size[0] && nh === size[1]) return;
    size = [nw, nh];
    resize?.resize(nw, nh);
  };
  // headless-gl has no canvas: this one resizes the drawing buffer when the renderer sets its
  // size, and never loses its context, so its listeners have nothing to hear.
  const canvas = {
    get width() {
      return size[0]!;
    },
    set width(v: number) {
      setSize(v, size[1]!);
    },
    get height() {
      return size[1]!;
    },
    set height(v: number) {
      setSize(size[0]!, v);
    },
    getContext: () => (destroyed ? null : gl),
    addEventListener: () => undefined,
    removeEventListener: () => undefined,
  };
  return {
    canvas,
    gl,
    destroy() {
      if (destroyed) return;
      destroyed = true;
      end?.destroy();
    },
  };
}

// valo's Renderer in a plain Node process, on a headless-gl context: frames as RGBA or PNG
// bytes, with no browser.
import { PNG } from 'pngjs';
import { Renderer } from '../render/renderer.js';
import { DEFAULT_VIEW_MODE } from '../render/modes.js';
import { shadowMaps } from '../render/shadows.js';
import type { RendererOptions } from '../render/options.js';
import type { Camera } from '../scene/camera.js';
import type { Scene } from '../scene/scene.js';
import { createHeadlessSurface, type HeadlessSurface } from './headless-gl.js';

export interface NodeRendererOptions extends RendererOptions {
  /** Drawing size in pixels. */
  width: number;
  height: number;
}

/** A Renderer drawing into a headless-gl context, and what reads its frames back. */
export interface NodeRenderer {
  /** The same Renderer a page gets: modes, wireframe, skinning, release, stats. */
  readonly renderer: Renderer;
  readonly width: number;
  readonly height: number;
  /** Resizes the drawing buffer. */
  setSize(width: number, height: number): void;
  /** Draws the scene and reads the frame back: RGBA8, top row first. The camera takes the drawing's aspect. */
  render(scene: Scene, camera: Camera): Uint8Array;
  /** Draws the scene and encodes the frame as a PNG file's bytes. */
  renderToPNG(scene: Scene, camera: Camera): Uint8Array;
  /** Gives back every GPU resource and the context itself; the renderer draws no more. */
  dispose(): void;
}

/** Encodes RGBA8 rows, top row first, as PNG bytes. */
export function encodePNG(rgba: Uint8Array, width: number, height: number): Uint8Array {
  const png = new PNG({ width, height });
  png.data.set(rgba.subarray(0, width * height * 4));
  const out = PNG.sync.write(png);
  return new Uint8Array(out.buffer, out.byteOffset, out.byteLength);
}

/**
 * A Renderer on headless-gl (Node only), by default in the viewer's `three` mode and
 * antialiased, as the gl engine draws. Needs the `gl` package and, on Linux, an X display:
 * run under `xvfb-run -a`. Throws a ValoError saying which is missing.
 */
export function createNodeRenderer(options: NodeRendererOptions): NodeRenderer {
  // Frames as the viewer and the gl engine draw them, unless told otherwise: three.js's look, antialiased.
  const { width, height, ...given } = options;
  const rendererOptions: RendererOptions = { mode: DEFAULT_VIEW_MODE, antialias: true, shadowMaps, ...given };
  const surface: HeadlessSurface = createHeadlessSurface(width, height, rendererOptions);
  let renderer: Renderer;
  try {
    renderer = new Renderer(surface.canvas, rendererOptions);
  } catch (e) {
    surface.destroy();
    throw e;
  }
  const draw = (scene: Scene, camera: Camera) => {
    const { width: w, height: h } = surface.canvas;
    camera.aspect = w / h;
    camera.update();
    renderer.render(scene, camera);
    return renderer.readPixels();
  };
  let disposed = false;
  return {
    renderer,
    get width() {
      return surface.canvas.width;
    },
    get height() {
      return surface.canvas.height;
    },
    setSize: (w, h) => renderer.setSize(w, h),
    render: draw,
    renderToPNG: (scene, camera) => encodePNG(draw(scene, camera), surface.canvas.width, surface.canvas.height),
    dispose() {
      if (disposed) return;
      disposed = true;
      renderer.dispose();
      surface.destroy();
    },
  };
}

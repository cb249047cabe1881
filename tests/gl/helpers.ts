// What the GL-layer tests share. They run twice: in Chromium (the browser project), and in
// Node on headless-gl (the node project, which starts Xvfb: tests/xvfb.ts).
import { Buffer, GLContext, Program, VertexArray, type CanvasLike, type ShaderFile, type VertexLayout } from 'valo';
import flatVert from './fixtures/flat.vert?raw';
import flatFrag from './fixtures/flat.frag?raw';

/** Whether these tests run in Node, on headless-gl, rather than in the browser. */
export const HEADLESS = typeof document === 'undefined';

// In Node: headless-gl, and the surfaces this file made, freed once it ends. (In the page
// the import is never run.)
const node = HEADLESS ? await import('valo/node') : null;
const surfaces: { destroy(): void }[] = [];
if (HEADLESS) {
  const { afterAll } = await import('vitest');
  afterAll(() => {
    for (const s of surfaces.splice(0)) s.destroy();
  });
}

/** A canvas in the page, or in Node a headless-gl surface of that size. */
export function makeSurface(width = 64, height = 64): CanvasLike {
  if (!node) return makeCanvas(width, height);
  const s = node.createHeadlessSurface(width, height);
  surfaces.push(s);
  return s.canvas;
}

export function makeCanvas(width = 64, height = 64): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = width;
  c.height = height;
  c.style.width = `${width}px`;
  c.style.height = `${height}px`;
  document.body.appendChild(c);
  return c;
}

export const FLAT_FILES: ShaderFile[] = [
  { name: 'flat.vert', source: flatVert },
  { name: 'flat.frag', source: flatFrag },
];

/** x, y, z, then r, g, b, a per vertex. */
export const FLAT_LAYOUT: VertexLayout = {
  stride: 28,
  attributes: [
    { name: 'aPosition', size: 3, type: 'float', offset: 0 },
    { name: 'aColor', size: 4, type: 'float', offset: 12 },
  ],
};

/** A quad from (x0, y0) to (x1, y1) in clip space at depth z, one colour. */
export function quad(x0: number, y0: number, x1: number, y1: number, z: number, rgba: number[]): Float32Array {
  const v = (x: number, y: number) => [x, y, z, ...rgba];
  return new Float32Array([...v(x0, y0), ...v(x1, y0), ...v(x1, y1), ...v(x0, y1)]);
}

export function flatQuad(
  ctx: GLContext,
  program: Program,
  corners: Float32Array,
  indices: Uint16Array | Uint32Array = new Uint16Array([0, 1, 2, 0, 2, 3]),
) {
  const vertices = new Buffer(ctx, { kind: 'vertex', data: corners });
  const index = new Buffer(ctx, { kind: 'index', data: indices });
  const vao = new VertexArray(ctx, { layout: FLAT_LAYOUT, vertices, indices: index, locations: program });
  return { vao, index, count: indices.length };
}

/** RGBA at (x, y) with y counted from the top, in a top-down RGBA8 image. */
export function pixel(img: Uint8Array, width: number, x: number, y: number): number[] {
  const i = (y * width + x) * 4;
  return [img[i]!, img[i + 1]!, img[i + 2]!, img[i + 3]!];
}

export function nextFrame(): Promise<void> {
  return new Promise((r) => requestAnimationFrame(() => r()));
}

/** FNV-1a of the bytes: compares images exactly without printing them. */
export function hash(b: Uint8Array): string {
  let h = 2166136261;
  for (let i = 0; i < b.length; i++) h = Math.imul(h ^ b[i]!, 16777619);
  return (h >>> 0).toString(16);
}

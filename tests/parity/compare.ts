// Pixel parity between two renders of the same frame: how many pixels are identical, how
// many within 1 per channel, the largest difference, and which of the others lie off every
// triangle edge, judged from a coverage image that gives each pixel the id of the triangle
// covering it (valo-native-render --triangle-ids).

import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { readValo } from '../../src/format/valo-file';
import { Camera } from '../../src/scene/camera';

/** The bounds of issue #5. Native on llvmpipe: within 1 per channel on this share of pixels. */
export const NATIVE_WITHIN1 = 0.995;
/** The wasm build in the same Chromium: this share identical, and none more than 1 off. */
export const WASM_IDENTICAL = 0.999;

export interface Image {
  width: number;
  height: number;
  data: Uint8Array;
}

export interface Parity {
  pixels: number;
  identical: number;
  within1: number;
  maxDiff: number;
  /** Pixels more than 1 off that are not triangle-edge pixels (only with a coverage image). */
  offEdge: number;
  /** The largest difference among those. */
  offEdgeMax: number;
  /** Where they are, for the report (at most 10). */
  offEdgeAt: [number, number][];
}

/** An edge pixel has a neighbour (3×3) covered by another triangle, or by none. */
export function edgeMask(ids: Image): Uint8Array {
  const { width: w, height: h, data } = ids;
  const id = (x: number, y: number) => {
    const i = (y * w + x) * 4;
    return data[i]! | (data[i + 1]! << 8) | (data[i + 2]! << 16) | (data[i + 3]! << 24);
  };
  const mask = new Uint8Array(w * h);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const here = id(x, y);
      let edge = false;
      for (let dy = -1; dy <= 1 && !edge; dy++)
        for (let dx = -1; dx <= 1 && !edge; dx++) {
          const nx = x + dx,
            ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          if (id(nx, ny) !== here) edge = true;
        }
      mask[y * w + x] = edge ? 1 : 0;
    }
  return mask;
}

/** valo-native-render's coverage pass drawn at this many times a frame's size for multisampleEdgeMask. */
export const ID_SCALE = 4;

/**
 * The edges of an antialiased frame, from a coverage pass drawn at ID_SCALE times its size:
 * a pixel is an edge where its 3×3 neighbourhood meets more than one triangle (or a triangle
 * and nothing) at any of those sub-pixel positions. They include the sample positions of 4×
 * MSAA, so a sliver too thin to cover any pixel's centre still marks the pixels it crosses,
 * whose resolve blends it in.
 */
export function multisampleEdgeMask(ids: Image, width: number, height: number): Uint8Array {
  const s = ID_SCALE;
  if (ids.width !== width * s || ids.height !== height * s)
    throw new Error(`the coverage pass is ${ids.width}x${ids.height}, not ${width * s}x${height * s}`);
  const d = ids.data;
  const fine = (x: number, y: number) => {
    const i = (y * ids.width + x) * 4;
    return d[i]! | (d[i + 1]! << 8) | (d[i + 2]! << 16) | (d[i + 3]! << 24);
  };
  // Each pixel's one triangle, or -2 where its samples meet more than one. (Ids are 0 for
  // none, else positive.)
  const one = new Float64Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      let id = fine(x * s, y * s);
      for (let fy = 0; fy < s && id !== -2; fy++)
        for (let fx = 0; fx < s; fx++)
          if (fine(x * s + fx, y * s + fy) !== id) {
            id = -2;
            break;
          }
      one[y * width + x] = id;
    }
  const mask = new Uint8Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const here = one[y * width + x]!;
      let edge = here === -2;
      for (let dy = -1; dy <= 1 && !edge; dy++)
        for (let dx = -1; dx <= 1 && !edge; dx++) {
          const nx = x + dx,
            ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          if (one[ny * width + nx] !== here) edge = true;
        }
      mask[y * width + x] = edge ? 1 : 0;
    }
  return mask;
}

export function compareImages(reference: Image, candidate: Image, ids?: Image | Uint8Array): Parity {
  if (reference.width !== candidate.width || reference.height !== candidate.height) {
    throw new Error(
      `the images differ in size: ${reference.width}x${reference.height} and ${candidate.width}x${candidate.height}`,
    );
  }
  const mask = ids instanceof Uint8Array ? ids : ids ? edgeMask(ids) : null;
  const n = reference.width * reference.height;
  const out: Parity = { pixels: n, identical: 0, within1: 0, maxDiff: 0, offEdge: 0, offEdgeMax: 0, offEdgeAt: [] };
  for (let i = 0; i < n; i++) {
    let d = 0;
    for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(reference.data[i * 4 + c]! - candidate.data[i * 4 + c]!));
    if (d === 0) out.identical++;
    if (d <= 1) out.within1++;
    else if (mask && !mask[i]) {
      out.offEdge++;
      out.offEdgeMax = Math.max(out.offEdgeMax, d);
      if (out.offEdgeAt.length < 10) out.offEdgeAt.push([i % reference.width, Math.floor(i / reference.width)]);
    }
    out.maxDiff = Math.max(out.maxDiff, d);
  }
  return out;
}

/**
 * Where a frame drawn through user stages has edges: pixels whose 3×3 neighbourhood, in
 * either image, holds a pixel more than `contrast` away in some channel. Tessellated and
 * emitted triangles have no coverage pass of their own, so silhouettes, creases and cell
 * borders are found in the pictures themselves.
 */
export function contrastEdgeMask(a: Image, b: Image, contrast: number): Uint8Array {
  const { width: w, height: h } = a;
  const mask = new Uint8Array(w * h);
  for (const im of [a, b]) {
    const d = im.data;
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) {
        const i = (y * w + x) * 4;
        for (let dy = -1; dy <= 1 && !mask[y * w + x]; dy++)
          for (let dx = -1; dx <= 1; dx++) {
            const nx = x + dx,
              ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const j = (ny * w + nx) * 4;
            if (
              Math.abs(d[i]! - d[j]!) > contrast ||
              Math.abs(d[i + 1]! - d[j + 1]!) > contrast ||
              Math.abs(d[i + 2]! - d[j + 2]!) > contrast
            ) {
              mask[y * w + x] = 1;
              break;
            }
          }
      }
  }
  return mask;
}

/** How far, in pixels, a shadow's outline reaches for shadowEdgeMask: its filtered edge and a pixel each side. */
export const SHADOW_EDGE = 2;

/**
 * The outlines of a frame's shadows, from the reference drawn with and without them: the
 * shadow is where the two differ by more than 1, and an outline pixel has both shadowed and
 * unshadowed pixels within SHADOW_EDGE of it. Two rasterisers fill the shadow map a depth
 * step apart and weigh a filtered lookup's texels a rounding step apart: a shadow's edge is
 * to a shadow map what a triangle's edge is to a frame.
 */
export function shadowEdgeMask(lit: Image, shadowed: Image): Uint8Array {
  const { width: w, height: h } = lit;
  const inShadow = new Uint8Array(w * h);
  for (let i = 0; i < w * h; i++)
    for (let c = 0; c < 3; c++) if (Math.abs(lit.data[i * 4 + c]! - shadowed.data[i * 4 + c]!) > 1) inShadow[i] = 1;
  const mask = new Uint8Array(w * h);
  const r = SHADOW_EDGE;
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      let seen = 0;
      for (let dy = -r; dy <= r; dy++)
        for (let dx = -r; dx <= r; dx++) {
          const nx = x + dx,
            ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < w && ny < h) seen |= 1 << inShadow[ny * w + nx]!;
        }
      mask[y * w + x] = seen === 3 ? 1 : 0;
    }
  return mask;
}

/** A fixed camera for a .valo scene: its bounding sphere in view from one direction, as the viewer frames it. */
export function fixedCamera(valo: string, width: number, height: number, fov: number): string {
  const { scene } = readValo(readFileSync(valo), basename(valo));
  const camera = new Camera({ fov, aspect: width / height }).fitToBounds(scene.bounds(), {
    padding: 1.05,
    direction: [0.6, 0.45, 1],
  });
  return [...camera.position, ...camera.target, fov].map((x) => Number(x.toPrecision(7))).join(',');
}

/** A share of pixels for the parity tables, as `99.997%`, padded to line up. */
export function percent(x: number, n: number): string {
  return `${((x / n) * 100).toFixed(3)}%`.padStart(9);
}

/**
 * The gl engine's bound beyond the parity suite's (tests/parity/gl-engine.test.ts, named in
 * docs/node.md). A pixel more than 1 off that lies inside a triangle may be on a texture's
 * high-contrast texel edge (SwiftShader and ANGLE weight the texels on either side a step
 * apart) or off by exactly 2 (a filtered, lit value rounded the other way): at most this share
 * of a golden's pixels, the share the Chromium screenshot suite lets differ.
 */
export const GAPS = 0.0001;
/**
 * Pixels inside a triangle off by exactly 2, beyond GAPS: three.js's Blinn-Phong (the default
 * `three` mode) runs exp2 and pow a fragment, which SwiftShader and llvmpipe round a step
 * apart on a few lit, textured pixels. Far under any screenshot threshold, which is why they
 * are counted apart from texel edges.
 */
export const BY_TWO = 0.0005;
/** A texel edge: a 3×3 neighbourhood holding two pixels this far apart, in either image. */
export const TEXEL_CONTRAST = 24;

export interface Gaps {
  /** Off by more than 1 inside a triangle, on a texel edge. */
  texel: number;
  /** Off by 2 inside a triangle, away from texel edges. */
  byTwo: number;
  /** Off by more than 2 inside a triangle, away from texel edges: none allowed. */
  unexplained: number;
  at: [number, number][];
}

export function texelGaps(a: Image, b: Image, triangles: Uint8Array): Gaps {
  const texels = contrastEdgeMask(a, b, TEXEL_CONTRAST);
  const g: Gaps = { texel: 0, byTwo: 0, unexplained: 0, at: [] };
  for (let i = 0; i < a.width * a.height; i++) {
    let d = 0;
    for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs(a.data[i * 4 + k]! - b.data[i * 4 + k]!));
    if (d <= 1 || triangles[i]) continue;
    // Off by 2 is a rounding step, wherever it is; a texel edge explains more.
    if (d === 2) g.byTwo++;
    else if (texels[i]) g.texel++;
    else {
      g.unexplained++;
      if (g.at.length < 10) g.at.push([i % a.width, Math.floor(i / a.width)]);
    }
  }
  return g;
}

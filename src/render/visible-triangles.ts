// The CPU visibility test of triangles (facing.ts and merging.ts use it): vertices
// projected once, then each triangle kept unless the GPU would certainly draw nothing of it:
// unclipped, its window-space area faces away by more than the vertex snapping in
// frame.glsl (1/16 pixel) and float rounding could turn; or no sample of a pixel (its
// centre with one sample a pixel, else the standard positions of the renderer's
// multisampling, SAMPLE_PATTERNS) can be inside it even with its corners moved that much.
import type { mat4 } from 'gl-matrix';
import type { Geometry } from '../scene/geometry.js';

/** How far frame.glsl's snap to 1/16 pixel can move a corner, in pixels. */
const SNAP = 1 / 32;

/**
 * Float32 rounding, relative to the size of the terms summed: up to four half-ulps (2^-24)
 * for each of the GPU's three matrix products (model, view, projection), one for the
 * view-projection product this side takes instead, and the rest for the divide and the
 * viewport: 16 in all.
 */
const ROUNDING = 2 ** -20;

/**
 * Where a pixel's samples lie, as x, y offsets in eighths from its lower-left corner, by the
 * samples a pixel: one at the centre; for MSAA_SAMPLES, the standard positions (Vulkan's and
 * Direct3D's, which SwiftShader and llvmpipe, where cpuCulling is on by default, use), given for both
 * ways up, since a backend may flip y. Other counts have no entry: nothing is culled for
 * covering no sample.
 */
export const SAMPLE_PATTERNS: Readonly<Record<number, readonly number[]>> = {
  1: [4, 4],
  4: [3, 1, 7, 3, 1, 5, 5, 7, 3, 7, 7, 5, 1, 3, 5, 1],
};

/** Vertices closer to the eye than this (clip w) keep their triangles: the clipper decides. */
const MIN_W = 1e-6;

const positions = new WeakMap<Geometry, { version: number; p: Float32Array | null }>();

/**
 * A geometry's positions as a packed float array, read once from its interleaved vertices
 * (again after a deformed geometry's changed()); null unless they are plain floats.
 */
export function packedPositions(g: Geometry): Float32Array | null {
  const cached = positions.get(g);
  let p = cached?.version === g.version ? cached.p : undefined;
  if (p === undefined) {
    const at = g.layout.attributes.find((a) => a.name === 'aPosition');
    if (!at || at.type !== 'float' || at.size < 3 || at.normalized || at.offset % 4 || g.layout.stride % 4) {
      positions.set(g, { version: g.version, p: null });
      return null;
    }
    const words = new Float32Array(g.vertices);
    const stride = g.layout.stride / 4;
    const off = at.offset / 4;
    p = new Float32Array(g.vertexCount * 3);
    for (let v = 0; v < g.vertexCount; v++) {
      p[v * 3] = words[v * stride + off]!;
      p[v * 3 + 1] = words[v * stride + off + 1]!;
      p[v * 3 + 2] = words[v * stride + off + 2]!;
    }
    positions.set(g, { version: g.version, p });
  }
  return p;
}

/**
 * The test itself: vertices projected once, then triangles kept or dropped.
 *
 * How far the GPU's snapped corner can be from the one computed here, per vertex: the
 * snap (frame.glsl rounds window coordinates to 1/16 pixel, so up to 1/32), plus float32
 * rounding of the GPU's products (model, then view and projection), bounded by the size of
 * their terms. The corners here are computed in float64 from the same float32 matrices.
 */
export class VisibleTriangles {
  private win = new Float64Array(0);
  /** Per vertex: the most its window x or y can be off, in pixels. */
  private err = new Float64Array(0);
  /** Per vertex: 0 behind the eye (the clipper decides), 1 in front, 2 inside the clip volume. */
  private where = new Uint8Array(0);
  private width = 0;
  private height = 0;
  private sign = 1;
  /** The pattern coverage is judged at (SAMPLE_PATTERNS), or null to judge none. */
  private pattern: readonly number[] | null = SAMPLE_PATTERNS[1]!;
  /** Triangles dropped since this was made. */
  dropped = 0;

  /**
   * Puts `n` packed positions through `model`, then `viewProjection`, into window
   * coordinates of a `width` × `height` viewport. `frontCCW` is the winding GL keeps;
   * `samples` is the target's samples a pixel: a triangle whose box holds none of them
   * (SAMPLE_PATTERNS) covers nothing.
   */
  project(
    pos: Float32Array,
    n: number,
    model: ArrayLike<number>,
    viewProjection: ArrayLike<number>,
    width: number,
    height: number,
    frontCCW: boolean,
    samples: number,
  ): void {
    if (this.where.length < n) {
      this.win = new Float64Array(n * 2);
      this.err = new Float64Array(n);
      this.where = new Uint8Array(n);
    }
    const { win, err, where } = this;
    const M = model,
      P = viewProjection;
    this.width = width;
    this.height = height;
    this.sign = frontCCW ? 1 : -1;
    this.pattern = SAMPLE_PATTERNS[samples] ?? null;
    const hw = width / 2,
      hh = height / 2;
    const a = Math.abs;
    // Each row of the view-projection product: the size of its terms per unit of world size,
    // and its translation.
    const rx = a(P[0]!) + a(P[4]!) + a(P[8]!),
      tx = a(P[12]!);
    const ry = a(P[1]!) + a(P[5]!) + a(P[9]!),
      ty = a(P[13]!);
    const rw = a(P[3]!) + a(P[7]!) + a(P[11]!),
      tw = a(P[15]!);
    for (let v = 0; v < n; v++) {
      const x = pos[v * 3]!,
        y = pos[v * 3 + 1]!,
        z = pos[v * 3 + 2]!;
      const wx = M[0]! * x + M[4]! * y + M[8]! * z + M[12]!;
      const wy = M[1]! * x + M[5]! * y + M[9]! * z + M[13]!;
      const wz = M[2]! * x + M[6]! * y + M[10]! * z + M[14]!;
      const cw = P[3]! * wx + P[7]! * wy + P[11]! * wz + P[15]!;
      if (!(cw > MIN_W)) {
        where[v] = 0;
        continue;
      }
      const cx = P[0]! * wx + P[4]! * wy + P[8]! * wz + P[12]!;
      const cy = P[1]! * wx + P[5]! * wy + P[9]! * wz + P[13]!;
      const cz = P[2]! * wx + P[6]! * wy + P[10]! * wz + P[14]!;
      const nx = cx / cw,
        ny = cy / cw;
      win[v * 2] = nx * hw + hw;
      win[v * 2 + 1] = ny * hh + hh;
      // The size of the terms both products add up, which bounds their rounding.
      const g = Math.max(
        1,
        a(M[0]! * x) + a(M[4]! * y) + a(M[8]! * z) + a(M[12]!),
        a(M[1]! * x) + a(M[5]! * y) + a(M[9]! * z) + a(M[13]!),
        a(M[2]! * x) + a(M[6]! * y) + a(M[10]! * z) + a(M[14]!),
      );
      const sw = rw * g + tw;
      const ex = (hw * ROUNDING * (rx * g + tx + a(nx) * sw)) / cw + ROUNDING * (hw + a(win[v * 2]!));
      const ey = (hh * ROUNDING * (ry * g + ty + a(ny) * sw)) / cw + ROUNDING * (hh + a(win[v * 2 + 1]!));
      err[v] = SNAP + Math.max(ex, ey);
      // Inside the clip volume with room to spare: the GPU draws it unclipped, from these corners.
      const inner = cw * (1 - 1e-4);
      where[v] = a(cx) <= inner && a(cy) <= inner && a(cz) <= inner ? 2 : 1;
    }
  }

  /**
   * Writes into `out` from `at` the triangles of `indices[start, start + count)` that can
   * show in the last projection, in order, each index plus `offset`; returns the new end.
   */
  append(
    indices: ArrayLike<number>,
    start: number,
    count: number,
    offset: number,
    out: Uint16Array | Uint32Array,
    at: number,
  ): number {
    const { win, err, where, width, height, sign, pattern } = this;
    let written = at;
    const end = start + count;
    for (let t = start; t + 2 < end; t += 3) {
      const a = indices[t]!,
        b = indices[t + 1]!,
        c = indices[t + 2]!;
      const wa = where[a]!,
        wb = where[b]!,
        wc = where[c]!;
      if (wa && wb && wc) {
        const ax = win[a * 2]!,
          ay = win[a * 2 + 1]!;
        const ux = win[b * 2]! - ax,
          uy = win[b * 2 + 1]! - ay;
        const vx = win[c * 2]! - ax,
          vy = win[c * 2 + 1]! - ay;
        const da = err[a]!,
          db = err[b]!,
          dc = err[c]!;
        // Facing is judged on the polygon GL rasterises: only an unclipped triangle is that
        // of these corners. Moving corner k by up to dk per axis changes twice the area by
        // at most this.
        const unclipped = wa === 2 && wb === 2 && wc === 2;
        let front = false;
        if (unclipped) {
          const area2 = sign * (ux * vy - uy * vx);
          const slack =
            (Math.abs(ux) + Math.abs(uy)) * (da + dc) +
            (Math.abs(vx) + Math.abs(vy)) * (da + db) +
            2 * (da + db) * (da + dc);
          if (area2 < -slack) {
            this.dropped++;
            continue;
          }
          front = area2 > slack;
        }
        // No sample inside its box (grown by the most a corner can move, and by what
        // clipping's new corners can add), or the box off screen: it would cover nothing.
        if (pattern) {
          const d = Math.max(da, db, dc) + (unclipped ? 0 : SNAP);
          const bx = ax + ux,
            by = ay + uy,
            cx = ax + vx,
            cy = ay + vy;
          const lx = Math.min(ax, bx, cx) - d,
            hx = Math.max(ax, bx, cx) + d;
          const ly = Math.min(ay, by, cy) - d,
            hy = Math.max(ay, by, cy) + d;
          let keep = false;
          for (let k = 0; k < pattern.length && !keep; k += 2) {
            const ox = pattern[k]! / 8,
              oy = pattern[k + 1]! / 8;
            const x0 = Math.max(0, Math.ceil(lx - ox)),
              x1 = Math.min(width - 1, Math.floor(hx - ox));
            const y0 = Math.max(0, Math.ceil(ly - oy)),
              y1 = Math.min(height - 1, Math.floor(hy - oy));
            // A small front-facing triangle whose box holds a few samples may still hold
            // none of them: it goes when no sample is inside all three edges, each edge
            // given the room its corners' margins could move it.
            keep =
              x0 <= x1 &&
              y0 <= y1 &&
              (!front ||
                (x1 - x0 + 1) * (y1 - y0 + 1) > 4 ||
                coversASample(ax, ay, bx, by, cx, cy, da, db, dc, sign, x0, x1, y0, y1, ox, oy));
          }
          if (!keep) {
            this.dropped++;
            continue;
          }
        }
      }
      out[written++] = a + offset;
      out[written++] = b + offset;
      out[written++] = c + offset;
    }
    return written;
  }
}

/**
 * Whether the sample at (ox, oy) of a pixel in [x0, x1] × [y0, y1] can lie inside the
 * triangle a, b, c (front facing for `sign`) once each corner has moved by up to its margin:
 * for every edge p→q, the edge function at the sample, less what the move can change it by,
 * is not below 0.
 */
function coversASample(
  ax: number,
  ay: number,
  bx: number,
  by: number,
  cx: number,
  cy: number,
  da: number,
  db: number,
  dc: number,
  sign: number,
  x0: number,
  x1: number,
  y0: number,
  y1: number,
  ox: number,
  oy: number,
): boolean {
  const edge = (
    px: number,
    py: number,
    dp: number,
    qx: number,
    qy: number,
    dq: number,
    X: number,
    Y: number,
  ): boolean => {
    const e = sign * ((qx - px) * (Y - py) - (qy - py) * (X - px));
    const room =
      (dp + dq) * (Math.abs(X - px) + Math.abs(Y - py)) +
      dp * (Math.abs(qx - px) + Math.abs(qy - py)) +
      2 * dp * (dp + dq);
    return e >= -room;
  };
  for (let j = y0; j <= y1; j++) {
    for (let i = x0; i <= x1; i++) {
      const X = i + ox,
        Y = j + oy;
      if (
        edge(ax, ay, da, bx, by, db, X, Y) &&
        edge(bx, by, db, cx, cy, dc, X, Y) &&
        edge(cx, cy, dc, ax, ay, da, X, Y)
      )
        return true;
    }
  }
  return false;
}

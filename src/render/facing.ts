// Triangles that cannot show, dropped before the draw. A rasteriser on the CPU (SwiftShader,
// llvmpipe) pays for every triangle it is given, culled or not: on the 124k-triangle bench
// scene, setting up the 58% that face away took as long as shading the rest. A GPU culls
// them for nothing, so this runs only where the context says it rasterises in software
// (Renderer's `cpuCulling`).
//
// A triangle is dropped only when the GPU would certainly draw nothing of it: unclipped, its
// window-space area, computed here from the same matrices, faces away by more than the
// vertex snapping in frame.glsl (1/16 pixel) and float rounding could turn; or, with one
// sample a pixel, no pixel centre can be inside it even with its corners moved that much.
// The rest keep their order, so the picture is the same to the bit, blending included.
import type { mat4 } from 'gl-matrix';
import type { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { VertexArray, type VertexLayout } from '../gl/vertex-array.js';
import type { Geometry } from '../scene/geometry.js';
import type { Submesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';

/** Meshes smaller than this are drawn whole: culling them would save less than it costs. */
export const FACING_MIN_TRIANGLES = 2048;

/** How far frame.glsl's snap to 1/16 pixel can move a corner, in pixels. */
const SNAP = 1 / 32;

/**
 * Float32 rounding, relative to the size of the terms summed: up to four half-ulps (2^-24)
 * for each of the GPU's three matrix products (model, view, projection), one for the
 * view-projection product this side takes instead, and the rest for the divide and the
 * viewport: 16 in all.
 */
const ROUNDING = 2 ** -20;

/** Vertices closer to the eye than this (clip w) keep their triangles: the clipper decides. */
const MIN_W = 1e-6;

/** A node or batch out of view this many frames gives its buffers back. */
export const KEEP_FRAMES = 120;

/** Drops the entries of `map` unused for KEEP_FRAMES frames, handing each to `drop`. */
export function evictStale<K, V extends { used: number }>(map: Map<K, V>, frame: number, drop: (v: V) => void): void {
  for (const [k, v] of map) {
    if (frame - v.used > KEEP_FRAMES) {
      drop(v);
      map.delete(k);
    }
  }
}

export interface FacingRange {
  vao: VertexArray;
  /** First index and index count in the culled buffer. */
  start: number;
  count: number;
}

interface Entry {
  geometry: Geometry;
  submeshes: readonly Submesh[];
  key: Float64Array;
  buffer: Buffer;
  vao: VertexArray;
  ranges: Map<Submesh, FacingRange>;
  used: number;
  /** Triangles this view leaves out. */
  dropped: number;
}

/** Per node: its geometry's front-facing triangles for the last view, in their order. */
export class FacingCuller {
  private entries = new Map<Node, Entry>();
  private visible = new VisibleTriangles();
  private scratch = new Uint32Array(0);
  private frame = 0;
  /** Triangles the last frame left out. */
  dropped = 0;

  constructor(
    private readonly ctx: GLContext,
    /** Makes a dynamic index buffer, counted with the renderer's allocations. */
    private readonly allocate: (data: Uint16Array | Uint32Array) => Buffer,
    private readonly release: (b: Buffer) => void,
    private readonly locations: Readonly<Record<string, number>>,
  ) {}

  /**
   * The range to draw for `submesh` of `node`'s geometry, the node at `model` and the
   * camera's `viewProjection`, in a `width` × `height` viewport. `frontCCW` is the winding
   * GL keeps; `centres` says each pixel has one sample, at its centre (no multisampling), so
   * a triangle that covers no pixel centre can go too. Recomputed only when the matrices,
   * viewport, winding or submesh ranges changed since the last frame. Null for a geometry
   * whose positions are not plain floats.
   */
  range(node: Node, geometry: Geometry, vertices: Buffer, submeshes: readonly Submesh[], submesh: Submesh, model: mat4, viewProjection: mat4, width: number, height: number, frontCCW: boolean, centres: boolean): FacingRange | null {
    if (!packedPositions(geometry)) return null;
    let e = this.entries.get(node);
    const key = viewKey(model, viewProjection, width, height, frontCCW, centres, submeshes);
    if (!e || e.geometry !== geometry || e.submeshes !== submeshes || !sameKey(e.key, key)) {
      e = this.build(node, e, geometry, vertices, submeshes, key, model, viewProjection, width, height, frontCCW, centres);
    }
    if (e.used !== this.frame) {
      e.used = this.frame;
      this.dropped += e.dropped;
    }
    return e.ranges.get(submesh) ?? null;
  }

  /** Starts a frame: counts afresh, and lets go of nodes long out of view. */
  beginFrame(): void {
    this.frame++;
    this.dropped = 0;
    evictStale(this.entries, this.frame, (e) => this.drop(e));
  }

  clear(): void {
    for (const e of this.entries.values()) this.drop(e);
    this.entries.clear();
  }

  /** Drops the lists of nodes drawn from `vertices`, a geometry's buffer about to be deleted. */
  releaseVertices(vertices: Buffer): void {
    for (const [node, e] of this.entries) {
      if (e.vao.vertices !== vertices) continue;
      this.drop(e);
      this.entries.delete(node);
    }
  }

  private build(node: Node, old: Entry | undefined, geometry: Geometry, vertices: Buffer, submeshes: readonly Submesh[], key: Float64Array, model: mat4, viewProjection: mat4, width: number, height: number, frontCCW: boolean, centres: boolean): Entry {
    const src = geometry.indices;
    if (this.scratch.length < src.length) this.scratch = new Uint32Array(src.length);
    const out = src instanceof Uint16Array ? new Uint16Array(this.scratch.buffer, 0, src.length) : this.scratch;
    const before = this.visible.dropped;
    this.visible.project(packedPositions(geometry)!, geometry.vertexCount, model, viewProjection, width, height, frontCCW, centres);
    const ranges = new Map<Submesh, FacingRange>();
    let written = 0;
    const spans: [Submesh, number, number][] = [];
    for (const sm of submeshes) {
      const begin = written;
      written = this.visible.append(src, sm.start, sm.count, 0, out, written);
      spans.push([sm, begin, written - begin]);
    }
    const dropped = this.visible.dropped - before;
    // A buffer is never empty; a fully culled mesh draws nothing from it.
    if (written === 0) out.fill(0, 0, 3);
    const data = out.subarray(0, Math.max(written, 3));
    let e = old;
    if (!e || e.geometry !== geometry || e.buffer.byteLength < data.byteLength || e.buffer.indexType !== (src instanceof Uint16Array ? 0x1403 : 0x1405)) {
      if (e) this.drop(e);
      // Room for a turn of the view that shows more of the mesh.
      const capacity = Math.min(src.length, Math.ceil((written * 1.25) / 3) * 3 + 3);
      const buffer = this.allocate(src instanceof Uint16Array ? new Uint16Array(capacity) : new Uint32Array(capacity));
      buffer.update(data);
      const vao = new VertexArray(this.ctx, { layout: geometry.layout as VertexLayout, vertices, indices: buffer, locations: this.locations });
      e = { geometry, submeshes, key, buffer, vao, ranges, used: -1, dropped };
    } else {
      e.buffer.update(data);
      e.submeshes = submeshes;
      e.ranges = ranges;
      e.key = key;
      e.dropped = dropped;
      e.used = -1;
    }
    for (const [sm, start, count] of spans) ranges.set(sm, { vao: e.vao, start, count });
    this.entries.set(node, e);
    return e;
  }

  private drop(e: Entry): void {
    e.vao.dispose();
    this.release(e.buffer);
  }
}

/** What a culled list depends on: both matrices, the viewport, winding, samples, and each submesh's range. */
function viewKey(model: mat4, viewProjection: mat4, width: number, height: number, frontCCW: boolean, centres: boolean, submeshes: readonly Submesh[]): Float64Array {
  const k = new Float64Array(36 + submeshes.length * 2);
  k.set(model);
  k.set(viewProjection, 16);
  k[32] = width;
  k[33] = height;
  k[34] = frontCCW ? 1 : 0;
  k[35] = centres ? 1 : 0;
  submeshes.forEach((sm, i) => {
    k[36 + i * 2] = sm.start;
    k[37 + i * 2] = sm.count;
  });
  return k;
}

function sameKey(a: Float64Array, b: Float64Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

const positions = new WeakMap<Geometry, Float32Array | null>();

/** A geometry's positions as a packed float array, read once from its interleaved vertices; null unless they are plain floats. */
export function packedPositions(g: Geometry): Float32Array | null {
  let p = positions.get(g);
  if (p === undefined) {
    const at = g.layout.attributes.find((a) => a.name === 'aPosition');
    if (!at || at.type !== 'float' || at.size < 3 || at.normalized || at.offset % 4 || g.layout.stride % 4) {
      positions.set(g, null);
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
    positions.set(g, p);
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
  private centres = true;
  /** Triangles dropped since this was made. */
  dropped = 0;

  /**
   * Puts `n` packed positions through `model`, then `viewProjection`, into window
   * coordinates of a `width` × `height` viewport. `frontCCW` is the winding GL keeps;
   * `centres` says each pixel has one sample, at its centre, so a triangle whose box holds
   * no pixel centre covers nothing.
   */
  project(pos: Float32Array, n: number, model: ArrayLike<number>, viewProjection: ArrayLike<number>, width: number, height: number, frontCCW: boolean, centres: boolean): void {
    if (this.where.length < n) {
      this.win = new Float64Array(n * 2);
      this.err = new Float64Array(n);
      this.where = new Uint8Array(n);
    }
    const { win, err, where } = this;
    const M = model, P = viewProjection;
    this.width = width;
    this.height = height;
    this.sign = frontCCW ? 1 : -1;
    this.centres = centres;
    const hw = width / 2, hh = height / 2;
    const a = Math.abs;
    // Each row of the view-projection product: the size of its terms per unit of world size,
    // and its translation.
    const rx = a(P[0]!) + a(P[4]!) + a(P[8]!), tx = a(P[12]!);
    const ry = a(P[1]!) + a(P[5]!) + a(P[9]!), ty = a(P[13]!);
    const rw = a(P[3]!) + a(P[7]!) + a(P[11]!), tw = a(P[15]!);
    for (let v = 0; v < n; v++) {
      const x = pos[v * 3]!, y = pos[v * 3 + 1]!, z = pos[v * 3 + 2]!;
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
      const nx = cx / cw, ny = cy / cw;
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
  append(indices: ArrayLike<number>, start: number, count: number, offset: number, out: Uint16Array | Uint32Array, at: number): number {
    const { win, err, where, width, height, sign, centres } = this;
    let written = at;
    const end = start + count;
    for (let t = start; t + 2 < end; t += 3) {
      const a = indices[t]!, b = indices[t + 1]!, c = indices[t + 2]!;
      const wa = where[a]!, wb = where[b]!, wc = where[c]!;
      if (wa && wb && wc) {
        const ax = win[a * 2]!, ay = win[a * 2 + 1]!;
        const ux = win[b * 2]! - ax, uy = win[b * 2 + 1]! - ay;
        const vx = win[c * 2]! - ax, vy = win[c * 2 + 1]! - ay;
        const da = err[a]!, db = err[b]!, dc = err[c]!;
        // Facing is judged on the polygon GL rasterises: only an unclipped triangle is that
        // of these corners. Moving corner k by up to dk per axis changes twice the area by
        // at most this.
        const unclipped = wa === 2 && wb === 2 && wc === 2;
        let front = false;
        if (unclipped) {
          const area2 = sign * (ux * vy - uy * vx);
          const slack = (Math.abs(ux) + Math.abs(uy)) * (da + dc) + (Math.abs(vx) + Math.abs(vy)) * (da + db) + 2 * (da + db) * (da + dc);
          if (area2 < -slack) {
            this.dropped++;
            continue;
          }
          front = area2 > slack;
        }
        // No pixel centre inside its box (grown by the most a corner can move, and by what
        // clipping's new corners can add), or the box off screen: it would cover nothing.
        if (centres) {
          const d = Math.max(da, db, dc) + (wa === 2 && wb === 2 && wc === 2 ? 0 : SNAP);
          const bx = ax + ux, by = ay + uy, cx = ax + vx, cy = ay + vy;
          const x0 = Math.max(0, Math.ceil(Math.min(ax, bx, cx) - d - 0.5)), x1 = Math.min(width - 1, Math.floor(Math.max(ax, bx, cx) + d - 0.5));
          const y0 = Math.max(0, Math.ceil(Math.min(ay, by, cy) - d - 0.5)), y1 = Math.min(height - 1, Math.floor(Math.max(ay, by, cy) + d - 0.5));
          if (x0 > x1 || y0 > y1) {
            this.dropped++;
            continue;
          }
          // A small front-facing triangle whose box holds a few pixel centres may still
          // hold none of them: it goes when no centre is inside all three edges, each edge
          // given the room its corners' margins could move it.
          if (front && (x1 - x0 + 1) * (y1 - y0 + 1) <= 4 && !coversACentre(ax, ay, bx, by, cx, cy, da, db, dc, sign, x0, x1, y0, y1)) {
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
 * Whether a pixel centre in [x0, x1] × [y0, y1] can lie inside the triangle a, b, c (front
 * facing for `sign`) once each corner has moved by up to its margin: for every edge p→q,
 * the edge function at the centre, less what the move can change it by, is not below 0.
 */
function coversACentre(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, da: number, db: number, dc: number, sign: number, x0: number, x1: number, y0: number, y1: number): boolean {
  const edge = (px: number, py: number, dp: number, qx: number, qy: number, dq: number, X: number, Y: number): boolean => {
    const e = sign * ((qx - px) * (Y - py) - (qy - py) * (X - px));
    const room = (dp + dq) * (Math.abs(X - px) + Math.abs(Y - py)) + dp * (Math.abs(qx - px) + Math.abs(qy - py)) + 2 * dp * (dp + dq);
    return e >= -room;
  };
  for (let j = y0; j <= y1; j++) {
    for (let i = x0; i <= x1; i++) {
      const X = i + 0.5, Y = j + 0.5;
      if (edge(ax, ay, da, bx, by, db, X, Y) && edge(bx, by, db, cx, cy, dc, X, Y) && edge(cx, cy, dc, ax, ay, da, X, Y)) return true;
    }
  }
  return false;
}

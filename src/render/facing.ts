// Triangles that cannot show, dropped before the draw. A rasteriser on the CPU (SwiftShader,
// llvmpipe) pays for every triangle it is given, culled or not: on the 124k-triangle bench
// scene, setting up the 58% that face away took as long as shading the rest. A GPU culls
// them for nothing, so this runs only where the context says it rasterises in software
// (Renderer's `cpuCulling`).
//
// A triangle is dropped only when the GPU would certainly draw nothing of it: its window-
// space area, computed here from the same matrices, faces away by more than the vertex
// snapping in frame.glsl (1/16 pixel) and float rounding could turn; or, with one sample a
// pixel, its box holds no pixel centre even grown by that much. The rest keep their order,
// so the picture is the same to the bit, blending included.
import type { mat4 } from 'gl-matrix';
import type { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { VertexArray, type VertexLayout } from '../gl/vertex-array.js';
import type { Geometry } from '../scene/geometry.js';
import type { Submesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';

/** Meshes smaller than this are drawn whole: culling them would save less than it costs. */
export const FACING_MIN_TRIANGLES = 2048;

/**
 * How far a snapped vertex can be from where this code puts it, in pixels: half of the
 * 1/16-pixel snap, and room for float32 rounding on the GPU.
 */
const SNAP = 1 / 32 + 1 / 256;

/** Vertices closer to the eye than this (clip w) keep their triangles: the clipper decides. */
const MIN_W = 1e-6;

/** A node out of view this many frames gives its buffer back. */
const KEEP_FRAMES = 120;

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
   * The range to draw for `submesh` of `node`'s geometry under `mvp` (model, view and
   * projection) in a `width` × `height` viewport. `frontCCW` is the winding GL keeps;
   * `centres` says each pixel has one sample, at its centre (no multisampling), so a
   * triangle that covers no pixel centre can go too.
   * Recomputed only when the matrix, viewport or winding changed since the last frame.
   * Null for a geometry whose positions are not plain floats.
   */
  range(node: Node, geometry: Geometry, vertices: Buffer, submeshes: readonly Submesh[], submesh: Submesh, mvp: mat4, width: number, height: number, frontCCW: boolean, centres: boolean): FacingRange | null {
    if (!packedPositions(geometry)) return null;
    let e = this.entries.get(node);
    const key = e?.key ?? new Float64Array(20);
    let same = e !== undefined && e.geometry === geometry && e.submeshes === submeshes && key[16] === width && key[17] === height && key[18] === (frontCCW ? 1 : 0) && key[19] === (centres ? 1 : 0);
    for (let i = 0; same && i < 16; i++) if (key[i] !== mvp[i]) same = false;
    if (!same || !e) {
      for (let i = 0; i < 16; i++) key[i] = mvp[i]!;
      key[16] = width;
      key[17] = height;
      key[18] = frontCCW ? 1 : 0;
      key[19] = centres ? 1 : 0;
      e = this.build(node, e, geometry, vertices, submeshes, key, mvp, width, height, frontCCW, centres);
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
    for (const [node, e] of this.entries) {
      if (this.frame - e.used > KEEP_FRAMES) {
        this.drop(e);
        this.entries.delete(node);
      }
    }
  }

  clear(): void {
    for (const e of this.entries.values()) this.drop(e);
    this.entries.clear();
  }

  private build(node: Node, old: Entry | undefined, geometry: Geometry, vertices: Buffer, submeshes: readonly Submesh[], key: Float64Array, m: mat4, width: number, height: number, frontCCW: boolean, centres: boolean): Entry {
    const src = geometry.indices;
    if (this.scratch.length < src.length) this.scratch = new Uint32Array(src.length);
    const out = src instanceof Uint16Array ? new Uint16Array(this.scratch.buffer, 0, src.length) : this.scratch;
    const before = this.visible.dropped;
    this.visible.project(packedPositions(geometry)!, geometry.vertexCount, m, width, height, frontCCW, centres);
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

/** The test itself: vertices projected once, then triangles kept or dropped. */
export class VisibleTriangles {
  private win = new Float64Array(0);
  private valid = new Uint8Array(0);
  private width = 0;
  private height = 0;
  private sign = 1;
  private centres = true;
  /** Triangles dropped since this was made. */
  dropped = 0;

  /** Puts `n` packed positions through `m` (model, view, projection) into window coordinates of a `width` × `height` viewport. */
  project(pos: Float32Array, n: number, m: ArrayLike<number>, width: number, height: number, frontCCW: boolean, centres: boolean): void {
    if (this.valid.length < n) {
      this.win = new Float64Array(n * 2);
      this.valid = new Uint8Array(n);
    }
    const { win, valid } = this;
    this.width = width;
    this.height = height;
    this.sign = frontCCW ? 1 : -1;
    this.centres = centres;
    const hw = width / 2, hh = height / 2;
    for (let v = 0; v < n; v++) {
      const x = pos[v * 3]!, y = pos[v * 3 + 1]!, z = pos[v * 3 + 2]!;
      const w = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
      if (!(w > MIN_W)) {
        valid[v] = 0;
        continue;
      }
      valid[v] = 1;
      win[v * 2] = ((m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / w) * hw + hw;
      win[v * 2 + 1] = ((m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / w) * hh + hh;
    }
  }

  /**
   * Writes into `out` from `at` the triangles of `indices[start, start + count)` that can
   * show in the last projection, in order, each index plus `offset`; returns the new end.
   */
  append(indices: ArrayLike<number>, start: number, count: number, offset: number, out: Uint16Array | Uint32Array, at: number): number {
    const { win, valid, width, height, sign, centres } = this;
    let written = at;
    const end = start + count;
    for (let t = start; t + 2 < end; t += 3) {
      const a = indices[t]!, b = indices[t + 1]!, c = indices[t + 2]!;
      if (valid[a] && valid[b] && valid[c]) {
        const ax = win[a * 2]!, ay = win[a * 2 + 1]!;
        const ux = win[b * 2]! - ax, uy = win[b * 2 + 1]! - ay;
        const vx = win[c * 2]! - ax, vy = win[c * 2 + 1]! - ay;
        const area2 = sign * (ux * vy - uy * vx);
        // Moving each corner by up to SNAP per axis changes twice the area by at most this.
        const slack = 2 * SNAP * (Math.abs(ux) + Math.abs(uy) + Math.abs(vx) + Math.abs(vy)) + 8 * SNAP * SNAP;
        if (area2 < -slack) {
          this.dropped++;
          continue;
        }
        // No pixel centre inside its box, or the box off screen: it would cover nothing.
        if (centres) {
          const bx = ax + ux, by = ay + uy, cx = ax + vx, cy = ay + vy;
          const x0 = Math.max(0, Math.ceil(Math.min(ax, bx, cx) - SNAP - 0.5)), x1 = Math.min(width - 1, Math.floor(Math.max(ax, bx, cx) + SNAP - 0.5));
          const y0 = Math.max(0, Math.ceil(Math.min(ay, by, cy) - SNAP - 0.5)), y1 = Math.min(height - 1, Math.floor(Math.max(ay, by, cy) + SNAP - 0.5));
          if (x0 > x1 || y0 > y1) {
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

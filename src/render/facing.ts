// Triangles that cannot show, dropped before the draw. A rasteriser on the CPU (SwiftShader,
// llvmpipe) pays for every triangle it is given, culled or not, and in a closed mesh about
// half of them face away (docs/benchmarks.md measures what leaving them out saves). A GPU culls
// them for nothing, so this runs only where the context says it rasterises in software
// (Renderer's `cpuCulling`).
//
// A triangle is dropped only when the GPU would certainly draw nothing of it, and the rest
// keep their order, so the picture is the same to the bit, blending included.
// The test itself is visible-triangles.ts; this keeps each node's kept triangles for its view.
import type { mat4 } from 'gl-matrix';
import type { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { VertexArray, type VertexLayout } from '../gl/vertex-array.js';
import type { Geometry } from '../scene/geometry.js';
import type { Submesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';
import { VisibleTriangles, packedPositions } from './visible-triangles.js';

/** Meshes smaller than this are drawn whole: culling them would save less than it costs. */
export const FACING_MIN_TRIANGLES = 2048;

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
  /** The geometry's version the lists were made from: a CPU-deformed mesh changes every frame. */
  version: number;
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
   * GL keeps; `samples` is the target's samples a pixel, and a triangle that covers none of
   * them can go too (visible-triangles.ts, SAMPLE_PATTERNS). Recomputed only when the matrices,
   * viewport, winding or submesh ranges changed since the last frame. Null for a geometry
   * whose positions are not plain floats.
   */
  range(
    node: Node,
    geometry: Geometry,
    vertices: Buffer,
    submeshes: readonly Submesh[],
    submesh: Submesh,
    model: mat4,
    viewProjection: mat4,
    width: number,
    height: number,
    frontCCW: boolean,
    samples: number,
  ): FacingRange | null {
    if (!packedPositions(geometry)) return null;
    let e = this.entries.get(node);
    const key = viewKey(model, viewProjection, width, height, frontCCW, samples, submeshes);
    if (
      !e ||
      e.geometry !== geometry ||
      e.version !== geometry.version ||
      e.submeshes !== submeshes ||
      !sameKey(e.key, key)
    ) {
      e = this.build(
        node,
        e,
        geometry,
        vertices,
        submeshes,
        key,
        model,
        viewProjection,
        width,
        height,
        frontCCW,
        samples,
      );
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

  private build(
    node: Node,
    old: Entry | undefined,
    geometry: Geometry,
    vertices: Buffer,
    submeshes: readonly Submesh[],
    key: Float64Array,
    model: mat4,
    viewProjection: mat4,
    width: number,
    height: number,
    frontCCW: boolean,
    samples: number,
  ): Entry {
    const src = geometry.indices;
    if (this.scratch.length < src.length) this.scratch = new Uint32Array(src.length);
    const out = src instanceof Uint16Array ? new Uint16Array(this.scratch.buffer, 0, src.length) : this.scratch;
    const before = this.visible.dropped;
    this.visible.project(
      packedPositions(geometry)!,
      geometry.vertexCount,
      model,
      viewProjection,
      width,
      height,
      frontCCW,
      samples,
    );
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
    if (
      !e ||
      e.geometry !== geometry ||
      e.buffer.byteLength < data.byteLength ||
      e.buffer.indexType !== (src instanceof Uint16Array ? 0x1403 : 0x1405)
    ) {
      if (e) this.drop(e);
      // Room for a turn of the view that shows more of the mesh.
      const capacity = Math.min(src.length, Math.ceil((written * 1.25) / 3) * 3 + 3);
      const buffer = this.allocate(src instanceof Uint16Array ? new Uint16Array(capacity) : new Uint32Array(capacity));
      buffer.update(data);
      const vao = new VertexArray(this.ctx, {
        layout: geometry.layout as VertexLayout,
        vertices,
        indices: buffer,
        locations: this.locations,
      });
      e = { geometry, version: geometry.version, submeshes, key, buffer, vao, ranges, used: -1, dropped };
    } else {
      e.buffer.update(data);
      e.version = geometry.version;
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
function viewKey(
  model: mat4,
  viewProjection: mat4,
  width: number,
  height: number,
  frontCCW: boolean,
  samples: number,
  submeshes: readonly Submesh[],
): Float64Array {
  const k = new Float64Array(36 + submeshes.length * 2);
  k.set(model);
  k.set(viewProjection, 16);
  k[32] = width;
  k[33] = height;
  k[34] = frontCCW ? 1 : 0;
  k[35] = samples;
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

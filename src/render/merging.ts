// Repeated meshes merged into one draw, for rasterisers on the CPU ("merge-instancing",
// Persson, GDC 2012). SwiftShader runs an instanced draw as one draw per instance, each with
// its own setup, so many small instances cost far more than the same triangles in one index
// buffer (docs/benchmarks.md, "Against the targets"). Here one index buffer holds every copy's
// indices offset by copy × vertex count, and mesh.vert (INSTANCED 2) splits gl_VertexID
// back into the copy and the vertex, fetching both from float textures. Vertices are not
// duplicated, so memory stays near that of instancing: the mesh's vertices once more, eight
// texels of matrices a copy (128 bytes), and the indices once a copy. The floats are the
// ones the instanced path reads, so the picture is the same.
import { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { DataTexture } from '../gl/data-texture.js';
import { VertexArray } from '../gl/vertex-array.js';
import type { Geometry } from '../scene/geometry.js';
import type { Submesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';
import type { mat4 } from 'gl-matrix';
import { evictStale } from './facing.js';
import { VisibleTriangles, packedPositions } from './visible-triangles.js';

/** Texels a copy takes in the instance texture: the model matrix's columns, the normal matrix's, one spare. */
const INSTANCE_TEXELS = 8;

export interface MergedDraw {
  vao: VertexArray;
  count: number;
  vertices: DataTexture;
  instances: DataTexture;
  vertexCount: number;
}

interface Batch {
  geometry: Geometry;
  nodes: Node[];
  indices: Buffer;
  vao: VertexArray;
  instances: DataTexture;
  matrices: Float32Array;
  count: number;
  /** The view its indices were culled for; null while they are all there. */
  view: Float64Array | null;
  /** Triangles that view leaves out. */
  dropped: number;
  /** The frame it was last drawn in. */
  used: number;
}

/** What culling on the CPU needs of the view (src/render/facing.ts). */
export interface MergeView {
  viewProjection: mat4;
  width: number;
  height: number;
  frontCCW: boolean;
  /** Samples a pixel, for which triangles cover none (visible-triangles.ts, SAMPLE_PATTERNS). */
  samples: number;
}

/**
 * Whether `copies` of a geometry can go through mesh.vert's merged path: float positions and
 * normals, optional float UVs, nothing else it reads, and textures of at most `maxTexels`.
 */
export function mergeable(g: Geometry, copies: number, maxTexels: number): boolean {
  const find = (n: string) => g.layout.attributes.find((a) => a.name === n);
  const ok = (n: string, size: number) => {
    const a = find(n);
    return a !== undefined && a.type === 'float' && !a.normalized && a.size >= size && a.offset % 4 === 0;
  };
  if (g.layout.stride % 4 || !ok('aPosition', 3) || !ok('aNormal', 3)) return false;
  if (find('aUv') && !ok('aUv', 2)) return false;
  // Merged indices are 32-bit: every copy's vertices must be reachable.
  return (
    !find('aColor') &&
    g.vertexCount * 2 <= maxTexels &&
    copies * INSTANCE_TEXELS <= maxTexels &&
    g.vertexCount * copies < 2 ** 31
  );
}

export class MergedBatches {
  private batches = new Map<string, Batch>();
  private vertexTextures = new Map<Geometry, { texture: DataTexture; used: number }>();
  private frame = 0;
  private visible = new VisibleTriangles();
  private scratch = new Uint32Array(0);
  /** Triangles culling left out of the draws prepared since the last `beginFrame()`. */
  dropped = 0;

  constructor(
    private readonly ctx: GLContext,
    /** Counts a buffer or texture with the renderer's allocations, and forgets it. */
    private readonly track: <T extends Buffer | DataTexture>(r: T) => T,
    private readonly release: (r: Buffer | DataTexture) => void,
  ) {}

  /**
   * The draw of `submesh` of `geometry` for each of `nodes`: its index buffer is rebuilt when
   * the copies in view change, its matrices uploaded when they move. With `view`, only the
   * triangles that can show in it are drawn, as FacingCuller draws single meshes; they are
   * chosen again when the view or a copy moves.
   */
  prepare(
    key: string,
    geometry: Geometry,
    vertices: Buffer,
    submesh: Submesh,
    nodes: readonly Node[],
    view?: MergeView,
  ): MergedDraw {
    let b = this.batches.get(key);
    const count = submesh.count * nodes.length;
    const sameNodes =
      b !== undefined &&
      b.geometry === geometry &&
      b.nodes.length === nodes.length &&
      b.nodes.every((n, i) => n === nodes[i]);
    if (!b || !sameNodes) {
      if (b) this.drop(b);
      // The buffer holds every copy's indices, or, with a view, those that can show in it.
      const merged = new Uint32Array(Math.max(count, 3));
      const culled = view ? this.cullInto(geometry, submesh, nodes, view, merged) : null;
      if (!culled) {
        const n = geometry.vertexCount;
        const src = geometry.indices;
        for (let c = 0; c < nodes.length; c++) {
          const base = c * n,
            at = c * submesh.count;
          for (let i = 0; i < submesh.count; i++) merged[at + i] = src[submesh.start + i]! + base;
        }
      }
      const indices = this.track(new Buffer(this.ctx, { kind: 'index', data: merged, usage: 'dynamic' }));
      const vao = new VertexArray(this.ctx, {
        layout: { stride: geometry.layout.stride, attributes: [] },
        vertices,
        indices,
        locations: {},
      });
      const matrices = new Float32Array(nodes.length * INSTANCE_TEXELS * 4);
      const instances = this.track(new DataTexture(this.ctx, nodes.length * INSTANCE_TEXELS));
      b = {
        geometry,
        nodes: [...nodes],
        indices,
        vao,
        instances,
        matrices,
        count: culled?.written ?? count,
        view: culled ? viewKey(view!) : null,
        dropped: culled?.dropped ?? 0,
        used: this.frame,
      };
      this.batches.set(key, b);
      this.writeMatrices(b, true);
    } else {
      const moved = this.writeMatrices(b, false);
      if (view && (moved || !sameView(b.view, view))) this.cull(b, submesh, view);
      else if (!view && b.view) this.uncull(b, submesh);
    }
    this.dropped += b.dropped;
    b.used = this.frame;
    return {
      vao: b.vao,
      count: b.count,
      vertices: this.vertexTexture(geometry),
      instances: b.instances,
      vertexCount: geometry.vertexCount,
    };
  }

  /** Starts a frame: counts afresh, and lets go of batches and vertex textures long out of view. */
  beginFrame(): void {
    this.frame++;
    this.dropped = 0;
    evictStale(this.batches, this.frame, (b) => this.drop(b));
    evictStale(this.vertexTextures, this.frame, (t) => this.release(t.texture));
  }

  clear(): void {
    for (const b of this.batches.values()) this.drop(b);
    this.batches.clear();
    for (const t of this.vertexTextures.values()) this.release(t.texture);
    this.vertexTextures.clear();
  }

  /** Drops the batches that draw from `vertices` (a geometry's buffer about to be deleted), and that geometry's vertex texture. */
  releaseVertices(vertices: Buffer, geometry: Geometry | null): void {
    for (const [k, b] of this.batches) {
      if (b.vao.vertices !== vertices) continue;
      this.drop(b);
      this.batches.delete(k);
    }
    const t = geometry && this.vertexTextures.get(geometry);
    if (t) {
      this.release(t.texture);
      this.vertexTextures.delete(geometry);
    }
  }

  /** Every copy's triangles that can show in `view`, in copy order, into `out`; null when the positions are not plain floats. */
  private cullInto(
    geometry: Geometry,
    submesh: Submesh,
    nodes: readonly Node[],
    view: MergeView,
    out: Uint32Array,
  ): { written: number; dropped: number } | null {
    const pos = packedPositions(geometry);
    if (!pos) return null;
    const before = this.visible.dropped;
    let written = 0;
    for (let c = 0; c < nodes.length; c++) {
      this.visible.project(
        pos,
        geometry.vertexCount,
        nodes[c]!.worldMatrix,
        view.viewProjection,
        view.width,
        view.height,
        view.frontCCW,
        view.samples,
      );
      written = this.visible.append(
        geometry.indices,
        submesh.start,
        submesh.count,
        c * geometry.vertexCount,
        out,
        written,
      );
    }
    if (written === 0) out.fill(0, 0, 3);
    return { written, dropped: this.visible.dropped - before };
  }

  private cull(b: Batch, submesh: Submesh, view: MergeView): void {
    const full = submesh.count * b.nodes.length;
    if (this.scratch.length < full + 3) this.scratch = new Uint32Array(full + 3);
    const culled = this.cullInto(b.geometry, submesh, b.nodes, view, this.scratch);
    if (!culled) return;
    b.indices.update(this.scratch.subarray(0, Math.max(culled.written, 3)));
    b.count = culled.written;
    b.dropped = culled.dropped;
    b.view = viewKey(view);
  }

  /** Back to every triangle of every copy. */
  private uncull(b: Batch, submesh: Submesh): void {
    const n = b.geometry.vertexCount;
    const out = new Uint32Array(submesh.count * b.nodes.length);
    for (let c = 0; c < b.nodes.length; c++)
      for (let i = 0; i < submesh.count; i++)
        out[c * submesh.count + i] = b.geometry.indices[submesh.start + i]! + c * n;
    if (out.length) b.indices.update(out);
    b.count = out.length;
    b.dropped = 0;
    b.view = null;
  }

  /** Returns whether any matrix changed (and was uploaded). */
  private writeMatrices(b: Batch, force: boolean): boolean {
    const m = b.matrices;
    let changed = force;
    for (let c = 0; c < b.nodes.length; c++) {
      const node = b.nodes[c]!;
      const o = c * INSTANCE_TEXELS * 4;
      const w = node.worldMatrix,
        q = node.normalMatrix;
      for (let i = 0; i < 16; i++) {
        if (m[o + i] !== w[i]) {
          m[o + i] = w[i]!;
          changed = true;
        }
      }
      for (let col = 0; col < 3; col++) {
        for (let r = 0; r < 3; r++) {
          const at = o + 16 + col * 4 + r;
          if (m[at] !== q[col * 3 + r]) {
            m[at] = q[col * 3 + r]!;
            changed = true;
          }
        }
      }
    }
    if (changed) b.instances.update(m);
    return changed;
  }

  /** Two texels a vertex: position and u, normal and v. */
  private vertexTexture(g: Geometry): DataTexture {
    const known = this.vertexTextures.get(g);
    if (known) {
      known.used = this.frame;
      return known.texture;
    }
    const words = new Float32Array(g.vertices);
    const stride = g.layout.stride / 4;
    const at = (n: string) => g.layout.attributes.find((a) => a.name === n);
    const p = at('aPosition')!.offset / 4,
      nrm = at('aNormal')!.offset / 4;
    const uv = at('aUv');
    const u = uv ? uv.offset / 4 : -1;
    const data = new Float32Array(g.vertexCount * 8);
    for (let v = 0; v < g.vertexCount; v++) {
      const s = v * stride,
        d = v * 8;
      data[d] = words[s + p]!;
      data[d + 1] = words[s + p + 1]!;
      data[d + 2] = words[s + p + 2]!;
      data[d + 3] = u >= 0 ? words[s + u]! : 0;
      data[d + 4] = words[s + nrm]!;
      data[d + 5] = words[s + nrm + 1]!;
      data[d + 6] = words[s + nrm + 2]!;
      data[d + 7] = u >= 0 ? words[s + u + 1]! : 0;
    }
    const texture = this.track(new DataTexture(this.ctx, g.vertexCount * 2, data));
    this.vertexTextures.set(g, { texture, used: this.frame });
    return texture;
  }

  private drop(b: Batch): void {
    b.vao.dispose();
    this.release(b.indices);
    this.release(b.instances);
  }
}

function viewKey(v: MergeView): Float64Array {
  const k = new Float64Array(20);
  k.set(v.viewProjection);
  k[16] = v.width;
  k[17] = v.height;
  k[18] = v.frontCCW ? 1 : 0;
  k[19] = v.samples;
  return k;
}

function sameView(k: Float64Array | null, v: MergeView): boolean {
  if (!k) return false;
  for (let i = 0; i < 16; i++) if (k[i] !== v.viewProjection[i]) return false;
  return k[16] === v.width && k[17] === v.height && k[18] === (v.frontCCW ? 1 : 0) && k[19] === v.samples;
}

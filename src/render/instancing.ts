// Repeated meshes in one draw call. Opaque submeshes that share a geometry, an index range,
// a material and a winding are drawn with drawElementsInstanced once there are
// INSTANCE_MIN of them: per-draw cost, not shading, is what many small copies of one object
// cost. Each instance's model and normal matrices come from a per-instance buffer that is
// uploaded only when they change.
import type { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { VertexArray, type VertexLayout } from '../gl/vertex-array.js';
import type { Node } from '../scene/node.js';

/** Fewer copies than this draw one by one, with no extra program to link. */
export const INSTANCE_MIN = 8;

/** mesh.vert's per-instance matrices (a mat4 takes locations 6–9, a mat3 10–12). */
export const INSTANCE_LOCATIONS = { aInstanceModel: 6, aInstanceNormal: 10 } as const;

const FLOATS = 16 + 9;
const INSTANCE_LAYOUT: VertexLayout = {
  stride: FLOATS * 4,
  attributes: [
    ...[0, 1, 2, 3].map((c) => ({
      name: 'aInstanceModel',
      size: 4 as const,
      type: 'float' as const,
      offset: c * 16,
      column: c,
    })),
    ...[0, 1, 2].map((c) => ({
      name: 'aInstanceNormal',
      size: 3 as const,
      type: 'float' as const,
      offset: 64 + c * 12,
      column: c,
    })),
  ],
};

interface Batch {
  buffer: Buffer;
  vao: VertexArray;
  data: Float32Array;
}

/** The per-instance buffers and vertex arrays, one per group of identical draws. */
export class InstanceBatches {
  private batches = new Map<string, Batch>();

  constructor(
    private readonly ctx: GLContext,
    /** Makes a dynamic vertex buffer of this many bytes, counted with the renderer's allocations. */
    private readonly allocate: (bytes: number) => Buffer,
    private readonly release: (b: Buffer) => void,
  ) {}

  /**
   * Writes the nodes' matrices into the group's instance buffer (uploading only what
   * changed) and returns the vertex array that draws `geometry` with them.
   */
  prepare(key: string, geometry: VertexArray, nodes: readonly Node[]): VertexArray {
    let batch = this.batches.get(key);
    if (!batch || batch.data.length < nodes.length * FLOATS || batch.vao.vertices !== geometry.vertices) {
      if (batch) this.drop(batch);
      // Room to grow without a new buffer each time one more copy comes into view.
      const capacity = 2 ** Math.ceil(Math.log2(Math.max(nodes.length, INSTANCE_MIN)));
      const buffer = this.allocate(capacity * FLOATS * 4);
      const vao = new VertexArray(this.ctx, {
        layout: geometry.layout,
        vertices: geometry.vertices,
        ...(geometry.indices ? { indices: geometry.indices } : {}),
        locations: { ...locationsOf(geometry), ...INSTANCE_LOCATIONS },
        instances: { buffer, layout: INSTANCE_LAYOUT },
      });
      batch = { buffer, vao, data: new Float32Array(capacity * FLOATS) };
      this.batches.set(key, batch);
    }
    nodes.forEach((n, i) => {
      batch.data.set(n.worldMatrix, i * FLOATS);
      batch.data.set(n.normalMatrix, i * FLOATS + 16);
    });
    batch.buffer.updateIfChanged(batch.data.subarray(0, nodes.length * FLOATS));
    return batch.vao;
  }

  clear(): void {
    for (const b of this.batches.values()) this.drop(b);
    this.batches.clear();
  }

  /** Drops the batches that draw from `vertices`, a geometry's buffer about to be deleted. */
  releaseVertices(vertices: Buffer): void {
    for (const [k, b] of this.batches) {
      if (b.vao.vertices !== vertices) continue;
      this.drop(b);
      this.batches.delete(k);
    }
  }

  private drop(b: Batch): void {
    b.vao.dispose();
    this.release(b.buffer);
  }
}

function locationsOf(v: VertexArray): Record<string, number> {
  return Object.fromEntries(v.bound.map((b) => [b.name, b.location]));
}

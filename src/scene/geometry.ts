import { ValoError } from '../errors.js';
import type { VertexAttribute, VertexLayout } from '../gl/vertex-array.js';
import { boundsOfPositions, type Bounds } from './bounds.js';

/** Attribute names valo's shaders use, with fixed locations so one vertex array fits every mode. */
export const ATTRIBUTE_LOCATIONS = {
  aPosition: 0,
  aNormal: 1,
  aUv: 2,
  aUv2: 3,
  aColor: 4,
  aBarycentric: 5,
  // Past the instanced draws' matrices (6 to 12): skinned meshes are never instanced.
  aSkinIndex: 13,
  aSkinWeight: 14,
} as const;

export type AttributeName = keyof typeof ATTRIBUTE_LOCATIONS;

export interface GeometryAttributes {
  position: Float32Array;
  normal?: Float32Array;
  uv?: Float32Array;
  uv2?: Float32Array;
  /** RGBA per vertex. */
  color?: Float32Array;
}

export interface GeometryOptions {
  vertices: ArrayBuffer;
  layout: VertexLayout;
  indices: Uint16Array | Uint32Array;
  bounds?: Bounds;
}

/**
 * Indexed, interleaved triangles in one vertex buffer: what goes to the GPU as is.
 * Normals and UVs are per vertex of this buffer, so seams are separate vertices.
 */
export class Geometry {
  readonly vertices: ArrayBuffer;
  readonly layout: VertexLayout;
  readonly indices: Uint16Array | Uint32Array;
  readonly vertexCount: number;
  /** Box around the positions; a deformed geometry's is that of its current pose. */
  bounds: Bounds;
  /** Counts rewrites of the vertex data in place (changed()), so its GPU copy follows. */
  version = 0;

  constructor(o: GeometryOptions) {
    this.vertices = o.vertices;
    this.layout = o.layout;
    this.indices = o.indices;
    this.vertexCount = o.vertices.byteLength / o.layout.stride;
    if (!Number.isInteger(this.vertexCount)) {
      throw new ValoError(
        'GEOMETRY_INVALID',
        `Vertex data of ${o.vertices.byteLength} bytes is not a whole number of ${o.layout.stride}-byte vertices.`,
      );
    }
    // A plain loop for the largest index: an iterator over large index arrays costs more.
    const idx = this.indices;
    let max = -1;
    for (let k = 0; k < idx.length; k++) if (idx[k]! > max) max = idx[k]!;
    if (max >= this.vertexCount)
      throw new ValoError(
        'GEOMETRY_INVALID',
        `Index ${idx.find((i) => i >= this.vertexCount)} points past the ${this.vertexCount} vertices.`,
      );
    this.bounds = o.bounds ?? this.computeBounds();
  }

  /** Interleaves float attributes; picks uint16 indices when they fit. */
  static fromAttributes(a: GeometryAttributes, indices?: ArrayLike<number>): Geometry {
    const count = a.position.length / 3;
    const parts: [name: string, data: Float32Array, size: 1 | 2 | 3 | 4][] = [['aPosition', a.position, 3]];
    if (a.normal) parts.push(['aNormal', a.normal, 3]);
    if (a.uv) parts.push(['aUv', a.uv, 2]);
    if (a.uv2) parts.push(['aUv2', a.uv2, 2]);
    if (a.color) parts.push(['aColor', a.color, 4]);
    const attributes: VertexAttribute[] = [];
    let offset = 0;
    for (const [name, data, size] of parts) {
      if (data.length !== count * size) {
        throw new ValoError(
          'GEOMETRY_INVALID',
          `Attribute ${name} has ${data.length} values; ${count} vertices need ${count * size}.`,
        );
      }
      attributes.push({ name, size, type: 'float', offset });
      offset += size * 4;
    }
    const stride = offset;
    const out = new Float32Array((count * stride) / 4);
    for (let v = 0; v < count; v++) {
      let o = (v * stride) / 4;
      for (const [, data, size] of parts) {
        for (let c = 0; c < size; c++) out[o++] = data[v * size + c]!;
      }
    }
    const idx = indices ?? Array.from({ length: count }, (_, i) => i);
    return new Geometry({ vertices: out.buffer, layout: { stride, attributes }, indices: makeIndices(idx, count) });
  }

  /** Says the vertex data was rewritten in place (a deformed mesh's pose), with its new bounds. */
  changed(bounds?: Bounds): void {
    this.version++;
    this.bounds = bounds ?? this.computeBounds();
  }

  /** A geometry with its own copy of these vertices and the same indices: what a deformed mesh draws. */
  copy(): Geometry {
    return new Geometry({
      vertices: this.vertices.slice(0),
      layout: this.layout,
      indices: this.indices,
      bounds: this.bounds,
    });
  }

  hasAttribute(name: AttributeName): boolean {
    return this.layout.attributes.some((a) => a.name === name);
  }

  /** Reads one float attribute back out, `size` values per vertex. */
  attribute(name: AttributeName): Float32Array | null {
    const a = this.layout.attributes.find((x) => x.name === name);
    if (!a || a.type !== 'float') return null;
    const view = new DataView(this.vertices);
    const out = new Float32Array(this.vertexCount * a.size);
    for (let v = 0; v < this.vertexCount; v++)
      for (let c = 0; c < a.size; c++)
        out[v * a.size + c] = view.getFloat32(v * this.layout.stride + a.offset + c * 4, true);
    return out;
  }

  get triangleCount(): number {
    return this.indices.length / 3;
  }

  private computeBounds(): Bounds {
    const p = this.attribute('aPosition');
    if (!p) throw new ValoError('GEOMETRY_INVALID', 'Geometry has no float aPosition attribute.');
    return boundsOfPositions(p);
  }
}

/** uint16 where every index fits, uint32 otherwise. */
export function makeIndices(indices: ArrayLike<number>, vertexCount: number): Uint16Array | Uint32Array {
  return vertexCount <= 0x10000 ? Uint16Array.from(indices) : Uint32Array.from(indices);
}

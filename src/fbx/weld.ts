import type { AttributeType, VertexAttribute, VertexLayout } from '../gl/vertex-array.js';
import { ATTRIBUTE_TYPE_BYTES } from '../gl/vertex-array.js';
import { makeIndices } from '../scene/geometry.js';

export interface WeldAttribute {
  name: string;
  size: 1 | 2 | 3 | 4;
  /** One value set per input vertex. */
  data: Float32Array | Uint16Array | Uint8Array;
  type: AttributeType;
  normalized?: boolean;
  integer?: boolean;
  /** Compared when welding but not written to the vertex buffer (morph targets). */
  keyOnly?: boolean;
}

export interface WeldResult {
  vertices: ArrayBuffer;
  layout: VertexLayout;
  indices: Uint16Array | Uint32Array;
  /** For each output vertex, the first input vertex it came from. */
  source: Uint32Array;
  vertexCount: number;
}

/**
 * Turns FBXLoader's unindexed triangles into indexed ones. Two corners merge only when
 * every attribute is bit-for-bit the same, so seams in normals, UVs or colours stay split
 * and nothing else does. Triangle order is kept, so material groups keep their ranges.
 */
export function weld(count: number, attributes: readonly WeldAttribute[]): WeldResult {
  // Each attribute as 32-bit words per vertex where it is word-aligned (float data always
  // is), else as bytes: hashing and comparing a word at a time is what keeps large meshes
  // quick to weld.
  const words = attributes.map((a) => {
    const bytesPerVertex = a.size * ATTRIBUTE_TYPE_BYTES[a.type];
    const aligned = bytesPerVertex % 4 === 0 && a.data.byteOffset % 4 === 0 && a.data.byteLength % 4 === 0;
    const view = aligned
      ? new Uint32Array(a.data.buffer, a.data.byteOffset, a.data.byteLength / 4)
      : new Uint8Array(a.data.buffer, a.data.byteOffset, a.data.byteLength);
    return { per: aligned ? bytesPerVertex / 4 : bytesPerVertex, view };
  });
  let capacity = 16;
  while (capacity < count * 2) capacity *= 2;
  const table = new Int32Array(capacity).fill(-1);
  const remap = new Uint32Array(count);
  const source = new Uint32Array(count);
  let unique = 0;

  const hashOf = (v: number): number => {
    let h = 2166136261;
    for (const w of words) {
      const base = v * w.per;
      for (let i = 0; i < w.per; i++) h = Math.imul(h ^ w.view[base + i]!, 16777619);
    }
    return (h ^ (h >>> 15)) >>> 0;
  };
  const same = (a: number, b: number): boolean => {
    for (const w of words) {
      const x = a * w.per;
      const y = b * w.per;
      for (let i = 0; i < w.per; i++) if (w.view[x + i] !== w.view[y + i]) return false;
    }
    return true;
  };

  const mask = capacity - 1;
  for (let v = 0; v < count; v++) {
    let slot = hashOf(v) & mask;
    for (;;) {
      const entry = table[slot]!;
      if (entry < 0) {
        table[slot] = unique;
        source[unique] = v;
        remap[v] = unique++;
        break;
      }
      if (same(source[entry]!, v)) {
        remap[v] = entry;
        break;
      }
      slot = (slot + 1) & mask;
    }
  }

  const written = attributes.filter((a) => !a.keyOnly);
  const layoutAttributes: VertexAttribute[] = [];
  let offset = 0;
  for (const a of written) {
    layoutAttributes.push({
      name: a.name,
      size: a.size,
      type: a.type,
      offset,
      ...(a.normalized ? { normalized: true } : {}),
      ...(a.integer ? { integer: true } : {}),
    });
    offset += Math.ceil((a.size * ATTRIBUTE_TYPE_BYTES[a.type]) / 4) * 4;
  }
  const stride = offset;
  const out = new Uint8Array(unique * stride);
  const outWords = new Uint32Array(out.buffer);
  written.forEach((a, k) => {
    const bytes = a.size * ATTRIBUTE_TYPE_BYTES[a.type];
    const at = layoutAttributes[k]!.offset;
    if (bytes % 4 === 0 && a.data.byteOffset % 4 === 0 && a.data.byteLength % 4 === 0) {
      // Word by word: no subarray per vertex.
      const src = new Uint32Array(a.data.buffer, a.data.byteOffset, a.data.byteLength / 4);
      const n = bytes / 4,
        strideWords = stride / 4,
        atWord = at / 4;
      for (let v = 0; v < unique; v++) {
        const s = source[v]! * n,
          d = v * strideWords + atWord;
        for (let i = 0; i < n; i++) outWords[d + i] = src[s + i]!;
      }
      return;
    }
    const src = new Uint8Array(a.data.buffer, a.data.byteOffset, a.data.byteLength);
    for (let v = 0; v < unique; v++) {
      const s = source[v]! * bytes,
        d = v * stride + at;
      for (let i = 0; i < bytes; i++) out[d + i] = src[s + i]!;
    }
  });
  return {
    vertices: out.buffer,
    layout: { stride, attributes: layoutAttributes },
    indices: makeIndices(remap, unique),
    source: source.slice(0, unique),
    vertexCount: unique,
  };
}

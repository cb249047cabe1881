import { describe, expect, test } from 'vitest';
import { weld } from '../../src/fbx/weld';

const f32 = (...v: number[]) => new Float32Array(v);

describe('welding', () => {
  test('identical corners merge, and triangle order is kept', () => {
    // Two triangles of a quad sharing an edge, all attributes equal at the shared corners.
    const position = f32(0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0);
    const normal = f32(...Array.from({ length: 6 }, () => [0, 0, 1]).flat());
    const r = weld(6, [
      { name: 'aPosition', size: 3, data: position, type: 'float' },
      { name: 'aNormal', size: 3, data: normal, type: 'float' },
    ]);
    expect(r.vertexCount).toBe(4);
    expect(Array.from(r.indices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(r.layout.stride).toBe(24);
  });

  test('seams in normals or UVs stay split', () => {
    // A shared corner with two different normals (a hard edge) and one with two UVs.
    const position = f32(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, -1, 0, 0);
    const normal = f32(0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 0, 0);
    const uvSame = f32(0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 1, 1);
    const r = weld(6, [
      { name: 'aPosition', size: 3, data: position, type: 'float' },
      { name: 'aNormal', size: 3, data: normal, type: 'float' },
      { name: 'aUv', size: 2, data: uvSame, type: 'float' },
    ]);
    expect(r.vertexCount).toBe(6);
    // Same positions and normals but a UV seam.
    const p2 = f32(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0);
    const n2 = f32(...Array.from({ length: 6 }, () => [0, 0, 1]).flat());
    const uv2 = f32(0, 0, 1, 0, 0, 1, 0.5, 0, 1, 0, 0, 1);
    const s = weld(6, [
      { name: 'aPosition', size: 3, data: p2, type: 'float' },
      { name: 'aNormal', size: 3, data: n2, type: 'float' },
      { name: 'aUv', size: 2, data: uv2, type: 'float' },
    ]);
    expect(s.vertexCount).toBe(4);
    expect(Array.from(s.indices)).toEqual([0, 1, 2, 3, 1, 2]);
  });

  test('key-only attributes split vertices but are not written', () => {
    const position = f32(0, 0, 0, 0, 0, 0, 0, 0, 0);
    const morph = f32(0, 0, 0, 0, 0, 0, 1, 0, 0);
    const r = weld(3, [
      { name: 'aPosition', size: 3, data: position, type: 'float' },
      { name: 'morph0', size: 3, data: morph, type: 'float', keyOnly: true },
    ]);
    expect(r.vertexCount).toBe(2);
    expect(r.layout.attributes.map((a) => a.name)).toEqual(['aPosition']);
    expect(Array.from(r.source)).toEqual([0, 2]);
  });

  test('index width is uint16 up to 65536 vertices and uint32 beyond', () => {
    for (const [n, type] of [
      [65536, Uint16Array],
      [65537, Uint32Array],
    ] as const) {
      const position = new Float32Array(n * 3);
      for (let i = 0; i < n; i++) position[i * 3] = i;
      const r = weld(n, [{ name: 'aPosition', size: 3, data: position, type: 'float' }]);
      expect(r.vertexCount).toBe(n);
      expect(r.indices).toBeInstanceOf(type);
    }
  });

  test('integer attributes interleave with floats at 4-byte alignment', () => {
    const position = f32(0, 0, 0, 1, 0, 0, 0, 1, 0);
    const skin = new Uint16Array([1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8]);
    const r = weld(3, [
      { name: 'aPosition', size: 3, data: position, type: 'float' },
      { name: 'aSkinIndex', size: 4, data: skin, type: 'ushort', integer: true },
    ]);
    expect(r.layout.stride).toBe(20);
    const view = new DataView(r.vertices);
    expect(view.getUint16(20 * 2 + 12, true)).toBe(5);
  });
});

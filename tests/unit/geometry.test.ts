import { describe, expect, test } from 'vitest';
import { vec3 } from 'gl-matrix';
import { Geometry, Material, Mesh, Node, Scene, ValoError, createBox, createSphere, makeIndices } from 'valo';

describe('geometry and scene', () => {
  test('attributes are interleaved in one buffer and read back unchanged', () => {
    const g = Geometry.fromAttributes({
      position: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
      normal: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]),
      uv: new Float32Array([0, 0, 1, 0, 0, 1]),
      color: new Float32Array([1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1]),
    });
    expect(g.layout.stride).toBe((3 + 3 + 2 + 4) * 4);
    expect(g.layout.attributes.map((a) => [a.name, a.offset])).toEqual([
      ['aPosition', 0],
      ['aNormal', 12],
      ['aUv', 24],
      ['aColor', 32],
    ]);
    expect(Array.from(g.attribute('aUv')!)).toEqual([0, 0, 1, 0, 0, 1]);
    expect(Array.from(g.attribute('aColor')!.subarray(4, 8))).toEqual([0, 1, 0, 1]);
    expect(g.indices).toBeInstanceOf(Uint16Array);
    expect(Array.from(g.bounds.max)).toEqual([1, 1, 0]);
  });

  test('indices are uint16 while they fit and uint32 beyond', () => {
    expect(makeIndices([0, 1, 2], 65536)).toBeInstanceOf(Uint16Array);
    expect(makeIndices([0, 1, 65536], 65537)).toBeInstanceOf(Uint32Array);
    expect(() => Geometry.fromAttributes({ position: new Float32Array(9) }, [0, 1, 3])).toThrowError(ValoError);
  });

  test('primitives wind counter-clockwise seen from outside', () => {
    for (const g of [createSphere(1, 12, 6), createBox(1, 2, 3)]) {
      const p = g.attribute('aPosition')!;
      const n = g.attribute('aNormal')!;
      const at = (i: number) => vec3.fromValues(p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!);
      for (let t = 0; t < g.indices.length; t += 3) {
        const [a, b, c] = [g.indices[t]!, g.indices[t + 1]!, g.indices[t + 2]!];
        const face = vec3.cross(
          vec3.create(),
          vec3.subtract(vec3.create(), at(b), at(a)),
          vec3.subtract(vec3.create(), at(c), at(a)),
        );
        if (vec3.length(face) < 1e-9) continue;
        expect(vec3.dot(face, [n[a * 3]!, n[a * 3 + 1]!, n[a * 3 + 2]!])).toBeGreaterThan(0);
      }
    }
  });

  test('submeshes must be whole triangle ranges with a material', () => {
    const g = createBox();
    expect(() => new Mesh(g, [new Material()], [{ start: 0, count: 40, materialIndex: 0 }])).toThrowError(ValoError);
    expect(() => new Mesh(g, [new Material()], [{ start: 0, count: 36, materialIndex: 1 }])).toThrow(/material 1/);
  });

  test('world matrices compose down the hierarchy, and scene bounds are world-space', () => {
    const scene = new Scene();
    const parent = new Node({ position: [10, 0, 0], scale: [2, 2, 2] });
    const child = new Node({ position: [1, 0, 0], mesh: new Mesh(createBox(1, 1, 1)) });
    parent.setEuler(0, 90, 0);
    parent.add(child);
    scene.add(parent);
    const b = scene.bounds();
    // Child at local x = 1, scaled by 2 and turned 90° about Y: world (10, 0, -2).
    expect(child.worldMatrix[12]).toBeCloseTo(10, 5);
    expect(child.worldMatrix[14]).toBeCloseTo(-2, 5);
    expect(b.min[0]).toBeCloseTo(9, 5);
    expect(b.max[2]).toBeCloseTo(-1, 5);
    child.name = 'child';
    expect(scene.find('child')).toBe(child);
  });
});

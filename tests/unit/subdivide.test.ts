import { describe, expect, test } from 'vitest';
import {
  edgeKey,
  readPolygonMesh,
  subdivide,
  subdivideOnce,
  triangulate,
  type PolygonMesh,
} from '../../src/fbx/subdivide';
import type { FBXNode } from '../../src/fbx/fbx-tree';

const cube: PolygonMesh = {
  positions: [-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1],
  faces: [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [2, 3, 7, 6],
    [1, 2, 6, 5],
    [3, 0, 4, 7],
  ],
  materials: [0, 0, 1, 1, 2, 2],
};

describe('Catmull-Clark subdivision', () => {
  test('one level of a cube: 24 quads on 26 vertices, corners pulled in to (5/9)', () => {
    const s = subdivideOnce(cube, true);
    expect(s.faces).toHaveLength(24);
    expect(s.positions.length / 3).toBe(26);
    // Catmull-Clark moves a cube corner to 5/9 of the way out, on every axis.
    expect(s.positions.slice(0, 3).map((x) => +x.toFixed(6))).toEqual([-0.555556, -0.555556, -0.555556]);
    // Face points stay at the face centres; materials follow their faces.
    expect(s.materials.filter((m) => m === 2)).toHaveLength(8);
  });

  test('an open plane keeps its corners with sharp corners, and rounds them without', () => {
    const plane: PolygonMesh = {
      positions: [0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0],
      faces: [[0, 1, 2, 3]],
      materials: [0],
    };
    expect(subdivideOnce(plane, true).positions.slice(0, 3)).toEqual([0, 0, 0]);
    // Boundary rule: 3/4 of the vertex and 1/8 of each boundary neighbour.
    expect(subdivideOnce(plane, false).positions.slice(0, 3)).toEqual([0.25, 0.25, 0]);
  });

  test('levels compound, UVs follow each face linearly, and triangles carry smooth normals', () => {
    const withUv = {
      ...cube,
      uvs: cube.faces.flatMap(() => [
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
      ]),
    };
    const s = subdivide(withUv, { levels: 2, sharpCorners: true });
    expect(s.faces).toHaveLength(96);
    const t = triangulate(s);
    expect(t.position.length / 9).toBe(192);
    expect(t.uv!.length / 2).toBe(192 * 3);
    for (let i = 0; i < t.normal.length; i += 3)
      expect(Math.hypot(t.normal[i]!, t.normal[i + 1]!, t.normal[i + 2]!)).toBeCloseTo(1, 5);
    // Normals point outwards: the same way as the position from the centre.
    for (let i = 0; i < t.position.length; i += 3)
      expect(
        t.position[i]! * t.normal[i]! + t.position[i + 1]! * t.normal[i + 1]! + t.position[i + 2]! * t.normal[i + 2]!,
      ).toBeGreaterThan(0);
  });

  test('a sharp edge stays on its line, a half-sharp one halfway, and a creased corner stays put', () => {
    const at = (m: PolygonMesh, i: number) => m.positions.slice(i * 3, i * 3 + 3).map((x) => +x.toFixed(6));
    const smooth = subdivideOnce(cube, true);
    const sharp = subdivideOnce({ ...cube, edgeSharpness: new Map([[edgeKey(0, 1), 10]]) }, true);
    const half = subdivideOnce({ ...cube, edgeSharpness: new Map([[edgeKey(0, 1), 0.5]]) }, true);
    // Edge points follow the control vertices (8), in the order edges are first met.
    const edgeIndex = (m: PolygonMesh) => {
      const pos = at(m, 0);
      expect(pos.length).toBe(3);
      return (
        8 +
        [...new Set(cube.faces.flatMap((f) => f.map((v, k) => edgeKey(v, f[(k + 1) % f.length]!))))].indexOf(
          edgeKey(0, 1),
        )
      );
    };
    const e = edgeIndex(cube);
    expect(at(sharp, e)).toEqual([0, -1, -1]);
    const s = at(smooth, e);
    expect(at(half, e)).toEqual(s.map((x, c) => +((x + [0, -1, -1][c]!) / 2).toFixed(6)));
    // The sharp edge carries on, one level less sharp, to the next level.
    expect([...sharp.edgeSharpness!.values()]).toEqual([9, 9]);
    const corner = subdivideOnce({ ...cube, vertexSharpness: [5, 0, 0, 0, 0, 0, 0, 0] }, true);
    expect(at(corner, 0)).toEqual([-1, -1, -1]);
  });

  test('a damaged cage is left to the loader: a partial vertex, or a face naming a vertex it lacks', () => {
    const geometry = (vertices: number[], index: number[]): FBXNode => ({
      name: 'Geometry',
      props: [],
      children: [
        { name: 'Vertices', props: [vertices], children: [] },
        { name: 'PolygonVertexIndex', props: [index], children: [] },
      ],
    });
    const quad = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0];
    expect(readPolygonMesh(geometry(quad, [0, 1, 2, ~3]))?.faces).toEqual([[0, 1, 2, 3]]);
    expect(readPolygonMesh(geometry([...quad, 0.5], [0, 1, 2, ~3]))).toBeNull();
    expect(readPolygonMesh(geometry(quad, [0, 1, 2, -1e308]))).toBeNull(); // it closes the face with ~-1e308, which is -1
    expect(readPolygonMesh(geometry(quad, [0, 1, 2, ~4]))).toBeNull();
  });
});

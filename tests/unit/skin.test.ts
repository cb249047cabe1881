import { describe, expect, test } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import type { FBXDocument, FBXNode } from '../../src/fbx/fbx-tree';
import { skinDeformers, type SkinDeformer } from '../../src/fbx/skin';
import { deformMesh, makeDeformable } from '../../src/scene/deform';
import { Geometry } from '../../src/scene/geometry';
import { Mesh } from '../../src/scene/mesh';
import { Node } from '../../src/scene/node';

/** The geometry as scene/deform.ts poses it: bones at the given world matrices, the mesh's node at `meshWorld`. */
function poseSkinnedGeometry(g: Geometry, deformer: SkinDeformer, boneWorlds: mat4[], meshWorld: mat4): Geometry {
  const bones = boneWorlds.map((w) => {
    const b = new Node();
    b.matrix = w;
    b.updateWorldMatrix();
    return b;
  });
  const bindTransforms = new Float32Array(bones.length * 16);
  deformer.clusters.forEach((c, i) => bindTransforms.set(c.transform, i * 16));
  const mesh = makeDeformable(new Mesh(g));
  mesh.skin = { bones, bindTransforms, method: deformer.method };
  expect(deformMesh(mesh, meshWorld)).toBe(true);
  return mesh.geometry;
}

/** Vertices with position, normal, 4 bone indices and 4 weights, as the bridge lays them out. */
function skinned(vertices: { p: number[]; n: number[]; bones: number[]; weights: number[] }[]): Geometry {
  const stride = 12 + 12 + 8 + 16;
  const buf = new ArrayBuffer(vertices.length * stride);
  const view = new DataView(buf);
  vertices.forEach((v, i) => {
    const o = i * stride;
    v.p.forEach((x, c) => view.setFloat32(o + c * 4, x, true));
    v.n.forEach((x, c) => view.setFloat32(o + 12 + c * 4, x, true));
    for (let k = 0; k < 4; k++) {
      view.setUint16(o + 24 + k * 2, v.bones[k] ?? 0, true);
      view.setFloat32(o + 32 + k * 4, v.weights[k] ?? 0, true);
    }
  });
  const layout = {
    stride,
    attributes: [
      { name: 'aPosition', size: 3 as const, type: 'float' as const, offset: 0 },
      { name: 'aNormal', size: 3 as const, type: 'float' as const, offset: 12 },
      { name: 'aSkinIndex', size: 4 as const, type: 'ushort' as const, integer: true, offset: 24 },
      { name: 'aSkinWeight', size: 4 as const, type: 'float' as const, offset: 32 },
    ],
  };
  return new Geometry({ vertices: buf, layout, indices: new Uint16Array([0, 1, 2]) });
}

const positions = (g: Geometry) => Array.from(g.attribute('aPosition')!, (x) => +x.toFixed(5));
const turnZ = (deg: number) => mat4.fromZRotation(mat4.create(), (deg * Math.PI) / 180);

describe('skinned meshes in their stored pose', () => {
  // Two bones at the origin and at x = 2, bound with the mesh at the identity.
  const bindLink = [mat4.create(), mat4.fromTranslation(mat4.create(), [2, 0, 0])];
  const linear: SkinDeformer = {
    method: 'linear',
    clusters: bindLink.map((l) => ({ transformLink: l, transform: mat4.invert(mat4.create(), l)! })),
  };
  const g = skinned([
    { p: [1, 0, 0], n: [0, 1, 0], bones: [0], weights: [1] },
    { p: [3, 0, 0], n: [0, 1, 0], bones: [1], weights: [1] },
    { p: [2, 1, 0], n: [0, 1, 0], bones: [0, 1], weights: [0.5, 0.5] },
  ]);

  test('in the bind pose nothing moves, and the base geometry is never written', () => {
    const before = positions(g);
    expect(positions(poseSkinnedGeometry(g, linear, bindLink, mat4.create()))).toEqual(before);
    poseSkinnedGeometry(g, linear, [mat4.create(), mat4.create()], mat4.create());
    expect(positions(g)).toEqual(before);
  });

  test('each vertex follows its bones by weight, and normals turn with them', () => {
    // The second bone turned 90° about its own origin.
    const bones = [mat4.create(), mat4.multiply(mat4.create(), bindLink[1]!, turnZ(90))];
    const posed = poseSkinnedGeometry(g, linear, bones, mat4.create());
    expect(positions(posed)).toEqual([1, 0, 0, 2, 1, 0, 1.5, 0.5, 0]);
    const n = posed.attribute('aNormal')!;
    expect(vec3.length([n[3]!, n[4]!, n[5]!])).toBeCloseTo(1, 6);
    expect([+n[3]!.toFixed(5), +n[4]!.toFixed(5)]).toEqual([-1, 0]);
  });

  test("weights are normalised, unweighted vertices stay with the mesh, and the result is in the mesh node's own space", () => {
    const half = skinned([
      { p: [1, 0, 0], n: [0, 0, 1], bones: [1], weights: [0.5] },
      { p: [0, 0, 0], n: [0, 0, 1], bones: [], weights: [] },
      { p: [0, 1, 0], n: [0, 0, 1], bones: [], weights: [] },
    ]);
    const meshWorld = mat4.fromTranslation(mat4.create(), [0, 0, 5]);
    const bones = [mat4.create(), mat4.fromTranslation(mat4.create(), [2, 4, 0])];
    const posed = poseSkinnedGeometry(half, linear, bones, meshWorld);
    // A lone weight of 0.5 counts as 1: the whole 4-unit lift. The mesh's own offset is taken
    // out again, so the node can keep it.
    expect(positions(posed).slice(0, 3)).toEqual([1, 4, -5]);
    expect(positions(posed).slice(3)).toEqual([0, 0, 0, 0, 1, 0]);
  });

  test('dual-quaternion blending keeps a half-twisted vertex at its distance from the axis', () => {
    const dq: SkinDeformer = { ...linear, method: 'dual-quaternion' };
    const mid = skinned([
      { p: [2, 1, 0], n: [0, 1, 0], bones: [0, 1], weights: [0.5, 0.5] },
      { p: [0, 0, 0], n: [0, 1, 0], bones: [0], weights: [1] },
      { p: [1, 0, 0], n: [0, 1, 0], bones: [0], weights: [1] },
    ]);
    // The second bone rolled 180° about the X axis through the joint: linear blending collapses the vertex onto the axis.
    const bones = [
      mat4.create(),
      mat4.multiply(mat4.create(), bindLink[1]!, mat4.fromXRotation(mat4.create(), Math.PI * 0.999)),
    ];
    const lin = poseSkinnedGeometry(mid, linear, bones, mat4.create()).attribute('aPosition')!;
    const dual = poseSkinnedGeometry(mid, dq, bones, mat4.create()).attribute('aPosition')!;
    expect(Math.hypot(lin[1]!, lin[2]!)).toBeLessThan(0.01);
    expect(Math.hypot(dual[1]!, dual[2]!)).toBeCloseTo(1, 4);
  });

  test('clusters are read in the order the skin connects them, with their SkinningType', () => {
    const matrix = (m: mat4): FBXNode => ({ name: 'x', props: [Float64Array.from(m)], children: [] });
    const cluster = (id: number, link: mat4): FBXNode => ({
      name: 'Deformer',
      props: [id, 'SubDeformer::', 'Cluster'],
      children: [
        { ...matrix(mat4.invert(mat4.create(), link)!), name: 'Transform' },
        { ...matrix(link), name: 'TransformLink' },
      ],
    });
    const doc: FBXDocument = {
      format: 'binary',
      version: 7400,
      inflated: new Map(),
      nodes: [
        {
          name: 'Objects',
          props: [],
          children: [
            {
              name: 'Deformer',
              props: [10, 'Deformer::', 'Skin'],
              children: [{ name: 'SkinningType', props: ['DualQuaternion'], children: [] }],
            },
            cluster(12, bindLink[1]!),
            cluster(11, bindLink[0]!),
          ],
        },
        {
          name: 'Connections',
          props: [],
          children: [
            { name: 'C', props: ['OO', 11, 10], children: [] },
            { name: 'C', props: ['OO', 12, 10], children: [] },
            { name: 'C', props: ['OO', 10, 5], children: [] },
          ],
        },
      ],
    } as FBXDocument;
    const d = skinDeformers(doc).get('5')!;
    expect(d.method).toBe('dual-quaternion');
    expect(d.clusters.map((c) => c.transformLink[12])).toEqual([0, 2]);
  });
});

// The pose a skinned mesh is stored in. FBXLoader keeps the bind-pose geometry and leaves the
// deformation to three.js's renderer; valo draws what the file shows, evaluated as the FBX
// SDK and ufbx do: each vertex moves by Σ wᵢ · Bᵢ · Transformᵢ, where Bᵢ is its bone's world
// matrix now and the cluster's Transform takes the mesh's space to the bone's at bind time
// (exporters write it as TransformLink⁻¹ times the mesh's bind world matrix). Weights are
// normalised, as in the FBX SDK's default Normalize link mode; a vertex that no cluster
// names stays where its mesh puts it.
import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import { Geometry } from '../scene/geometry.js';
import { child, type FBXDocument, type FBXNode } from './fbx-tree.js';

export type SkinningMethod = 'linear' | 'dual-quaternion';

export interface SkinCluster {
  /** The mesh's space to the bone's, at bind time. */
  transform: mat4;
  /** The bone's world matrix at bind time. */
  transformLink: mat4;
}

export interface SkinDeformer {
  method: SkinningMethod;
  /** In FBXLoader's bone order (the skin's Cluster children as connected), which aSkinIndex counts. */
  clusters: SkinCluster[];
}

const key = (v: unknown) => String(Number(v));

function matrixOf(n: FBXNode | undefined): mat4 | null {
  const a = n?.props[0] ?? child(n, 'a')?.props[0];
  const values = ArrayBuffer.isView(a)
    ? Array.from(a as unknown as ArrayLike<number>, Number)
    : Array.isArray(a)
      ? a.map(Number)
      : [];
  return values.length === 16 && values.every(Number.isFinite) ? (mat4.clone(values as unknown as mat4) as mat4) : null;
}

/** Each geometry's skin deformer, by geometry id, from valo's own read of the file. */
export function skinDeformers(doc: FBXDocument): Map<string, SkinDeformer> {
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const skins = new Map<string, FBXNode>();
  const clusters = new Map<string, FBXNode>();
  for (const o of objects) {
    if (o.name !== 'Deformer') continue;
    if (o.props[2] === 'Skin') skins.set(key(o.props[0]), o);
    else if (o.props[2] === 'Cluster') clusters.set(key(o.props[0]), o);
  }
  const out = new Map<string, SkinDeformer>();
  if (!skins.size) return out;
  const members = new Map<string, SkinCluster[]>();
  const connections = doc.nodes.find((n) => n.name === 'Connections')?.children ?? [];
  for (const c of connections) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [from, to] = [key(c.props[1]), key(c.props[2])];
    const cluster = clusters.get(from);
    if (cluster && skins.has(to)) {
      const transform = matrixOf(child(cluster, 'Transform')) ?? mat4.create();
      const transformLink = matrixOf(child(cluster, 'TransformLink')) ?? mat4.create();
      members.set(to, [...(members.get(to) ?? []), { transform, transformLink }]);
    }
  }
  for (const c of connections) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [from, to] = [key(c.props[1]), key(c.props[2])];
    const skin = skins.get(from);
    if (!skin || out.has(to)) continue;
    const type = String(child(skin, 'SkinningType')?.props[0] ?? 'Linear');
    out.set(to, { method: /dual/i.test(type) ? 'dual-quaternion' : 'linear', clusters: members.get(from) ?? [] });
  }
  return out;
}

/**
 * The geometry in its stored pose, in the space of the node that draws it (world matrix
 * `meshWorld`), or null when it has no skin attributes or nothing moves.
 */
export function poseSkinnedGeometry(
  g: Geometry,
  deformer: SkinDeformer,
  boneWorlds: (mat4 | undefined)[],
  meshWorld: mat4,
): Geometry | null {
  const find = (name: string) => g.layout.attributes.find((a) => a.name === name);
  const [pos, nrm, idx, wgt] = [find('aPosition'), find('aNormal'), find('aSkinIndex'), find('aSkinWeight')];
  const toLocal = mat4.invert(mat4.create(), meshWorld);
  if (!pos || !idx || !wgt || !toLocal) return null;
  // Geometry space to world space for each bone: Bᵢ · Transformᵢ.
  const bones = deformer.clusters.map((c, i) => {
    const b = boneWorlds[i];
    return b ? mat4.multiply(mat4.create(), b, c.transform) : null;
  });
  const dq = deformer.method === 'dual-quaternion' ? bones.map((m) => m && dualQuaternion(m)) : null;
  const vertices = g.vertices.slice(0);
  const view = new DataView(vertices);
  const stride = g.layout.stride;
  const m = mat4.create(),
    n = mat3.create(),
    v = vec3.create();
  const identity = mat4.create();
  let moved = false;
  // Neighbouring vertices mostly have the same bones and weights (most of a character's
  // body, nearly all of its joints): their matrices are those of the vertex before, reused.
  const lastBones = new Int32Array(4).fill(-1);
  const lastWeights = new Float32Array(4);
  let lastTotal = 0;
  let lastNormal = false;
  /** The vertex at byte `o` through m, and its normal through n. */
  const posVertex = (o: number, withNormal: boolean) => {
    vec3.set(
      v,
      view.getFloat32(o + pos.offset, true),
      view.getFloat32(o + pos.offset + 4, true),
      view.getFloat32(o + pos.offset + 8, true),
    );
    vec3.transformMat4(v, v, m);
    for (let c = 0; c < 3; c++) view.setFloat32(o + pos.offset + c * 4, v[c]!, true);
    if (withNormal && nrm) {
      vec3.set(
        v,
        view.getFloat32(o + nrm.offset, true),
        view.getFloat32(o + nrm.offset + 4, true),
        view.getFloat32(o + nrm.offset + 8, true),
      );
      vec3.normalize(v, vec3.transformMat3(v, v, n));
      for (let c = 0; c < 3; c++) view.setFloat32(o + nrm.offset + c * 4, v[c]!, true);
    }
  };
  for (let i = 0; i < g.vertexCount; i++) {
    const o = i * stride;
    let same = true;
    for (let k = 0; k < 4; k++) {
      const bone = view.getUint16(o + idx.offset + k * 2, true);
      const w = view.getFloat32(o + wgt.offset + k * 4, true);
      if (bone !== lastBones[k] || !(w === lastWeights[k])) same = false;
      lastBones[k] = bone;
      lastWeights[k] = w;
    }
    if (same) {
      if (lastTotal === 0) continue;
      posVertex(o, lastNormal);
      continue;
    }
    mat4.set(m, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    let total = 0;
    // Dual quaternion [real, dual] and, beside it, the bones' scales blended linearly.
    const blend = dq ? new Array<number>(17).fill(0) : null;
    for (let k = 0; k < 4; k++) {
      const w = view.getFloat32(o + wgt.offset + k * 4, true);
      const bone = view.getUint16(o + idx.offset + k * 2, true);
      const b = bones[bone];
      if (!(w > 0) || !b) continue;
      total += w;
      if (blend) {
        const d = dq![bone]!;
        // Keep each bone's rotation in the same hemisphere as the first, as dual-quaternion blending needs.
        const s = blend[0]! * d[0]! + blend[1]! * d[1]! + blend[2]! * d[2]! + blend[3]! * d[3]! < 0 ? -w : w;
        for (let c = 0; c < 8; c++) blend[c] = blend[c]! + s * d[c]!;
        for (let c = 8; c < 17; c++) blend[c] = blend[c]! + w * d[c]!;
      } else for (let c = 0; c < 16; c++) m[c] = m[c]! + w * b[c]!;
    }
    lastTotal = total;
    if (total === 0) continue;
    if (blend) mat4.copy(m, fromDualQuaternion(blend, total));
    else for (let c = 0; c < 16; c++) m[c] = m[c]! / total;
    mat4.multiply(m, toLocal, m);
    lastNormal = !!nrm && mat3.normalFromMat4(n, m) !== null;
    posVertex(o, lastNormal);
    moved ||= !mat4.equals(m, identity);
  }
  return moved ? new Geometry({ vertices, layout: g.layout, indices: g.indices }) : null;
}

/** A bone matrix as a unit dual quaternion [real xyzw, dual xyzw] for its rotation and translation, then its scale. */
function dualQuaternion(m: mat4): number[] {
  const r = mat4.getRotation(quat.create(), m);
  quat.normalize(r, r);
  const t = mat4.getTranslation(vec3.create(), m);
  const d = quat.multiply(quat.create(), quat.fromValues(t[0]!, t[1]!, t[2]!, 0), r);
  // What the rotation leaves of the linear part: scale (and any shear), in geometry space.
  const rest = mat3.multiply(
    mat3.create(),
    mat3.fromQuat(mat3.create(), quat.invert(quat.create(), r)),
    mat3.fromMat4(mat3.create(), m),
  );
  return [r[0]!, r[1]!, r[2]!, r[3]!, d[0]! / 2, d[1]! / 2, d[2]! / 2, d[3]! / 2, ...rest];
}

/** T · R · S from a blended dual quaternion and the blended scale part (weights summing to `total`). */
function fromDualQuaternion(b: number[], total: number): mat4 {
  const len = Math.hypot(b[0]!, b[1]!, b[2]!, b[3]!);
  const r = quat.fromValues(b[0]! / len, b[1]! / len, b[2]! / len, b[3]! / len);
  const d = quat.fromValues(b[4]! / len, b[5]! / len, b[6]! / len, b[7]! / len);
  const t = quat.multiply(quat.create(), d, quat.conjugate(quat.create(), r));
  const rs = mat3.multiply(
    mat3.create(),
    mat3.fromQuat(mat3.create(), r),
    b.slice(8, 17).map((x) => x / total) as unknown as mat3,
  );
  return mat4.fromValues(
    rs[0]!,
    rs[1]!,
    rs[2]!,
    0,
    rs[3]!,
    rs[4]!,
    rs[5]!,
    0,
    rs[6]!,
    rs[7]!,
    rs[8]!,
    0,
    2 * t[0]!,
    2 * t[1]!,
    2 * t[2]!,
    1,
  );
}

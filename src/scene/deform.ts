// A deformed mesh's vertices, on the CPU: its blend shapes at their weights now, then its
// skin, as the FBX SDK and ufbx evaluate them. Each vertex moves by Σ wᵢ · Bᵢ · Tᵢ, where Bᵢ
// is its bone's world matrix now and Tᵢ takes the mesh's geometry to the bone's space at
// bind time (FBX's cluster Transform). Weights are normalised, as in the FBX SDK's default
// Normalize link mode; a vertex that no bone holds stays where its mesh puts it. This is
// the reference every other path is held to, and the path the renderer draws today.
import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import { boundsOfPositions } from './bounds.js';
import type { Geometry } from './geometry.js';
import { Mesh, type MorphTarget, type Skin } from './mesh.js';

/** Float offsets of an attribute in a vertex, or -1. */
function floatOffset(g: Geometry, name: string): number {
  const a = g.layout.attributes.find((x) => x.name === name);
  return a ? a.offset / 4 : -1;
}

/** Whether any blend shape's weight now differs from the one its base holds. */
export function morphed(mesh: Mesh): boolean {
  const w = mesh.morphWeights;
  return !!w && !!mesh.morphTargets?.some((t, k) => t.relative && (w[k] ?? 0) !== (t.weight ?? 0));
}

/** Whether the mesh changes with its bones or its blend shape weights. */
export function isDeformable(mesh: Mesh): boolean {
  return !!mesh.base && (!!mesh.skin || !!mesh.morphTargets?.length);
}

/**
 * Rewrites the mesh's drawn geometry from its base: blend shapes at `mesh.morphWeights`, then
 * the skin from its bones' world matrices, in the space of the node that draws it (world
 * matrix `meshWorld`). Returns false where the mesh is not deformable.
 */
export function deformMesh(mesh: Mesh, meshWorld: mat4): boolean {
  const base = mesh.base;
  if (!base || !isDeformable(mesh)) return false;
  const g = mesh.geometry;
  const src = new Float32Array(base.vertices);
  const dst = new Float32Array(g.vertices);
  dst.set(src);
  const strideF = base.layout.stride / 4;
  const pos = floatOffset(base, 'aPosition');
  const nrm = floatOffset(base, 'aNormal');
  const n = base.vertexCount;
  // Blend shapes: the base holds each at its stored weight; add the change from it.
  const targets = mesh.morphTargets ?? [];
  const weights = mesh.morphWeights;
  if (pos >= 0 && weights)
    targets.forEach((t, k) => {
      const dw = (weights[k] ?? 0) - (t.weight ?? 0);
      if (!dw || !t.relative) return;
      const d = t.position;
      for (let v = 0; v < n; v++) {
        const o = v * strideF + pos;
        dst[o] = dst[o]! + dw * d[v * 3]!;
        dst[o + 1] = dst[o + 1]! + dw * d[v * 3 + 1]!;
        dst[o + 2] = dst[o + 2]! + dw * d[v * 3 + 2]!;
      }
      // Normals turn with the shape; the shaders (and the skin below) normalise them.
      const dn = t.normal;
      if (nrm < 0 || !dn || dn.length < n * 3) return;
      for (let v = 0; v < n; v++) {
        const o = v * strideF + nrm;
        dst[o] = dst[o]! + dw * dn[v * 3]!;
        dst[o + 1] = dst[o + 1]! + dw * dn[v * 3 + 1]!;
        dst[o + 2] = dst[o + 2]! + dw * dn[v * 3 + 2]!;
      }
    });
  if (mesh.skin && pos >= 0) skinVertices(base, dst, mesh.skin, meshWorld, pos, nrm);
  g.changed(
    pos >= 0 ? boundsOfPositions(dst.subarray(0, n * strideF), strideF, pos) : boundsOfPositions(new Float32Array(0)),
  );
  return true;
}

/** Each bone's matrix from geometry space to the mesh node's space: meshWorld⁻¹ · Bᵢ · Tᵢ; null for a bone that is not there. */
export function boneMatrices(skin: Skin, meshWorld: mat4): (mat4 | null)[] {
  const toLocal = mat4.invert(mat4.create(), meshWorld) ?? mat4.create();
  return skin.bones.map((b, i) => {
    const t = skin.bindTransforms.subarray(i * 16, i * 16 + 16) as unknown as mat4;
    if (t.length < 16) return null;
    return mat4.multiply(mat4.create(), toLocal, mat4.multiply(mat4.create(), b.worldMatrix, t));
  });
}

function skinVertices(base: Geometry, dst: Float32Array, skin: Skin, meshWorld: mat4, pos: number, nrm: number): void {
  const idxAttr = base.layout.attributes.find((a) => a.name === 'aSkinIndex');
  const wgt = floatOffset(base, 'aSkinWeight');
  if (!idxAttr || wgt < 0) return;
  const indices = new Uint16Array(base.vertices);
  const idx = idxAttr.offset / 2;
  const stride = base.layout.stride;
  const strideF = stride / 4,
    strideS = stride / 2;
  const bones = boneMatrices(skin, meshWorld);
  const dq = skin.method === 'dual-quaternion' ? bones.map((m) => m && dualQuaternion(m)) : null;
  const m = mat4.create(),
    nm = mat3.create();
  const lastBones = new Int32Array(4).fill(-1);
  const lastWeights = new Float32Array(4);
  let lastTotal = 0,
    lastNormal = false;
  const blend = dq ? new Array<number>(17).fill(0) : null;
  for (let i = 0; i < base.vertexCount; i++) {
    const o = i * strideF,
      oi = i * strideS + idx;
    // Neighbouring vertices mostly have the same bones and weights: reuse the last matrix.
    let same = true;
    for (let k = 0; k < 4; k++) {
      const bone = indices[oi + k]!,
        w = dst[o + wgt + k]!;
      if (bone !== lastBones[k] || !(w === lastWeights[k])) same = false;
      lastBones[k] = bone;
      lastWeights[k] = w;
    }
    if (!same) {
      for (let c = 0; c < 16; c++) m[c] = 0;
      let total = 0;
      if (blend) blend.fill(0);
      for (let k = 0; k < 4; k++) {
        const w = lastWeights[k]!;
        const b = bones[lastBones[k]!];
        if (!(w > 0) || !b) continue;
        total += w;
        if (blend) {
          const d = dq![lastBones[k]!]!;
          // Each rotation in the same hemisphere as the first, as dual-quaternion blending needs.
          const s = blend[0]! * d[0]! + blend[1]! * d[1]! + blend[2]! * d[2]! + blend[3]! * d[3]! < 0 ? -w : w;
          for (let c = 0; c < 8; c++) blend[c] = blend[c]! + s * d[c]!;
          for (let c = 8; c < 17; c++) blend[c] = blend[c]! + w * d[c]!;
        } else for (let c = 0; c < 16; c++) m[c] = m[c]! + w * b[c]!;
      }
      lastTotal = total;
      if (total > 0) {
        if (blend) mat4.copy(m, fromDualQuaternion(blend, total));
        else for (let c = 0; c < 16; c++) m[c] = m[c]! / total;
        lastNormal = nrm >= 0 && mat3.normalFromMat4(nm, m) !== null;
      }
    }
    if (lastTotal === 0) continue;
    // gl-matrix's vec3.transformMat4, then transformMat3 and normalize, written out (they
    // run for every vertex every frame) with the same operations and float32 roundings.
    const x = dst[o + pos]!,
      y = dst[o + pos + 1]!,
      z = dst[o + pos + 2]!;
    const w = m[3]! * x + m[7]! * y + m[11]! * z + m[15]! || 1.0;
    dst[o + pos] = (m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / w;
    dst[o + pos + 1] = (m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / w;
    dst[o + pos + 2] = (m[2]! * x + m[6]! * y + m[10]! * z + m[14]!) / w;
    if (lastNormal) {
      const a = dst[o + nrm]!,
        b = dst[o + nrm + 1]!,
        c = dst[o + nrm + 2]!;
      const nx = Math.fround(a * nm[0]! + b * nm[3]! + c * nm[6]!);
      const ny = Math.fround(a * nm[1]! + b * nm[4]! + c * nm[7]!);
      const nz = Math.fround(a * nm[2]! + b * nm[5]! + c * nm[8]!);
      let len = nx * nx + ny * ny + nz * nz;
      if (len > 0) len = 1 / Math.sqrt(len);
      dst[o + nrm] = nx * len;
      dst[o + nrm + 1] = ny * len;
      dst[o + nrm + 2] = nz * len;
    }
  }
}

/** A bone matrix as a unit dual quaternion [real xyzw, dual xyzw] for its rotation and translation, then its scale (3×3, column-major). */
export function dualQuaternion(m: mat4): number[] {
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
  // prettier-ignore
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

/** Every deformable mesh under `root` rewritten for the current world matrices (call root.updateWorldMatrix() first). */
export function deformAll(root: { traverse(fn: (n: { mesh?: Mesh; worldMatrix: mat4 }) => void): void }): number {
  let n = 0;
  root.traverse((node) => {
    if (node.mesh && deformMesh(node.mesh, node.worldMatrix)) n++;
  });
  return n;
}

/** The mesh with a copy of its geometry to deform and the geometry kept as its base; the mesh itself where it has one. */
export function makeDeformable(mesh: Mesh): Mesh {
  if (mesh.base) return mesh;
  const out = new Mesh(mesh.geometry.copy(), mesh.materials, mesh.submeshes, mesh.name);
  out.base = mesh.geometry;
  if (mesh.skin) out.skin = mesh.skin;
  if (mesh.morphTargets) out.morphTargets = mesh.morphTargets;
  if (mesh.morphWeights) out.morphWeights = mesh.morphWeights;
  return out;
}

/** Area-weighted vertex normals of triangles over `positions` (3 floats a vertex), unit length or zero. */
function vertexNormals(positions: Float32Array, indices: ArrayLike<number>, n: number): Float64Array {
  const out = new Float64Array(n * 3);
  for (let i = 0; i + 2 < indices.length; i += 3) {
    const a = indices[i]! * 3,
      b = indices[i + 1]! * 3,
      c = indices[i + 2]! * 3;
    const ux = positions[b]! - positions[a]!,
      uy = positions[b + 1]! - positions[a + 1]!,
      uz = positions[b + 2]! - positions[a + 2]!;
    const vx = positions[c]! - positions[a]!,
      vy = positions[c + 1]! - positions[a + 1]!,
      vz = positions[c + 2]! - positions[a + 2]!;
    const nx = uy * vz - uz * vy,
      ny = uz * vx - ux * vz,
      nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) {
      out[v] = out[v]! + nx;
      out[v + 1] = out[v + 1]! + ny;
      out[v + 2] = out[v + 2]! + nz;
    }
  }
  for (let v = 0; v < n * 3; v += 3) {
    const len = Math.hypot(out[v]!, out[v + 1]!, out[v + 2]!);
    if (len > 0) for (let c = 0; c < 3; c++) out[v + c] = out[v + c]! / len;
  }
  return out;
}

/**
 * How a relative blend shape turns the normals of `geometry` at full weight: the change in
 * area-weighted vertex normals between the stored shape and the shape with the target's
 * offsets added, per vertex. FBXLoader reads blend shapes' positions only, so valo derives
 * their normals from their shape; the vertices' own normals (hard edges and all) are what
 * this change is added to.
 */
export function morphNormals(geometry: Geometry, target: MorphTarget): Float32Array {
  const n = geometry.vertexCount;
  const base = geometry.attribute('aPosition') ?? new Float32Array(n * 3);
  const moved = new Float32Array(n * 3);
  for (let i = 0; i < n * 3; i++) moved[i] = base[i]! + (target.position[i] ?? 0);
  const before = vertexNormals(base, geometry.indices, n);
  const after = vertexNormals(moved, geometry.indices, n);
  const out = new Float32Array(n * 3);
  for (let i = 0; i < n * 3; i++) out[i] = after[i]! - before[i]!;
  return out;
}

// What a deformed mesh draws this frame. On the GPU path the vertex shader deforms the base
// geometry: blend shapes from a sparse texture of their offsets with this frame's weights,
// then the skin from the bone matrices of this frame in a float texture. Its bounds for
// culling are the base's box grown by each moved shape's largest offset, through each bone,
// which holds every weighted blend of them. On the CPU path the mesh's own copy is deformed
// (scene/deform.ts) and uploaded. Either way nothing is redone while the bones, the node
// and the weights stay as they were.
import type { DataTexture } from '../gl/data-texture.js';
import { emptyBounds, transformBounds, unionBounds, type Bounds } from '../scene/bounds.js';
import type { Geometry } from '../scene/geometry.js';
import { boneMatrices, deformMesh, dualQuaternion, morphed } from '../scene/deform.js';
import type { Mesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';
import type { GpuResources } from './resources.js';

/** Where skinned meshes are deformed: in the vertex shader, or on the CPU (the reference path). */
export type SkinningPath = 'gpu' | 'cpu';

/** Blend shapes the vertex shader applies (MORPHED). */
export interface MorphDraw {
  /** Per vertex its entries, each a target and its position and normal offsets (mesh.vert). */
  texture: DataTexture;
  /** Each target's weight change from the base's, MAX_GPU_MORPHS of them. */
  weights: Float32Array;
}

export interface DeformedDraw {
  geometry: Geometry;
  /** The bone matrices the vertex shader reads (SKINNED), on the GPU path. */
  bones?: DataTexture;
  morphs?: MorphDraw;
  bounds: Bounds;
}

/** Blend shapes a mesh may have for the vertex shader to apply them (uMorphWeights in mesh.vert). */
export const MAX_GPU_MORPHS = 256;

interface Entry {
  key: Float32Array;
  path: SkinningPath;
  draw: DeformedDraw;
}

/** Whether the vertex shader can skin this mesh: the four influences its vertices carry, blended linearly or as dual quaternions. */
export function gpuSkinnable(mesh: Mesh): boolean {
  const g = mesh.base ?? mesh.geometry;
  return !!mesh.skin && g.hasAttribute('aSkinIndex') && g.hasAttribute('aSkinWeight');
}

/** Floats a bone takes in the bone texture: a matrix, or a dual quaternion and its scale part (mesh.vert). */
function boneFloats(mesh: Mesh): number {
  return mesh.skin?.method === 'dual-quaternion' ? 20 : 16;
}

/** Whether the vertex shader can apply this mesh's blend shapes: relative ones, few enough. */
export function gpuMorphable(mesh: Mesh): boolean {
  const t = mesh.morphTargets ?? [];
  return t.length <= MAX_GPU_MORPHS && t.every((x) => x.relative);
}

/**
 * A mesh's blend shapes as mesh.vert reads them: texel v holds (first entry, count) for
 * vertex v; each entry is (target, position offset) and (normal offset). Only offsets that
 * move something are stored.
 */
export function morphTexels(mesh: Mesh): Float32Array {
  const g = mesh.base ?? mesh.geometry;
  const n = g.vertexCount;
  const targets = mesh.morphTargets ?? [];
  const moves = (t: (typeof targets)[number], v: number) => {
    for (let c = 0; c < 3; c++) if (t.position[v * 3 + c] || t.normal?.[v * 3 + c]) return true;
    return false;
  };
  let entries = 0;
  for (let v = 0; v < n; v++) for (const t of targets) if (moves(t, v)) entries++;
  const out = new Float32Array((n + entries * 2) * 4);
  let at = n;
  for (let v = 0; v < n; v++) {
    out[v * 4] = at;
    targets.forEach((t, k) => {
      if (!moves(t, v)) return;
      out[at * 4] = k;
      out.set(t.position.subarray(v * 3, v * 3 + 3), at * 4 + 1);
      if (t.normal) out.set(t.normal.subarray(v * 3, v * 3 + 3), at * 4 + 4);
      at += 2;
    });
    out[v * 4 + 1] = (at - out[v * 4]!) / 2;
  }
  return out;
}

/** Each blend shape's largest offset on each axis, for the bounds of a morphed draw. */
const reach = new WeakMap<Mesh, Float32Array>();
function morphReach(mesh: Mesh): Float32Array {
  let r = reach.get(mesh);
  if (r) return r;
  const targets = mesh.morphTargets ?? [];
  r = new Float32Array(targets.length * 3);
  targets.forEach((t, k) => {
    for (let i = 0; i < t.position.length; i++)
      r![k * 3 + (i % 3)] = Math.max(r![k * 3 + (i % 3)]!, Math.abs(t.position[i]!));
  });
  reach.set(mesh, r);
  return r;
}

export class Skinning {
  private entries = new WeakMap<Mesh, Entry>();

  constructor(private readonly resources: GpuResources) {}

  /** What `mesh`, drawn by `node` (world matrices current), draws this frame on the path asked for where it can. */
  prepare(node: Node, mesh: Mesh, path: SkinningPath): DeformedDraw {
    const moved = morphed(mesh);
    const use: SkinningPath =
      path === 'gpu' && (!mesh.skin || gpuSkinnable(mesh)) && (!moved || gpuMorphable(mesh)) ? 'gpu' : 'cpu';
    const key = poseKey(node, mesh);
    const last = this.entries.get(mesh);
    if (last && last.path === use && sameKey(last.key, key)) return last.draw;
    let draw: DeformedDraw;
    if (use === 'gpu') {
      const geometry = mesh.base!;
      const base = emptyBounds();
      unionBounds(base, geometry.bounds);
      draw = { geometry, bounds: base };
      if (moved) {
        const weights = new Float32Array(MAX_GPU_MORPHS);
        const r = morphReach(mesh);
        mesh.morphTargets!.forEach((t, k) => {
          const dw = (mesh.morphWeights![k] ?? 0) - (t.weight ?? 0);
          weights[k] = dw;
          for (let c = 0; c < 3; c++) {
            base.min[c] = base.min[c]! - Math.abs(dw) * r[k * 3 + c]!;
            base.max[c] = base.max[c]! + Math.abs(dw) * r[k * 3 + c]!;
          }
        });
        draw.morphs = { texture: this.resources.morphTexture(mesh, () => morphTexels(mesh)), weights };
      }
      if (mesh.skin) {
        const matrices = boneMatrices(mesh.skin, node.worldMatrix);
        const size = boneFloats(mesh);
        const data = new Float32Array(Math.max(matrices.length, 1) * size);
        const bounds = emptyBounds();
        unionBounds(bounds, base);
        const scratch = emptyBounds();
        matrices.forEach((m, i) => {
          if (!m) return;
          data.set(size === 16 ? m : dualQuaternion(m), i * size);
          unionBounds(bounds, transformBounds(base, m, scratch));
        });
        draw.bones = this.resources.boneTexture(mesh, data);
        draw.bounds = bounds;
      }
    } else {
      deformMesh(mesh, node.worldMatrix);
      draw = { geometry: mesh.geometry, bounds: mesh.geometry.bounds };
    }
    this.entries.set(mesh, { key, path: use, draw });
    return draw;
  }

  clear(): void {
    this.entries = new WeakMap();
  }
}

/** The node's and the bones' world matrices and the blend shape weights: what the pose depends on. */
function poseKey(node: Node, mesh: Mesh): Float32Array {
  const bones = mesh.skin?.bones ?? [];
  const weights = mesh.morphWeights ?? [];
  const key = new Float32Array(16 + bones.length * 16 + weights.length);
  key.set(node.worldMatrix);
  bones.forEach((b, i) => key.set(b.worldMatrix, 16 + i * 16));
  key.set(weights, 16 + bones.length * 16);
  return key;
}

function sameKey(a: Float32Array, b: Float32Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

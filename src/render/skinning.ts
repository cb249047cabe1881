// What a deformed mesh draws this frame. On the GPU path the vertex shader skins the base
// geometry (blend shapes, where their weights moved, applied on the CPU first) with the
// bone matrices of this frame in a float texture; its bounds for culling are the base's
// box through each bone, which holds every weighted blend of them. On the CPU path the mesh's
// own copy is deformed (scene/deform.ts) and uploaded. Either way nothing is redone while
// the bones, the node and the weights stay as they were.
import type { DataTexture } from '../gl/data-texture.js';
import { emptyBounds, transformBounds, unionBounds, type Bounds } from '../scene/bounds.js';
import type { Geometry } from '../scene/geometry.js';
import { boneMatrices, deformMesh, morphed } from '../scene/deform.js';
import type { Mesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';
import type { GpuResources } from './resources.js';

/** Where skinned meshes are deformed: in the vertex shader, or on the CPU (the reference path). */
export type SkinningPath = 'gpu' | 'cpu';

export interface DeformedDraw {
  geometry: Geometry;
  /** The bone matrices the vertex shader reads (SKINNED), on the GPU path. */
  bones?: DataTexture;
  bounds: Bounds;
}

interface Entry {
  key: Float32Array;
  path: SkinningPath;
  draw: DeformedDraw;
}

/** Whether the vertex shader can skin this mesh: linear blending of the four influences its vertices carry. */
export function gpuSkinnable(mesh: Mesh): boolean {
  const g = mesh.base ?? mesh.geometry;
  return mesh.skin?.method === 'linear' && g.hasAttribute('aSkinIndex') && g.hasAttribute('aSkinWeight');
}

export class Skinning {
  private entries = new WeakMap<Mesh, Entry>();

  constructor(private readonly resources: GpuResources) {}

  /** What `mesh`, drawn by `node` (world matrices current), draws this frame on the path asked for where it can. */
  prepare(node: Node, mesh: Mesh, path: SkinningPath): DeformedDraw {
    const use: SkinningPath = path === 'gpu' && gpuSkinnable(mesh) ? 'gpu' : 'cpu';
    const key = poseKey(node, mesh);
    const last = this.entries.get(mesh);
    if (last && last.path === use && sameKey(last.key, key)) return last.draw;
    let draw: DeformedDraw;
    if (use === 'gpu') {
      const moved = morphed(mesh);
      if (moved) deformMesh(mesh, node.worldMatrix, { skin: false });
      const geometry = moved ? mesh.geometry : mesh.base!;
      const matrices = boneMatrices(mesh.skin!, node.worldMatrix);
      const data = new Float32Array(Math.max(matrices.length, 1) * 16);
      const bounds = emptyBounds();
      unionBounds(bounds, geometry.bounds);
      const scratch = emptyBounds();
      matrices.forEach((m, i) => {
        if (!m) return;
        data.set(m, i * 16);
        unionBounds(bounds, transformBounds(geometry.bounds, m, scratch));
      });
      draw = { geometry, bones: this.resources.boneTexture(mesh, data), bounds };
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

import { ValoError } from '../errors.js';
import type { Geometry } from './geometry.js';
import { Material } from './material.js';
// Type only, and the one back-reference in scene/: a node holds its mesh, and a skinned
// mesh's bones are nodes.
import type { Node } from './node.js';

/** A range of the index buffer drawn with one material. */
export interface Submesh {
  /** First index (not byte offset). */
  start: number;
  count: number;
  materialIndex: number;
}

export type SkinningMethod = 'linear' | 'dual-quaternion';

/** Bones and what binds the geometry to them; the vertex buffer holds aSkinIndex and aSkinWeight. */
export interface Skin {
  /** In the order aSkinIndex counts them. */
  bones: Node[];
  /**
   * 16 floats per bone, column-major: the geometry's space to the bone's at bind time (FBX's
   * cluster Transform). A vertex goes to world space by its bone's world matrix times this.
   */
  bindTransforms: Float32Array;
  method: SkinningMethod;
}

/** A blend shape: per-vertex position offsets (or absolute positions) for the mesh's vertices. */
export interface MorphTarget {
  name: string;
  position: Float32Array;
  /** Offsets from the base positions (FBX's blend shapes) rather than absolute positions. */
  relative: boolean;
  /** The weight the file stores (0..1), already applied to the geometry's positions. */
  weight?: number;
  /**
   * Per-vertex normal offsets at full weight, for relative targets of meshes with normals:
   * how the target's shape turns the normals (scene/deform.ts, morphNormals).
   */
  normal?: Float32Array;
}

/** One geometry, one vertex buffer, and a submesh per material: a mesh can carry many materials. */
export class Mesh {
  name: string;
  readonly geometry: Geometry;
  materials: Material[];
  readonly submeshes: Submesh[];
  /** Bones and weights: the geometry follows the bones (scene/deform.ts). */
  skin?: Skin;
  morphTargets?: MorphTarget[];
  /** Each blend shape's weight now, 0..1; the base holds them at their stored weights. */
  morphWeights?: Float32Array;
  /**
   * The undeformed geometry of a skinned or blend-shaped mesh; `geometry` is its own copy,
   * rewritten for the pose of the bones and weights now (scene/deform.ts).
   */
  base?: Geometry;

  constructor(geometry: Geometry, materials: Material[] = [new Material()], submeshes?: Submesh[], name = 'mesh') {
    this.name = name;
    this.geometry = geometry;
    this.materials = materials.length ? materials : [new Material()];
    this.submeshes = submeshes ?? [{ start: 0, count: geometry.indices.length, materialIndex: 0 }];
    for (const s of this.submeshes) {
      if (s.start < 0 || s.count < 0 || s.start + s.count > geometry.indices.length || s.count % 3 !== 0) {
        throw new ValoError(
          'MESH_INVALID',
          `${name}: submesh [${s.start}, +${s.count}) is not a whole range of triangles in ${geometry.indices.length} indices.`,
        );
      }
      if (!this.materials[s.materialIndex]) {
        throw new ValoError(
          'MESH_INVALID',
          `${name}: submesh uses material ${s.materialIndex}, but the mesh has ${this.materials.length}.`,
        );
      }
    }
  }
}

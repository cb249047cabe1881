import { mat3, mat4, quat, vec3 } from 'gl-matrix';
import { emptyBounds, transformBounds, unionBounds, type Bounds } from './bounds.js';
import type { Camera } from './camera.js';
import type { Light } from './light.js';
import type { Mesh } from './mesh.js';
import type { TransformRig } from './transform-rig.js';

export interface NodeOptions {
  name?: string;
  position?: vec3 | [number, number, number];
  rotation?: quat | [number, number, number, number];
  scale?: vec3 | [number, number, number];
  mesh?: Mesh;
  light?: Light;
  camera?: Camera;
  children?: Node[];
}

/** A transform in a hierarchy, optionally carrying a mesh, a light or a camera. */
export class Node {
  name: string;
  readonly position: vec3;
  readonly rotation: quat;
  readonly scale: vec3;
  /** When set, used as the local matrix instead of position/rotation/scale (keeps shear). */
  matrix: mat4 | null = null;
  /**
   * The FBX transform `matrix` was composed from (scene/transform-rig.ts), where the node came
   * from one: animation composes it again with the clip's channels, and recomposes the
   * children whose inherited scale depends on it.
   */
  rig?: TransformRig;
  visible = true;
  /** Its mesh casts shadows, where the renderer draws them; default true, as the FBX SDK's `Casts Shadows`. */
  castShadow = true;
  /** Its mesh is darkened by shadows, where the renderer draws them; default true, as `Receive Shadows`. */
  receiveShadow = true;
  mesh?: Mesh;
  light?: Light;
  camera?: Camera;
  parent: Node | null = null;
  readonly children: Node[] = [];
  readonly localMatrix = mat4.create();
  readonly worldMatrix = mat4.create();
  /** Inverse transpose of the world matrix's 3x3 part, for normals. */
  readonly normalMatrix = mat3.create();

  constructor(o: NodeOptions = {}) {
    this.name = o.name ?? '';
    this.position = vec3.clone(o.position ?? [0, 0, 0]);
    this.rotation = quat.clone(o.rotation ?? [0, 0, 0, 1]);
    this.scale = vec3.clone(o.scale ?? [1, 1, 1]);
    this.mesh = o.mesh;
    this.light = o.light;
    this.camera = o.camera;
    for (const c of o.children ?? []) this.add(c);
  }

  add(child: Node): this {
    child.parent?.remove(child);
    child.parent = this;
    this.children.push(child);
    return this;
  }

  remove(child: Node): this {
    const i = this.children.indexOf(child);
    if (i >= 0) {
      this.children.splice(i, 1);
      child.parent = null;
    }
    return this;
  }

  /** Depth-first, parents before children. Return false to skip a subtree. */
  traverse(fn: (node: Node) => boolean | void): void {
    if (fn(this) === false) return;
    for (const c of this.children) c.traverse(fn);
  }

  find(name: string): Node | undefined {
    let found: Node | undefined;
    this.traverse((n) => {
      if (found) return false;
      if (n.name === name) found = n;
    });
    return found;
  }

  /** Recomputes local and world matrices for this subtree. */
  updateWorldMatrix(parentWorld?: mat4): void {
    if (this.matrix) mat4.copy(this.localMatrix, this.matrix);
    else mat4.fromRotationTranslationScale(this.localMatrix, this.rotation, this.position, this.scale);
    if (parentWorld) mat4.multiply(this.worldMatrix, parentWorld, this.localMatrix);
    else mat4.copy(this.worldMatrix, this.localMatrix);
    mat3.normalFromMat4(this.normalMatrix, this.worldMatrix);
    for (const c of this.children) c.updateWorldMatrix(this.worldMatrix);
  }

  /** World box around the visible meshes of this subtree, from the current world matrices. */
  worldBounds(): Bounds {
    const b = emptyBounds();
    this.traverse((n) => {
      if (!n.visible) return false;
      if (n.mesh) unionBounds(b, transformBounds(n.mesh.geometry.bounds, n.worldMatrix));
    });
    return b;
  }

  /** Sets rotation from Euler angles in degrees, applied X then Y then Z. */
  setEuler(x: number, y: number, z: number): this {
    quat.fromEuler(this.rotation, x, y, z);
    return this;
  }
}

import { mat4, vec3, vec4, type ReadonlyVec3 } from 'gl-matrix';
import { boundsCenter, boundsRadius, isEmptyBounds, type Bounds } from './bounds.js';

export type Projection = 'perspective' | 'orthographic';

export interface CameraOptions {
  projection?: Projection;
  /** Vertical field of view in degrees. */
  fov?: number;
  near?: number;
  far?: number;
  aspect?: number;
  /** Height of the view in world units, for orthographic projection. */
  orthoHeight?: number;
  position?: [number, number, number];
  target?: [number, number, number];
  up?: [number, number, number];
}

export interface Ray {
  origin: vec3;
  direction: vec3;
}

/** A look-at camera. Call `update()` (the renderer does) after changing its fields. */
export class Camera {
  projection: Projection;
  fov: number;
  near: number;
  far: number;
  aspect: number;
  orthoHeight: number;
  readonly position: vec3;
  readonly target: vec3;
  readonly up: vec3;
  readonly viewMatrix = mat4.create();
  readonly projectionMatrix = mat4.create();
  readonly viewProjection = mat4.create();
  readonly inverseViewProjection = mat4.create();

  constructor(o: CameraOptions = {}) {
    this.projection = o.projection ?? 'perspective';
    this.fov = o.fov ?? 45;
    this.near = o.near ?? 0.1;
    this.far = o.far ?? 1000;
    this.aspect = o.aspect ?? 1;
    this.orthoHeight = o.orthoHeight ?? 10;
    this.position = vec3.clone(o.position ?? [0, 0, 5]);
    this.target = vec3.clone(o.target ?? [0, 0, 0]);
    this.up = vec3.clone(o.up ?? [0, 1, 0]);
    this.update();
  }

  lookAt(eye: ReadonlyVec3, target: ReadonlyVec3, up: ReadonlyVec3 = this.up): this {
    vec3.copy(this.position, eye);
    vec3.copy(this.target, target);
    vec3.copy(this.up, up);
    return this.update();
  }

  update(): this {
    mat4.lookAt(this.viewMatrix, this.position, this.target, this.up);
    if (this.projection === 'perspective') {
      mat4.perspective(this.projectionMatrix, (this.fov * Math.PI) / 180, this.aspect, this.near, this.far);
    } else {
      const h = this.orthoHeight / 2;
      const w = h * this.aspect;
      mat4.ortho(this.projectionMatrix, -w, w, -h, h, this.near, this.far);
    }
    mat4.multiply(this.viewProjection, this.projectionMatrix, this.viewMatrix);
    mat4.invert(this.inverseViewProjection, this.viewProjection);
    return this;
  }

  /** Unit vector from the camera towards its target. */
  forward(out = vec3.create()): vec3 {
    return vec3.normalize(out, vec3.subtract(out, this.target, this.position));
  }

  distance(): number {
    return vec3.distance(this.position, this.target);
  }

  /**
   * Frames `bounds` so its bounding sphere fits the narrower of the two fields of view,
   * keeping the current view direction unless one is given. Near and far follow the size.
   */
  fitToBounds(bounds: Bounds, o: { direction?: ReadonlyVec3; padding?: number } = {}): this {
    if (isEmptyBounds(bounds)) return this;
    const center = boundsCenter(bounds);
    const radius = Math.max(boundsRadius(bounds), 1e-6);
    const padding = o.padding ?? 1.1;
    const dir = vec3.normalize(vec3.create(), o.direction ?? vec3.subtract(vec3.create(), this.position, this.target));
    if (!Number.isFinite(dir[0]!) || vec3.length(dir) === 0) vec3.set(dir, 0, 0, 1);
    const vfov = (this.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.aspect);
    const half = Math.min(vfov, hfov) / 2;
    const distance = this.projection === 'perspective' ? (radius * padding) / Math.sin(half) : radius * 4;
    this.orthoHeight = (2 * radius * padding) / Math.min(1, this.aspect);
    vec3.copy(this.target, center);
    vec3.scaleAndAdd(this.position, center, dir, distance);
    this.near = Math.max(distance - radius * 2, radius * 0.01);
    this.far = distance + radius * 4;
    return this.update();
  }

  /** The ray through a point given in CSS pixels of a viewport `width` × `height`, y down. */
  screenRay(x: number, y: number, width: number, height: number): Ray {
    const nx = (x / width) * 2 - 1;
    const ny = 1 - (y / height) * 2;
    const near = vec4.transformMat4(vec4.create(), [nx, ny, -1, 1], this.inverseViewProjection);
    const far = vec4.transformMat4(vec4.create(), [nx, ny, 1, 1], this.inverseViewProjection);
    const a = vec3.fromValues(near[0]! / near[3]!, near[1]! / near[3]!, near[2]! / near[3]!);
    const b = vec3.fromValues(far[0]! / far[3]!, far[1]! / far[3]!, far[2]! / far[3]!);
    return { origin: a, direction: vec3.normalize(b, vec3.subtract(b, b, a)) };
  }

  /** World point to normalised device coordinates (x, y, z in -1..1 when visible). */
  project(p: ReadonlyVec3): vec3 {
    const v = vec4.transformMat4(vec4.create(), [p[0]!, p[1]!, p[2]!, 1], this.viewProjection);
    return vec3.fromValues(v[0]! / v[3]!, v[1]! / v[3]!, v[2]! / v[3]!);
  }
}

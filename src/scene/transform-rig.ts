// A node's local matrix from FBX's transform model, as the FBX SDK composes it:
//   T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ · Soff · Sp · S · Sp⁻¹
// with the parent's scale inherited as InheritType says. FBXLoader computes the same
// matrix, then decomposes it into position, rotation and scale, which loses the shear that
// a rotated child of a non-uniformly scaled parent has; valo keeps the whole matrix, from
// the parent's own exact world matrix. The FBX bridge composes each model's stored
// transform with it, and animation (clip.ts) each animated one, every frame.
import { mat4, vec3 } from 'gl-matrix';

/** A node's transform in FBX's model: what FBXLoader keeps in `userData.transformData`. */
export interface TransformRig {
  translation?: number[];
  rotation?: number[];
  preRotation?: number[];
  postRotation?: number[];
  scale?: number[];
  scalingOffset?: number[];
  scalingPivot?: number[];
  rotationOffset?: number[];
  rotationPivot?: number[];
  /** three.js's intrinsic order for the FBX extrinsic RotationOrder (`ZYX` for FBX's XYZ). */
  eulerOrder?: string;
  /** 0 RrSs (parent scale after child rotation), 1 RSrs (plain composition), 2 Rrs (parent scale ignored). */
  inheritType?: number;
  /** Where set, the rotation itself, in place of `rotation` and `eulerOrder` (quaternion interpolation). */
  rotationMatrix?: mat4;
}

/** The rig's vector members, in the order .valo readers check them (native/FORMAT.md). */
export const RIG_VECTORS = [
  'translation',
  'rotation',
  'preRotation',
  'postRotation',
  'scale',
  'scalingOffset',
  'scalingPivot',
  'rotationOffset',
  'rotationPivot',
] as const;

const DEG = Math.PI / 180;

/** Rotation from Euler angles in degrees, applied as three.js's intrinsic `order` (M = R1 · R2 · R3). */
export function eulerMatrix(deg: readonly number[], order = 'ZYX'): mat4 {
  const m = mat4.create();
  for (const axis of order) {
    const i = axis === 'X' ? 0 : axis === 'Y' ? 1 : 2;
    const a = (deg[i] ?? 0) * DEG;
    if (axis === 'X') mat4.rotateX(m, m, a);
    else if (axis === 'Y') mat4.rotateY(m, m, a);
    else mat4.rotateZ(m, m, a);
  }
  return m;
}

/**
 * What a node hands its children: its world matrix, that matrix without the node's own
 * scale, and the scale its children inherit component by component (ufbx's inherit_scale).
 */
export interface RigState {
  world: mat4;
  unscaled: mat4;
  inheritScale: vec3;
  /** For Rrs children: whose inherit scale they take (ufbx's inherit_scale_node), or null for none. */
  scaleSource: vec3 | null;
}

/** The state above a tree's root: nothing. */
export function rootState(): RigState {
  return { world: mat4.create(), unscaled: mat4.create(), inheritScale: vec3.fromValues(1, 1, 1), scaleSource: null };
}

/** The state of a node whose local matrix is plain, not made from a rig: plain composition. */
export function plainState(local: mat4, parent: RigState): RigState {
  const s = mat4.getScaling(vec3.create(), local);
  const u = mat4.clone(local);
  for (let c = 0; c < 3; c++)
    for (let k = 0; k < 3; k++) u[c * 4 + k] = s[c]! > 0 ? u[c * 4 + k]! / s[c]! : u[c * 4 + k]!;
  return {
    world: mat4.multiply(mat4.create(), parent.world, local),
    unscaled: mat4.multiply(u, parent.world, u),
    inheritScale: s,
    scaleSource: null,
  };
}

const scratch = { a: mat4.create(), b: mat4.create(), rotation: mat4.create() };

/**
 * The rig's transform in its parent's frame, T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ ·
 * Soff · Sp · S · Sp⁻¹, as translation, rotation matrix and scale (the matrix is R·S, pivots
 * only move its translation).
 */
function rigParts(t: TransformRig): { translation: vec3; rotation: mat4; scale: vec3 } {
  const rotation = mat4.multiply(
    scratch.rotation,
    eulerMatrix(t.preRotation ?? [0, 0, 0], 'ZYX'),
    t.rotationMatrix ?? eulerMatrix(t.rotation ?? [0, 0, 0], t.eulerOrder ?? 'ZYX'),
  );
  const post = mat4.invert(scratch.a, eulerMatrix(t.postRotation ?? [0, 0, 0], 'ZYX')) ?? mat4.identity(scratch.a);
  mat4.multiply(rotation, rotation, post);
  const scale = vec3.fromValues(t.scale?.[0] ?? 1, t.scale?.[1] ?? 1, t.scale?.[2] ?? 1);
  const v = (x?: readonly number[]) => vec3.fromValues(x?.[0] ?? 0, x?.[1] ?? 0, x?.[2] ?? 0);
  // The origin through Sp⁻¹, S, Sp, Soff, Rp⁻¹, R, Rp, Roff and T.
  const sp = v(t.scalingPivot),
    rp = v(t.rotationPivot);
  const p = vec3.negate(vec3.create(), sp);
  vec3.multiply(p, p, scale);
  vec3.add(p, p, sp);
  vec3.add(p, p, v(t.scalingOffset));
  vec3.subtract(p, p, rp);
  vec3.transformMat4(p, p, rotation);
  vec3.add(p, p, rp);
  vec3.add(p, p, v(t.rotationOffset));
  vec3.add(p, p, v(t.translation));
  return { translation: p, rotation: mat4.clone(rotation), scale };
}

/** T · R · S from a translation, a rotation matrix and a scale. */
function compose(out: mat4, t: vec3, r: mat4, s: vec3): mat4 {
  mat4.copy(out, r);
  for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) out[c * 4 + k] = out[c * 4 + k]! * s[c]!;
  out[12] = t[0]!;
  out[13] = t[1]!;
  out[14] = t[2]!;
  return out;
}

/**
 * The rig's local matrix under its parent's state, and its own state for its children, as
 * ufbx composes FBX's inherit types (and its test suite checks them against the FBX SDK):
 * RSrs (1) is plain composition; RrSs (0) takes its parent's scale component by component,
 * on the parent's unscaled frame, so a rotated child of a non-uniformly scaled parent is not
 * sheared; Rrs (2) leaves the parent's own scale out. A missing InheritType is RSrs.
 */
export function composeRig(t: TransformRig, parent: RigState): { local: mat4; state: RigState } {
  const { translation, rotation, scale } = rigParts(t);
  const mode = t.inheritType ?? 1;
  if (mode !== 0 && mode !== 2) {
    const local = compose(mat4.create(), translation, rotation, scale);
    const unscaledLocal = compose(scratch.b, translation, rotation, vec3.fromValues(1, 1, 1));
    return {
      local,
      state: {
        world: mat4.multiply(mat4.create(), parent.world, local),
        unscaled: mat4.multiply(mat4.create(), parent.world, unscaledLocal),
        inheritScale: scale,
        scaleSource: null,
      },
    };
  }
  const source = mode === 0 ? parent.inheritScale : parent.scaleSource;
  const s = source ? vec3.multiply(vec3.create(), scale, source) : scale;
  const tr = vec3.multiply(vec3.create(), translation, parent.inheritScale);
  const world = mat4.multiply(mat4.create(), parent.unscaled, compose(scratch.b, tr, rotation, s));
  const unscaled = mat4.multiply(
    mat4.create(),
    parent.unscaled,
    compose(scratch.b, tr, rotation, vec3.fromValues(1, 1, 1)),
  );
  const inv = mat4.invert(mat4.create(), parent.world);
  const local = inv ? mat4.multiply(inv, inv, world) : mat4.clone(world);
  return { local, state: { world, unscaled, inheritScale: s, scaleSource: source } };
}

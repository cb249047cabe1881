// A clip: what one animation stack of a file moves, as curves on valo's own objects. Node
// transforms take their Lcl translation, rotation and scaling from curves and the rest of
// their transform (pivots, offsets, pre- and post-rotation, rotation order, inheritance)
// from the rig the file stores; blend shapes take weights, lights intensity and colour, and
// cameras their field of view. sampleClip() evaluates a clip at a time into a pose, and
// applyPose() puts a pose on the scene: local matrices, weights, lights, then deformation.
import { mat4, quat, vec3 } from 'gl-matrix';
import { srgbToLinear } from '../image/mipmaps.js';
import type { AnimationCurve } from './curve.js';
import type { Camera } from './camera.js';
import type { Light } from './light.js';
import type { Mesh } from './mesh.js';
import type { Node } from './node.js';
import { composeRig, eulerMatrix, plainState, rootState, type RigState, type TransformRig } from './transform-rig.js';

/** Three curves, X, Y and Z, any of which may be missing (that axis keeps its stored value). */
export type CurveTriple = readonly [AnimationCurve | null, AnimationCurve | null, AnimationCurve | null];

export interface TransformTrack {
  node: Node;
  /** The node's stored transform, which the curves' channels replace. */
  rig: TransformRig;
  translation: CurveTriple | null;
  rotation: CurveTriple | null;
  scale: CurveTriple | null;
}

export interface WeightTrack {
  mesh: Mesh;
  /** Index into mesh.morphTargets. */
  target: number;
  /** Percent, as FBX's DeformPercent (0..100). */
  curve: AnimationCurve;
}

export interface LightTrack {
  light: Light;
  /** FBX's Intensity (percent), or null where only the colour moves. */
  intensity: AnimationCurve | null;
  /** sRGB colour channels, turned linear as the bridge turns stored ones. */
  color: CurveTriple | null;
}

export interface CameraTrack {
  camera: Camera;
  /** Vertical field of view, degrees. */
  fov: AnimationCurve;
}

/** How rotation curves are evaluated between keys. */
export type RotationInterpolation = 'euler' | 'quaternion';

export class Clip {
  name: string;
  /** Seconds on the file's time line where the clip starts; clip time 0 is this. */
  readonly start: number;
  readonly duration: number;
  /** Frames per second of the file's time mode. */
  readonly frameRate: number;
  readonly transforms: TransformTrack[];
  readonly weights: WeightTrack[];
  readonly lights: LightTrack[];
  readonly cameras: CameraTrack[];

  constructor(o: {
    name: string;
    start: number;
    duration: number;
    frameRate: number;
    transforms?: TransformTrack[];
    weights?: WeightTrack[];
    lights?: LightTrack[];
    cameras?: CameraTrack[];
  }) {
    this.name = o.name;
    this.start = o.start;
    this.duration = Math.max(0, o.duration);
    this.frameRate = o.frameRate > 0 ? o.frameRate : 30;
    this.transforms = o.transforms ?? [];
    this.weights = o.weights ?? [];
    this.lights = o.lights ?? [];
    this.cameras = o.cameras ?? [];
  }

  /** Animated properties, counted as FBX counts curve nodes: one per vector or number. */
  get channels(): number {
    let n = 0;
    for (const t of this.transforms) n += (t.translation ? 1 : 0) + (t.rotation ? 1 : 0) + (t.scale ? 1 : 0);
    for (const l of this.lights) n += (l.intensity ? 1 : 0) + (l.color ? 1 : 0);
    return n + this.weights.length + this.cameras.length;
  }

  /** Whether it animates this node's transform. */
  animates(node: Node): boolean {
    return this.transforms.some((t) => t.node === node);
  }
}

/** A clip evaluated at one time: each track's values, in the clip's track order. */
export interface ClipPose {
  clip: Clip;
  /** Seconds from the clip's start. */
  time: number;
  /** Per transform track: translation, rotation (Euler degrees), scale. */
  trs: Float64Array;
  /** Per transform track, where rotation is interpolated as quaternions: xyzw; else empty. */
  quaternions: Float64Array;
  weights: Float64Array;
  lights: Float64Array;
  fovs: Float64Array;
}

function triple(
  c: CurveTriple | null,
  t: number,
  stored: readonly number[] | undefined,
  d: number,
  out: Float64Array,
  at: number,
): void {
  for (let i = 0; i < 3; i++) {
    const curve = c?.[i];
    out[at + i] = curve ? curve.evaluate(t) : (stored?.[i] ?? d);
  }
}

/** The rotation keys either side of `t`, from all three curves, for quaternion interpolation. */
function bracket(c: CurveTriple, t: number): [number, number] | null {
  let lo = -Infinity,
    hi = Infinity;
  for (const curve of c) {
    if (!curve) continue;
    const times = curve.keys.times;
    for (let i = 0; i < times.length; i++) {
      const k = times[i]!;
      if (k <= t && k > lo) lo = k;
      if (k >= t && k < hi) hi = k;
    }
  }
  return Number.isFinite(lo) && Number.isFinite(hi) ? [lo, hi] : null;
}

/** The clip's values at `time` seconds from its start. */
export function sampleClip(clip: Clip, time: number, rotation: RotationInterpolation = 'euler'): ClipPose {
  const t = clip.start + time;
  const n = clip.transforms.length;
  const trs = new Float64Array(n * 9);
  const quaternions = new Float64Array(rotation === 'quaternion' ? n * 4 : 0);
  clip.transforms.forEach((track, i) => {
    const r = track.rig;
    triple(track.translation, t, r.translation, 0, trs, i * 9);
    triple(track.rotation, t, r.rotation, 0, trs, i * 9 + 3);
    triple(track.scale, t, r.scale, 1, trs, i * 9 + 6);
    if (rotation !== 'quaternion') return;
    // three.js's way: keys turned to quaternions, slerped between.
    const span = track.rotation ? bracket(track.rotation, t) : null;
    const order = r.eulerOrder ?? 'ZYX';
    const q = (at: number) => {
      const e = new Float64Array(3);
      triple(track.rotation, at, r.rotation, 0, e, 0);
      return mat4.getRotation(quat.create(), eulerMatrix(Array.from(e), order));
    };
    let out: quat;
    if (!span || span[0] === span[1]) out = q(t);
    else out = quat.slerp(quat.create(), q(span[0]), q(span[1]), (t - span[0]) / (span[1] - span[0]));
    quaternions.set(out, i * 4);
  });
  const weights = Float64Array.from(clip.weights, (w) => w.curve.evaluate(t));
  const lights = new Float64Array(clip.lights.length * 4);
  clip.lights.forEach((l, i) => {
    lights[i * 4] = l.intensity ? l.intensity.evaluate(t) : NaN;
    for (let c = 0; c < 3; c++) lights[i * 4 + 1 + c] = l.color?.[c]?.evaluate(t) ?? NaN;
  });
  const fovs = Float64Array.from(clip.cameras, (c) => c.fov.evaluate(t));
  return { clip, time, trs, quaternions, weights, lights, fovs };
}

/** A transform track's rig with the pose's channels in place of the stored ones. */
function posedRig(pose: ClipPose, i: number): TransformRig {
  const track = pose.clip.transforms[i]!;
  const v = pose.trs;
  const rig: TransformRig = {
    ...track.rig,
    translation: [v[i * 9]!, v[i * 9 + 1]!, v[i * 9 + 2]!],
    rotation: [v[i * 9 + 3]!, v[i * 9 + 4]!, v[i * 9 + 5]!],
    scale: [v[i * 9 + 6]!, v[i * 9 + 7]!, v[i * 9 + 8]!],
  };
  if (pose.quaternions.length)
    rig.rotationMatrix = mat4.fromQuat(mat4.create(), pose.quaternions.subarray(i * 4, i * 4 + 4) as unknown as quat);
  return rig;
}

/** The world matrix above `node`, from the local matrices as they are now. */
function worldAbove(node: Node): mat4 {
  const m = mat4.create();
  const chain: Node[] = [];
  for (let p = node.parent; p; p = p.parent) chain.push(p);
  for (let i = chain.length - 1; i >= 0; i--) {
    const p = chain[i]!;
    mat4.multiply(m, m, p.matrix ?? mat4.fromRotationTranslationScale(mat4.create(), p.rotation, p.position, p.scale));
  }
  return m;
}

/**
 * Recomposes every node under `root` that has a rig, parents first: animated ones from the
 * pose's channels, the others from their stored rig (a child that inherits its parent's
 * scale component by component moves when the parent's scale does). Returns each such
 * node's local matrix, which it also sets.
 */
export function poseScene(root: Node, pose: ClipPose | null): Map<Node, mat4> {
  const tracks = new Map<Node, number>();
  pose?.clip.transforms.forEach((t, i) => tracks.set(t.node, i));
  const out = new Map<Node, mat4>();
  const walk = (node: Node, parent: RigState) => {
    const i = tracks.get(node);
    const rig = i !== undefined ? posedRig(pose!, i) : node.rig;
    let state: RigState;
    if (rig) {
      const r = composeRig(rig, parent);
      node.matrix = r.local;
      out.set(node, r.local);
      state = r.state;
    } else
      state = plainState(
        node.matrix ?? mat4.fromRotationTranslationScale(mat4.create(), node.rotation, node.position, node.scale),
        parent,
      );
    for (const c of node.children) walk(c, state);
  };
  const top = rootState();
  mat4.copy(top.world, worldAbove(root));
  mat4.copy(top.unscaled, top.world);
  walk(root, top);
  return out;
}

/** The pose's weights, light values and fields of view on their meshes, lights and cameras. */
export function applyPoseValues(pose: ClipPose): void {
  const clip = pose.clip;
  clip.weights.forEach((w, i) => {
    const targets = w.mesh.morphTargets;
    if (!targets?.[w.target]) return;
    const weights = (w.mesh.morphWeights ??= Float32Array.from(targets, (t) => t.weight ?? 0));
    weights[w.target] = pose.weights[i]! / 100;
  });
  clip.lights.forEach((l, i) => {
    const v = pose.lights;
    if (!Number.isNaN(v[i * 4]!)) l.light.intensity = v[i * 4]! / 100;
    if (l.color)
      l.light.color = [0, 1, 2].map((c) => {
        const x = v[i * 4 + 1 + c]!;
        return Number.isNaN(x) ? l.light.color[c]! : srgbToLinear(x);
      }) as [number, number, number];
  });
  clip.cameras.forEach((c, i) => {
    const f = pose.fovs[i]!;
    if (f > 0 && f < 180) c.camera.fov = f;
  });
}

/** Translation, rotation and scale of a local matrix, for blending two poses. */
export function decompose(m: mat4): { t: vec3; r: quat; s: vec3 } {
  const t = mat4.getTranslation(vec3.create(), m);
  const s = mat4.getScaling(vec3.create(), m);
  if (mat4.determinant(m) < 0) s[0] = -s[0]!;
  const r = mat4.getRotation(quat.create(), m);
  quat.normalize(r, r);
  return { t, r, s };
}

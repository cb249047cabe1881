// An FBX model's local matrix from its transform properties, as the FBX SDK composes it:
//   T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ · Soff · Sp · S · Sp⁻¹
// with the parent's scale inherited as InheritType says. FBXLoader computes the same
// matrix, then decomposes it into position, rotation and scale, which loses the shear that
// a rotated child of a non-uniformly scaled parent has; valo keeps the whole matrix, from
// the parent's own exact world matrix.
import { mat4, vec3 } from 'gl-matrix';
import { child, properties, type FBXDocument, type FBXNode } from './fbx-tree.js';

/** What FBXLoader keeps of a model's transform in `userData.transformData`. */
export interface FBXTransformData {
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
}

/**
 * The transform without the properties that hold a non-finite number (a damaged file, or
 * an exporter's 1e999), which then take their defaults, and the names of those dropped.
 */
export function finiteTransform(t: FBXTransformData): { transform: FBXTransformData; dropped: string[] } {
  const transform: FBXTransformData = { ...t };
  const dropped: string[] = [];
  for (const key of Object.keys(t) as (keyof FBXTransformData)[]) {
    const v = t[key];
    const ok = Array.isArray(v) ? v.every(Number.isFinite) : typeof v !== 'number' || Number.isFinite(v);
    if (!ok) dropped.push(key), delete transform[key];
  }
  return { transform, dropped };
}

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

const translation = (v?: readonly number[]) =>
  mat4.fromTranslation(mat4.create(), (v ?? [0, 0, 0]) as [number, number, number]);

/** The rotation part of a matrix: its columns normalised (no scale, no shear sign handling). */
function rotationOf(m: mat4): mat4 {
  const r = mat4.create();
  for (let c = 0; c < 3; c++) {
    const len = Math.hypot(m[c * 4]!, m[c * 4 + 1]!, m[c * 4 + 2]!) || 1;
    for (let k = 0; k < 3; k++) r[c * 4 + k] = m[c * 4 + k]! / len;
  }
  return r;
}

/**
 * The model's local matrix, given its parent's Lcl Scaling and world matrix (none and
 * identity for a root), such that parentWorld · local is the model's world matrix.
 */
export function fbxLocalMatrix(
  t: FBXTransformData,
  parentScaling: readonly number[] = [1, 1, 1],
  parentWorld: mat4 = mat4.create(),
): mat4 {
  const pre = eulerMatrix(t.preRotation ?? [0, 0, 0], 'ZYX');
  const rot = eulerMatrix(t.rotation ?? [0, 0, 0], t.eulerOrder ?? 'ZYX');
  const post = mat4.invert(mat4.create(), eulerMatrix(t.postRotation ?? [0, 0, 0], 'ZYX'))!;
  const scale = mat4.fromScaling(mat4.create(), (t.scale ?? [1, 1, 1]) as [number, number, number]);
  const rp = translation(t.rotationPivot);
  const sp = translation(t.scalingPivot);
  const m = (...ms: mat4[]) => ms.reduce((a, b) => mat4.multiply(mat4.create(), a, b));

  const localRotation = m(pre, rot, post);
  // The parent's world rotation, and its scale (with any shear) in the parent's own frame.
  const parentRotation = rotationOf(parentWorld);
  const parentRS = mat4.clone(parentWorld);
  parentRS[12] = parentRS[13] = parentRS[14] = 0;
  const parentScale = m(mat4.invert(mat4.create(), parentRotation) ?? mat4.create(), parentRS);
  let globalRS: mat4;
  const inherit = t.inheritType ?? 0;
  if (inherit === 1) globalRS = m(parentRotation, parentScale, localRotation, scale);
  else if (inherit === 2) {
    const noLocal = m(
      parentScale,
      mat4.invert(mat4.create(), mat4.fromScaling(mat4.create(), parentScaling as [number, number, number])) ??
        mat4.create(),
    );
    globalRS = m(parentRotation, localRotation, noLocal, scale);
  } else globalRS = m(parentRotation, localRotation, parentScale, scale);

  const full = m(
    translation(t.translation),
    translation(t.rotationOffset),
    rp,
    localRotation,
    mat4.invert(mat4.create(), rp)!,
    translation(t.scalingOffset),
    sp,
    scale,
    mat4.invert(mat4.create(), sp)!,
  );
  const worldTranslation = vec3.transformMat4(vec3.create(), [full[12]!, full[13]!, full[14]!], parentWorld);
  const world = mat4.clone(globalRS);
  world[12] = worldTranslation[0]!;
  world[13] = worldTranslation[1]!;
  world[14] = worldTranslation[2]!;
  const inv = mat4.invert(mat4.create(), parentWorld);
  return inv ? mat4.multiply(mat4.create(), inv, world) : world;
}

/** How a model's rotation properties apply, from flags FBXLoader does not read. */
export interface RotationFlags {
  /** RotationActive: only then do RotationOrder and the pre- and post-rotations apply. */
  active: boolean;
  /** RotationSpaceForLimitOnly: the order and the pre- and post-rotations are for the limits only. */
  limitOnly: boolean;
}

/** Geometric (object-offset) transform of a model: moves its geometry, not its children. */
export interface GeometricTransform {
  translation: number[];
  rotation: number[];
  scale: number[];
}

export interface ModelTransformInfo {
  flags: RotationFlags;
  /** three.js order for the model's RotationOrder, as FBXLoader maps it. */
  loaderOrder: string;
  geometric: GeometricTransform | null;
  /** The geometry the model draws, and the model whose geometric transform FBXLoader baked into it. */
  geometry?: string;
  bakedBy?: string;
}

const LOADER_ORDERS = ['ZYX', 'YZX', 'XZY', 'ZXY', 'YXZ', 'XYZ'];
const key = (v: unknown) => String(Number(v));

/** What FBXLoader leaves out of each model's transform, by its model id, from valo's own read of the file. */
export function modelTransformInfo(doc: FBXDocument): Map<string, ModelTransformInfo> {
  const out = new Map<string, ModelTransformInfo>();
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const geometries = new Set<string>();
  for (const o of objects) {
    if (o.name === 'Geometry') geometries.add(key(o.props[0]));
    if (o.name !== 'Model') continue;
    const p = properties(o);
    const flag = (name: string) => Number(p.get(name)?.[0] ?? 0) !== 0;
    const vec = (name: string, d: number) => {
      const v = p.get(name);
      return v && v.length >= 3 ? v.slice(0, 3).map((x) => Number(x)) : [d, d, d];
    };
    const has = ['GeometricTranslation', 'GeometricRotation', 'GeometricScaling'].some((n) => p.has(n));
    out.set(key(o.props[0]), {
      flags: { active: flag('RotationActive'), limitOnly: flag('RotationSpaceForLimitOnly') },
      loaderOrder: LOADER_ORDERS[Number(p.get('RotationOrder')?.[0] ?? 0)] ?? 'ZYX',
      geometric: has
        ? {
            translation: vec('GeometricTranslation', 0),
            rotation: vec('GeometricRotation', 0),
            scale: vec('GeometricScaling', 1),
          }
        : null,
    });
  }
  // Geometry to model connections, in file order: FBXLoader bakes the first model's offset.
  const connections = doc.nodes.find((n) => n.name === 'Connections')?.children ?? [];
  const firstModel = new Map<string, string>();
  for (const c of connections) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [child, parent] = [key(c.props[1]), key(c.props[2])];
    const model = out.get(parent);
    if (!model || !geometries.has(child)) continue;
    model.geometry = child;
    if (!firstModel.has(child)) firstModel.set(child, parent);
    model.bakedBy = firstModel.get(child)!;
  }
  return out;
}

/** T · R · S of a geometric transform, rotation in three.js order `order`. */
export function geometricMatrix(g: GeometricTransform | null, order = 'ZYX'): mat4 {
  if (!g) return mat4.create();
  const m = mat4.fromTranslation(mat4.create(), g.translation as [number, number, number]);
  mat4.multiply(m, m, eulerMatrix(g.rotation, order));
  return mat4.scale(m, m, g.scale as [number, number, number]);
}

/**
 * The transform as the FBX SDK applies it: without RotationActive, or with
 * RotationSpaceForLimitOnly, rotation is plain XYZ with no pre- or post-rotation (as the
 * ufbx reference files show). FBXLoader applies the order and both rotations always.
 */
export function effectiveTransform(t: FBXTransformData, f: RotationFlags | undefined): FBXTransformData {
  if (!f || (f.active && !f.limitOnly)) return t;
  return { ...t, eulerOrder: 'ZYX', preRotation: [0, 0, 0], postRotation: [0, 0, 0] };
}

/** Stored blend shape weights (DeformPercent, 0..100) by channel name, as FBXLoader names its morph targets. */
export function blendShapeWeights(doc: FBXDocument): Map<string, number> {
  const out = new Map<string, number>();
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  for (const o of objects) {
    if (o.name !== 'Deformer' || o.props[2] !== 'BlendShapeChannel') continue;
    const full = String(o.props[1] ?? '');
    const name = full.includes('\u0000') ? full.split('\u0000')[0]! : full.replace(/^\w+::/, '');
    const pct = Number(properties(o).get('DeformPercent')?.[0] ?? child(o, 'DeformPercent')?.props[0] ?? 0);
    if (Number.isFinite(pct) && pct !== 0) out.set(name, pct);
  }
  return out;
}

/** The file's Geometry nodes by id (as FBXLoader numbers them). */
export function geometryLookup(doc: FBXDocument): (id: string) => FBXNode | undefined {
  const map = new Map<string, FBXNode>();
  for (const o of doc.nodes.find((n) => n.name === 'Objects')?.children ?? [])
    if (o.name === 'Geometry') map.set(key(o.props[0]), o);
  return (id) => map.get(id);
}

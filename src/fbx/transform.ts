// What valo reads of an FBX model's transform beyond FBXLoader: the flags that say how its
// rotation applies, geometric transforms, blend shape weights. The composition itself is
// the scene's (src/scene/transform-rig.ts).
import { mat4 } from 'gl-matrix';
import { eulerMatrix, type TransformRig as FBXTransformData } from '../scene/transform-rig.js';
import { child, properties, type FBXDocument, type FBXNode } from './fbx-tree.js';

export type { TransformRig as FBXTransformData } from '../scene/transform-rig.js';
export { composeRig, eulerMatrix, rootState } from '../scene/transform-rig.js';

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
  /** InheritType from the model, else from the file's Model template; undefined where neither says. */
  inheritType?: number;
  /** three.js order for the model's RotationOrder, as FBXLoader maps it. */
  loaderOrder: string;
  geometric: GeometricTransform | null;
  /** The geometry the model draws, and the model whose geometric transform FBXLoader baked into it. */
  geometry?: string;
  bakedBy?: string;
  /** The model's `Casts Shadows` and `Receive Shadows` (else its template's; the FBX SDK's default is true). */
  castsShadows: boolean;
  receivesShadows: boolean;
}

const LOADER_ORDERS = ['ZYX', 'YZX', 'XZY', 'ZXY', 'YXZ', 'XYZ'];
const key = (v: unknown) => String(Number(v));

/** The defaults the file's Definitions give every Model (its FbxNode PropertyTemplate). */
function modelTemplate(doc: FBXDocument): Map<string, unknown[]> {
  const defs = doc.nodes.find((n) => n.name === 'Definitions');
  const type = defs?.children.find((c) => c.name === 'ObjectType' && c.props[0] === 'Model');
  return properties(type?.children.find((c) => c.name === 'PropertyTemplate'));
}

/** What FBXLoader leaves out of each model's transform, by its model id, from valo's own read of the file. */
export function modelTransformInfo(doc: FBXDocument): Map<string, ModelTransformInfo> {
  const out = new Map<string, ModelTransformInfo>();
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const geometries = new Set<string>();
  const template = modelTemplate(doc);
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
    const inherit = Number(p.get('InheritType')?.[0] ?? template.get('InheritType')?.[0]);
    const shadowFlag = (name: string) => Number(p.get(name)?.[0] ?? template.get(name)?.[0] ?? 1) !== 0;
    out.set(key(o.props[0]), {
      flags: { active: flag('RotationActive'), limitOnly: flag('RotationSpaceForLimitOnly') },
      ...(Number.isInteger(inherit) ? { inheritType: inherit } : {}),
      loaderOrder: LOADER_ORDERS[Number(p.get('RotationOrder')?.[0] ?? 0)] ?? 'ZYX',
      castsShadows: shadowFlag('Casts Shadows'),
      receivesShadows: shadowFlag('Receive Shadows'),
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

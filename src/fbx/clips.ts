// A file's animation stacks as valo clips (src/scene/clip.ts), bound to the converted scene:
// each stack's first layer, its curve nodes by the property they drive. Lcl Translation,
// Rotation and Scaling drive a model's transform, DeformPercent a blend shape channel, and a
// light's Intensity and Color or a camera's FieldOfView their node attribute. Later layers,
// which blend over the first, are not read; listClips counts every curve node.
import type { Camera } from '../scene/camera.js';
import { Clip, type CurveTriple, type LightTrack, type TransformTrack, type WeightTrack } from '../scene/clip.js';
import { AnimationCurve, curveFromKeys } from '../scene/curve.js';
import type { Light } from '../scene/light.js';
import type { Mesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';
import type { TransformRig } from '../scene/transform-rig.js';
import { listClips, readCurve, ticksPerSecond } from './animation.js';
export { activeStack } from './animation.js';
import { properties, type FBXDocument, type FBXNode } from './fbx-tree.js';

/** What the conversion made of each FBX object that a clip can drive, by object id. */
export interface ClipTargets {
  /** Models: the node and its stored transform. */
  rigs: Map<string, { node: Node; rig: TransformRig }>;
  /** The mesh a geometry's model draws, by model id. */
  meshes: Map<string, Mesh>;
  lights: Map<string, Light>;
  cameras: Map<string, Camera>;
}

const key = (v: unknown) => String(Number(v));

function objectName(n: FBXNode): string {
  const full = String(n.props[1] ?? '');
  return full.includes('\u0000') ? full.split('\u0000')[0]! : full.replace(/^\w+::/, '');
}

/** Every animation stack of the document as a clip on the converted objects, in file order. */
export function buildClips(doc: FBXDocument, targets: ClipTargets): Clip[] {
  const infos = listClips(doc);
  if (!infos.length) return [];
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const byId = new Map<string, FBXNode>();
  for (const o of objects) byId.set(key(o.props[0]), o);
  const ticks = ticksPerSecond(doc);
  const children = new Map<string, { id: string; prop: string }[]>();
  const parents = new Map<string, { id: string; prop: string }[]>();
  for (const c of doc.nodes.find((n) => n.name === 'Connections')?.children ?? []) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [from, to, prop] = [key(c.props[1]), key(c.props[2]), String(c.props[3] ?? '')];
    (children.get(to) ?? children.set(to, []).get(to)!).push({ id: from, prop });
    (parents.get(from) ?? parents.set(from, []).get(from)!).push({ id: to, prop });
  }
  const kind = (id: string) => byId.get(id)?.name;
  // A node attribute's model: lights and cameras hang off the model that places them.
  const modelOf = (attr: string) => (parents.get(attr) ?? []).find((p) => kind(p.id) === 'Model')?.id;
  // A blend shape channel's meshes and target index: channel → BlendShape → Geometry → models.
  const morphTargets = (channel: string): { mesh: Mesh; target: number }[] => {
    const name = objectName(byId.get(channel)!);
    const out: { mesh: Mesh; target: number }[] = [];
    for (const shape of parents.get(channel) ?? [])
      for (const geometry of parents.get(shape.id) ?? [])
        for (const model of parents.get(geometry.id) ?? []) {
          const mesh = targets.meshes.get(model.id);
          const target = mesh?.morphTargets?.findIndex((t) => t.name === name) ?? -1;
          if (mesh && target >= 0 && !out.some((o) => o.mesh === mesh)) out.push({ mesh, target });
        }
    return out;
  };
  const stacks = objects.filter((n) => n.name === 'AnimationStack');
  return stacks.map((stack, s) => {
    const info = infos[s]!;
    const layer = (children.get(key(stack.props[0])) ?? []).find((c) => kind(c.id) === 'AnimationLayer');
    const transforms = new Map<string, TransformTrack>();
    const weights: WeightTrack[] = [];
    const lights = new Map<string, LightTrack>();
    const cameras: Clip['cameras'] = [];
    for (const cn of layer ? (children.get(layer.id) ?? []) : []) {
      if (kind(cn.id) !== 'AnimationCurveNode') continue;
      const node = byId.get(cn.id)!;
      const defaults = properties(node);
      const curves = new Map<string, AnimationCurve>();
      for (const c of children.get(cn.id) ?? [])
        if (kind(c.id) === 'AnimationCurve') {
          const curve = readCurve(byId.get(c.id)!, ticks);
          if (curve) curves.set(c.prop, curve);
        }
      // A channel without a curve holds the curve node's own value.
      const channel = (name: string): AnimationCurve | null => {
        const c = curves.get(name);
        if (c) return c;
        const v = Number(defaults.get(name)?.[0]);
        return Number.isFinite(v) ? curveFromKeys([[info.start, v]]) : null;
      };
      const xyz = (): CurveTriple | null => {
        const t = [channel('d|X'), channel('d|Y'), channel('d|Z')] as const;
        return t.some(Boolean) ? t : null;
      };
      const scalar = (name: string) => curves.get(`d|${name}`) ?? [...curves.values()][0] ?? channel(`d|${name}`);
      for (const target of parents.get(cn.id) ?? []) {
        const prop = target.prop;
        const k = kind(target.id);
        if (/^Lcl (Translation|Rotation|Scaling)$/.test(prop)) {
          const r = targets.rigs.get(target.id);
          if (!r) continue;
          const track =
            transforms.get(target.id) ??
            transforms
              .set(target.id, {
                node: r.node,
                rig: r.rig,
                translation: null,
                rotation: null,
                scale: null,
              })
              .get(target.id)!;
          const c = xyz();
          if (prop === 'Lcl Translation') track.translation = c;
          else if (prop === 'Lcl Rotation') track.rotation = c;
          else track.scale = c;
        } else if (k === 'Deformer' && prop === 'DeformPercent') {
          const curve = scalar('DeformPercent');
          if (curve) for (const m of morphTargets(target.id)) weights.push({ ...m, curve });
        } else if (k === 'NodeAttribute') {
          const model = modelOf(target.id);
          const light = model && targets.lights.get(model);
          const camera = model && targets.cameras.get(model);
          if (light && (prop === 'Intensity' || prop === 'Color')) {
            const track = lights.get(model) ?? lights.set(model, { light, intensity: null, color: null }).get(model)!;
            if (prop === 'Intensity') track.intensity = scalar('Intensity');
            else track.color = xyz();
          } else if (camera && prop === 'FieldOfView') {
            const fov = scalar('FieldOfView');
            if (fov) cameras.push({ camera, fov });
          }
        }
      }
    }
    return new Clip({
      name: info.name,
      start: info.start,
      duration: info.duration,
      frameRate: info.frameRate,
      transforms: [...transforms.values()].filter((t) => t.translation || t.rotation || t.scale),
      weights,
      lights: [...lights.values()],
      cameras,
    });
  });
}

/** The clip a name picks: exactly, else the first whose name contains it (Blender writes `Armature|Action`). */
export function findClip(clips: readonly Clip[], name: string | undefined, active?: string): Clip | undefined {
  const named = (n: string) => clips.find((c) => c.name === n) ?? clips.find((c) => c.name.includes(n));
  if (name !== undefined) return named(name);
  return (active && named(active)) || clips[0];
}

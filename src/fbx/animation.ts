// A scene's pose at one time of one of its animation stacks, from valo's own read of the
// file's curves: each animated model's Lcl Translation, Rotation and Scaling at that time.
// Nodes without curves keep their stored values. Only the stack's first layer is read,
// and cubic segments are interpolated linearly between their keys (exact at every key).
import { child, properties, type FBXDocument, type FBXNode } from './fbx-tree.js';
import type { FBXTransformData } from './transform.js';

/** FBX time: ticks per second. */
const TICKS = 46186158000;

export interface AnimationPoseOptions {
  /** The stack's name, or a part of it (Blender writes `Armature|Action`); default: the document's active stack, else the first. */
  stack?: string;
  /** Seconds on the file's own time line; default the stack's start. */
  time?: number;
}

export interface AnimatedChannels {
  translation?: (number | undefined)[];
  rotation?: (number | undefined)[];
  scale?: (number | undefined)[];
}

const key = (v: unknown) => String(Number(v));
const numbers = (v: unknown): number[] =>
  ArrayBuffer.isView(v)
    ? Array.from(v as unknown as ArrayLike<number | bigint>, Number)
    : Array.isArray(v)
      ? v.map(Number)
      : [];

/** `Name` from binary `Name\0\1Class` or ASCII `Class::Name`. */
function objectName(n: FBXNode): string {
  const full = String(n.props[1] ?? '');
  return full.includes('\u0000') ? full.split('\u0000')[0]! : full.replace(/^\w+::/, '');
}

/** The curve's value at `ticks`: constant outside its keys, stepped or linear between them. */
export function evaluateCurve(curve: FBXNode, ticks: number): number | undefined {
  const times = numbers(child(curve, 'KeyTime')?.props[0]);
  const values = numbers((child(curve, 'KeyValueFloat') ?? child(curve, 'KeyValueDouble'))?.props[0]);
  const n = Math.min(times.length, values.length);
  if (!n) {
    const d = Number(child(curve, 'Default')?.props[0]);
    return Number.isFinite(d) ? d : undefined;
  }
  if (ticks <= times[0]!) return values[0];
  if (ticks >= times[n - 1]!) return values[n - 1];
  let i = 0;
  while (i + 1 < n && times[i + 1]! <= ticks) i++;
  if (times[i] === ticks) return values[i];
  // Which interpolation key i uses: KeyAttrFlags per attribute, KeyAttrRefCount keys each.
  const flags = numbers(child(curve, 'KeyAttrFlags')?.props[0]);
  const counts = numbers(child(curve, 'KeyAttrRefCount')?.props[0]);
  let attr = 0;
  for (let k = 0, seen = 0; k < counts.length; k++) {
    seen += counts[k]!;
    if (i < seen) {
      attr = k;
      break;
    }
  }
  const constant = ((flags[attr] ?? 4) & 0x2) !== 0;
  if (constant) return values[i];
  const s = (ticks - times[i]!) / (times[i + 1]! - times[i]!);
  return values[i]! + (values[i + 1]! - values[i]!) * s;
}

/** One animation stack of a file: a clip, as the viewer, `valo inspect` and playback name it. */
export interface ClipInfo {
  name: string;
  /** Seconds on the file's time line where the clip starts. */
  start: number;
  /** Seconds: the stack's local time span, else its reference span, else its keys' extent. */
  duration: number;
  /** Frames per second of the file's time mode (GlobalSettings TimeMode, CustomFrameRate). */
  frameRate: number;
  /** Animated properties: the stack's curve nodes bound to a property of some object. */
  channels: number;
}

/** Frames per second of FBX's time modes (FbxTime::EMode), by index; 0 is the SDK's default, 30. */
const TIME_MODE_FPS = [
  30,
  120,
  100,
  60,
  50,
  48,
  30,
  30,
  30000 / 1001,
  30000 / 1001,
  25,
  24,
  1000,
  24000 / 1001,
  0,
  96,
  72,
  60000 / 1001,
  120000 / 1001,
];

/** The file's frame rate, from GlobalSettings; 30 where it says nothing usable. */
export function frameRate(doc: FBXDocument): number {
  const gp = properties(doc.nodes.find((n) => n.name === 'GlobalSettings'));
  const mode = Number(gp.get('TimeMode')?.[0] ?? 0);
  const custom = Number(gp.get('CustomFrameRate')?.[0]);
  const fps = mode === 14 ? custom : (TIME_MODE_FPS[mode] ?? 30);
  return Number.isFinite(fps) && fps > 0 && fps <= 1e6 ? fps : 30;
}

/** Every animation stack of the document as a clip, in file order. */
export function listClips(doc: FBXDocument): ClipInfo[] {
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const stacks = objects.filter((n) => n.name === 'AnimationStack');
  if (!stacks.length) return [];
  const kinds = new Map<string, FBXNode>();
  for (const n of objects)
    if (n.name === 'AnimationLayer' || n.name === 'AnimationCurveNode' || n.name === 'AnimationCurve')
      kinds.set(key(n.props[0]), n);
  // Children by parent (an object connected to another), and the curve nodes bound to a property.
  const children = new Map<string, string[]>();
  const bound = new Set<string>();
  for (const c of doc.nodes.find((n) => n.name === 'Connections')?.children ?? []) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const [from, to] = [key(c.props[1]), key(c.props[2])];
    (children.get(to) ?? children.set(to, []).get(to)!).push(from);
    if (kinds.get(from)?.name === 'AnimationCurveNode' && c.props[3] !== undefined) bound.add(from);
  }
  const of = (id: string, kind: string) => (children.get(id) ?? []).filter((c) => kinds.get(c)?.name === kind);
  const fps = frameRate(doc);
  return stacks.map((stack) => {
    const curveNodes = of(key(stack.props[0]), 'AnimationLayer').flatMap((l) => of(l, 'AnimationCurveNode'));
    const p = properties(stack);
    const span = (a: string, b: string): [number, number] | null => {
      const [s, e] = [Number(p.get(a)?.[0]), Number(p.get(b)?.[0])];
      return Number.isFinite(s) && Number.isFinite(e) && e > s ? [s, e] : null;
    };
    let range = span('LocalStart', 'LocalStop') ?? span('ReferenceStart', 'ReferenceStop');
    if (!range) {
      let [lo, hi] = [Infinity, -Infinity];
      for (const cn of curveNodes)
        for (const c of of(cn, 'AnimationCurve'))
          for (const t of numbers(child(kinds.get(c), 'KeyTime')?.props[0]))
            [lo, hi] = [Math.min(lo, t), Math.max(hi, t)];
      range = Number.isFinite(lo) ? [lo, hi] : [0, 0];
    }
    return {
      name: objectName(stack),
      start: range[0] / TICKS,
      duration: (range[1] - range[0]) / TICKS,
      frameRate: fps,
      channels: curveNodes.filter((cn) => bound.has(cn)).length,
    };
  });
}

/**
 * Each animated model's Lcl channels at the given time of the chosen stack, by model id.
 * Null when the file has no such stack.
 */
export function animationPose(
  doc: FBXDocument,
  o: AnimationPoseOptions = {},
): { stack: string; time: number; models: Map<string, AnimatedChannels> } | null {
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const stacks = objects.filter((n) => n.name === 'AnimationStack');
  if (!stacks.length) return null;
  const active = String(
    properties(doc.nodes.find((n) => n.name === 'Documents')?.children.find((c) => c.name === 'Document')).get(
      'ActiveAnimStackName',
    )?.[0] ?? '',
  );
  const named = (name: string) =>
    stacks.find((s) => objectName(s) === name) ?? stacks.find((s) => objectName(s).includes(name));
  const stack = o.stack !== undefined ? named(o.stack) : (active && named(active)) || stacks[0];
  if (!stack) return null;
  const start = Number(properties(stack).get('LocalStart')?.[0] ?? 0);
  const ticks = o.time !== undefined ? Math.round(o.time * TICKS) : Number.isFinite(start) ? start : 0;

  const byId = new Map<string, FBXNode>();
  for (const n of objects)
    if (n.name === 'AnimationLayer' || n.name === 'AnimationCurveNode' || n.name === 'AnimationCurve')
      byId.set(key(n.props[0]), n);
  const connections = (doc.nodes.find((n) => n.name === 'Connections')?.children ?? []).filter(
    (c) => c.name === 'C' || c.name === 'Connect',
  );
  const stackId = key(stack.props[0]);
  const layer = connections.find(
    (c) => key(c.props[2]) === stackId && byId.get(key(c.props[1]))?.name === 'AnimationLayer',
  );
  if (!layer) return { stack: objectName(stack), time: ticks / TICKS, models: new Map() };
  const layerId = key(layer.props[1]);
  const curveNodes = new Set(
    connections
      .filter((c) => key(c.props[2]) === layerId && byId.get(key(c.props[1]))?.name === 'AnimationCurveNode')
      .map((c) => key(c.props[1])),
  );
  // Curves by the curve node and channel (d|X, d|Y, d|Z) they drive.
  const curves = new Map<string, FBXNode>();
  const targets: { node: string; model: string; prop: string }[] = [];
  for (const c of connections) {
    const [from, to, prop] = [key(c.props[1]), key(c.props[2]), String(c.props[3] ?? '')];
    if (curveNodes.has(to) && byId.get(from)?.name === 'AnimationCurve') curves.set(`${to}/${prop}`, byId.get(from)!);
    else if (curveNodes.has(from) && /^Lcl (Translation|Rotation|Scaling)$/.test(prop))
      targets.push({ node: from, model: to, prop });
  }
  const models = new Map<string, AnimatedChannels>();
  for (const t of targets) {
    const defaults = properties(byId.get(t.node));
    const channels = ['d|X', 'd|Y', 'd|Z'].map((ch) => {
      const curve = curves.get(`${t.node}/${ch}`);
      const v = curve ? evaluateCurve(curve, ticks) : Number(defaults.get(ch)?.[0]);
      return v !== undefined && Number.isFinite(v) ? v : undefined;
    });
    const entry = models.get(t.model) ?? {};
    if (t.prop === 'Lcl Translation') entry.translation = channels;
    else if (t.prop === 'Lcl Rotation') entry.rotation = channels;
    else entry.scale = channels;
    models.set(t.model, entry);
  }
  return { stack: objectName(stack), time: ticks / TICKS, models };
}

/** The transform data with the animated channels in place of the stored ones. */
export function withAnimatedChannels(t: FBXTransformData, a: AnimatedChannels | undefined): FBXTransformData {
  if (!a) return t;
  const merge = (stored: number[] | undefined, animated: (number | undefined)[] | undefined, d: number) =>
    animated ? [0, 1, 2].map((i) => animated[i] ?? stored?.[i] ?? d) : stored;
  const out: FBXTransformData = { ...t };
  const translation = merge(t.translation, a.translation, 0);
  const rotation = merge(t.rotation, a.rotation, 0);
  const scale = merge(t.scale, a.scale, 1);
  if (translation) out.translation = translation;
  if (rotation) out.rotation = rotation;
  if (scale) out.scale = scale;
  return out;
}

// A scene's pose at one time of one of its animation stacks, from valo's own read of the
// file's curves: each animated model's Lcl Translation, Rotation and Scaling at that time.
// Nodes without curves keep their stored values. Only the stack's first layer is read,
// and curves are evaluated as the FBX SDK does (src/scene/curve.ts).
import { child, properties, type FBXDocument, type FBXNode } from './fbx-tree.js';
import {
  AnimationCurve,
  INTERPOLATIONS,
  type CurveKeys,
  type Extrapolation,
  type Interpolation,
} from '../scene/curve.js';

/** FBX time: ticks per second. */
const TICKS = 46186158000;

export interface AnimationPoseOptions {
  /** The stack's name, or a part of it (Blender writes `Armature|Action`); default: the document's active stack, else the first. */
  stack?: string;
  /** Seconds on the file's own time line; default the stack's start. */
  time?: number;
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

/** FBX time units a second: FBX 8000 files count them differently. */
export function ticksPerSecond(doc: FBXDocument): number {
  return doc.version >= 8000 ? 141120000 : TICKS;
}

// KeyAttrFlags bits (FbxAnimCurveDef), as ufbx reads them.
const KEY = {
  constant: 0x2,
  cubic: 0x8,
  tcb: 0x200,
  user: 0x400,
  broken: 0x800,
  constantNext: 0x100,
  clamp: 0x1000,
  timeIndependent: 0x2000,
  clampProgressive: 0x4000,
  weightedRight: 0x1000000,
  weightedNextLeft: 0x2000000,
} as const;

/** An auto tangent's slope from the neighbouring keys (ufbx's reconstruction of the FBX SDK's). */
function autoSlope(
  t0: number,
  t1: number,
  t2: number,
  v0: number,
  v1: number,
  v2: number,
  wl: number,
  wr: number,
  bias: number,
  flags: number,
): number {
  if (flags & KEY.clamp && Math.min(Math.abs(v0 - v1), Math.abs(v2 - v1)) <= 0) return 0;
  let slope = (v2 - v0) / (t2 - t0);
  if (!(flags & KEY.timeIndependent)) {
    const left = (v1 - v0) / (t1 - t0);
    const right = (v2 - v1) / (t2 - t1);
    const delta = (t1 - t0) / (t2 - t0);
    slope = slope * 0.5 + (left * (1 - delta) + right * delta) * 0.5;
    const bw = Math.abs(bias) / 100;
    if (bw > 0.0001) {
      const target = bias > 0 ? right : left;
      const diff = target - slope;
      slope = slope * (1 - bw) + target * bw;
      const abs = bw - 5;
      if (abs > 0) slope += abs * abs * ((Math.abs(diff) > 0.00001 ? diff : bias) > 0 ? 1 : -1) * 40;
    }
  }
  if (flags & KEY.clampProgressive) {
    const sign = slope >= 0 ? 1 : -1;
    let mag = sign * slope;
    const rl = wl * (t1 - t0),
      rr = wr * (t2 - t1);
    let maxL = rl > 0 ? (sign * (v1 - v0)) / rl : 0;
    let maxR = rr > 0 ? (sign * (v2 - v1)) / rr : 0;
    if (!(maxL > 0)) maxL = 0;
    if (!(maxR > 0)) maxR = 0;
    mag = Math.min(mag, maxL, maxR);
    slope = sign * mag;
  }
  return Math.fround(slope);
}

/** A one-sided auto tangent, at the first or last key. */
function edgeSlope(dt: number, dv: number, bias: number, flags: number): number {
  if (flags & KEY.clampProgressive) return 0;
  if (flags & KEY.clamp && Math.abs(dv) <= 0) return 0;
  let slope = dv / dt;
  if (!(flags & KEY.timeIndependent)) {
    const abs = Math.abs(bias) / 100 - 5;
    if (abs > 0) slope += abs * abs * (bias > 0 ? 1 : -1) * 40;
  }
  return Math.fround(slope);
}

/** Pre-/Post-Extrapolation children (older files): C constant, R repeat, A repeat relative, M mirror, K slope. */
function extrapolation(n: FBXNode | undefined): Extrapolation {
  const type = Number(child(n, 'Type')?.props[0]);
  const mode =
    ({ 65: 'repeat-relative', 75: 'slope', 77: 'mirror', 82: 'repeat' } as Record<number, Extrapolation['mode']>)[
      type
    ] ?? 'constant';
  const r = Math.trunc(Number(child(n, 'Repetition')?.props[0] ?? -1));
  return { mode, repeat: Number.isFinite(r) && r >= 0 ? r : -1 };
}

/**
 * KeyAttrDataFloat as the floats it holds. Binary files store float32s, two of which pack
 * integers (tangent weights, velocities); ASCII files write each float's bits as a decimal
 * int32 (-0 as -2147483648), as the reference frames of ASCII and binary twins confirm.
 */
function attributeData(data: unknown): Float32Array {
  if (data instanceof Float32Array) return data;
  const values = numbers(data);
  if (values.every((v) => Number.isInteger(v) && v >= -2147483648 && v <= 2147483647))
    return new Float32Array(Int32Array.from(values).buffer);
  return Float32Array.from(values);
}

/**
 * An AnimationCurve node as valo's curve, keys and tangents decoded as ufbx decodes them
 * (whose test suite checks them against Maya's and MotionBuilder's own evaluation): stored
 * slopes for user tangents, slopes rebuilt from the neighbours for auto ones, TCB splines,
 * tangent weights from their packed fixed-point pair. Null when the arrays do not agree.
 */
export function readCurve(curve: FBXNode, ticks = TICKS): AnimationCurve | null {
  const times = numbers(child(curve, 'KeyTime')?.props[0]);
  const values = numbers((child(curve, 'KeyValueFloat') ?? child(curve, 'KeyValueDouble'))?.props[0]);
  const flagsList = numbers(child(curve, 'KeyAttrFlags')?.props[0]);
  const data = child(curve, 'KeyAttrDataFloat')?.props[0];
  const attrs = attributeData(data);
  const refs = numbers(child(curve, 'KeyAttrRefCount')?.props[0]);
  const n = Math.min(times.length, values.length);
  const def = Number(child(curve, 'Default')?.props[0]);
  const defaultValue = Number.isFinite(def) ? def : 0;
  const pre = extrapolation(child(curve, 'Pre-Extrapolation'));
  const post = extrapolation(child(curve, 'Post-Extrapolation'));
  const keys: CurveKeys = {
    times: new Float64Array(n),
    values: new Float32Array(n),
    interpolation: new Uint8Array(n),
    leftDx: new Float32Array(n),
    leftDy: new Float32Array(n),
    rightDx: new Float32Array(n),
    rightDy: new Float32Array(n),
  };
  for (let i = 0; i < n; i++) {
    keys.times[i] = times[i]! / ticks;
    keys.values[i] = values[i]!;
    if (!Number.isFinite(keys.times[i]!) || (i > 0 && keys.times[i]! < keys.times[i - 1]!)) return null;
  }
  const packed = new Uint32Array(attrs.buffer, attrs.byteOffset, attrs.length);
  let group = 0,
    left = refs.length ? refs[0]! : n;
  let slopeLeft = 0,
    weightLeft = 0.333333;
  let prevTime = 0;
  const T = keys.times,
    V = keys.values;
  for (let i = 0; i < n; i++) {
    const time = T[i]!;
    const nextTime = i + 1 < n ? T[i + 1]! : time;
    const flags = flagsList[group] ?? 4;
    const a = group * 4;
    let slopeRight = attrs[a] ?? 0;
    let nextSlopeLeft = attrs[a + 1] ?? 0;
    let weightRight = 0.333333,
      nextWeightLeft = 0.333333;
    if (flags & (KEY.weightedRight | KEY.weightedNextLeft) && a + 2 < attrs.length) {
      const w = packed[a + 2]!;
      if (flags & KEY.weightedRight) weightRight = (w & 0xffff) * 0.0001;
      if (flags & KEY.weightedNextLeft) nextWeightLeft = (w >>> 16) * 0.0001;
    }
    let interp: Interpolation;
    if (flags & KEY.constant) {
      interp = flags & KEY.constantNext ? 'constant-next' : 'constant';
      weightRight = nextWeightLeft = 0.333333;
      slopeRight = nextSlopeLeft = 0;
    } else if (flags & KEY.cubic) {
      interp = 'cubic';
      if (flags & KEY.tcb) {
        let l = 0,
          r = 0,
          edge = false;
        if (i > 0 && time > prevTime) l = (V[i]! - V[i - 1]!) / (time - prevTime);
        else edge = true;
        if (i + 1 < n && nextTime > time) r = (V[i + 1]! - V[i]!) / (nextTime - time);
        else edge = true;
        const [tension, continuity, bias] = [attrs[a] ?? 0, attrs[a + 1] ?? 0, attrs[a + 2] ?? 0];
        const f = (edge ? 1 : 0.5) * (1 - tension);
        slopeLeft = Math.fround(f * (1 + bias) * (1 - continuity) * l + f * (1 - bias) * (1 + continuity) * r);
        slopeRight = Math.fround(f * (1 + bias) * (1 + continuity) * l + f * (1 - bias) * (1 - continuity) * r);
        nextSlopeLeft = 0;
        nextWeightLeft = 0.333333;
      } else if (!(flags & KEY.user)) {
        // Auto tangents: the stored slopes only bias the ones rebuilt from the neighbours.
        if (i > 0 && i + 1 < n && time > prevTime && nextTime > time) {
          const args = [prevTime, time, nextTime, V[i - 1]!, V[i]!, V[i + 1]!, weightLeft, weightRight] as const;
          if (Math.abs(slopeLeft + slopeRight) <= 0.0001)
            slopeLeft = slopeRight = autoSlope(...args, slopeRight, flags);
          else {
            slopeLeft = autoSlope(...args, -slopeLeft, flags);
            slopeRight = autoSlope(...args, slopeRight, flags);
          }
        } else if (i > 0 && time > prevTime)
          slopeLeft = slopeRight = edgeSlope(time - prevTime, V[i]! - V[i - 1]!, -slopeLeft, flags);
        else if (i + 1 < n && nextTime > time)
          slopeLeft = slopeRight = edgeSlope(nextTime - time, V[i + 1]! - V[i]!, slopeRight, flags);
        else slopeLeft = slopeRight = 0;
      }
    } else {
      interp = 'linear';
      weightRight = nextWeightLeft = 0.333333;
      slopeRight = nextSlopeLeft = nextTime > time ? Math.fround((V[i + 1]! - V[i]!) / (nextTime - time)) : 0;
    }
    keys.interpolation[i] = INTERPOLATIONS.indexOf(interp);
    if (time > prevTime && i > 0) {
      keys.leftDx[i] = weightLeft * (time - prevTime);
      keys.leftDy[i] = keys.leftDx[i]! * slopeLeft;
    }
    if (nextTime > time) {
      keys.rightDx[i] = weightRight * (nextTime - time);
      keys.rightDy[i] = keys.rightDx[i]! * slopeRight;
    }
    slopeLeft = nextSlopeLeft;
    weightLeft = nextWeightLeft;
    prevTime = time;
    if (--left <= 0 && group + 1 < refs.length) left = refs[++group]!;
  }
  return new AnimationCurve(keys, { pre, post, defaultValue });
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

/** The document's ActiveAnimStackName, or ''. */
export function activeStack(doc: FBXDocument): string {
  const d = doc.nodes.find((n) => n.name === 'Documents')?.children.find((c) => c.name === 'Document');
  return String(properties(d).get('ActiveAnimStackName')?.[0] ?? child(d, 'ActiveAnimStackName')?.props[0] ?? '');
}

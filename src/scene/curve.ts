// One animated number over time, as the FBX SDK evaluates it: each key holds until the next
// (constant), runs straight to it (linear) or follows a cubic Bézier whose control points are
// the keys' tangents, each a step (dx, dy) from its key. A weighted tangent's dx is not a
// third of the span, so the curve is a function of time only through its Bézier parameter,
// found by Newton's method. Outside its keys a curve holds, follows its end tangent, or
// repeats (plainly, offset by its rise, or mirrored) as its extrapolation says. The C++ twin
// (native/src/scene/curve.cpp) evaluates the same keys the same way; tests/vectors/curves.json
// holds the cases both suites check.

/** How a key runs to the next one. */
export type Interpolation = 'constant' | 'constant-next' | 'linear' | 'cubic';
export const INTERPOLATIONS: readonly Interpolation[] = ['constant', 'constant-next', 'linear', 'cubic'];

export type ExtrapolationMode = 'constant' | 'repeat' | 'repeat-relative' | 'mirror' | 'slope';

export interface Extrapolation {
  mode: ExtrapolationMode;
  /** How many repeats, or -1 for no limit. */
  repeat: number;
}

export interface CurveKeys {
  /** Seconds, ascending. */
  times: Float64Array;
  values: Float32Array;
  /** Each key's interpolation to the next, an index into INTERPOLATIONS. */
  interpolation: Uint8Array;
  /** The tangents as steps from the key: left towards the previous key, right towards the next (dx ≥ 0). */
  leftDx: Float32Array;
  leftDy: Float32Array;
  rightDx: Float32Array;
  rightDy: Float32Array;
}

const CONSTANT: Extrapolation = { mode: 'constant', repeat: -1 };

/** The Bézier parameter at which x(t) = x0, for x's inner control points p1 and p2 (x(0)=0, x(1)=1). */
function bezierParameter(p1: number, p2: number, x0: number): number {
  const a = 3 * p1 - 3 * p2 + 1;
  const b = 3 * p2 - 6 * p1;
  const c = 3 * p1;
  let t = x0;
  for (let i = 0; i < 12; i++) {
    const x = ((a * t + b) * t + c) * t - x0;
    if (Math.abs(x) <= 8.881784197001252e-16) break;
    const d = (3 * a * t + 2 * b) * t + c;
    if (d === 0) break;
    t -= x / d;
  }
  return t;
}

export class AnimationCurve {
  readonly keys: CurveKeys;
  readonly pre: Extrapolation;
  readonly post: Extrapolation;
  /** The value with no keys at all. */
  readonly defaultValue: number;

  constructor(keys: CurveKeys, o: { pre?: Extrapolation; post?: Extrapolation; defaultValue?: number } = {}) {
    this.keys = keys;
    this.pre = o.pre ?? CONSTANT;
    this.post = o.post ?? CONSTANT;
    this.defaultValue = o.defaultValue ?? 0;
  }

  get length(): number {
    return this.keys.times.length;
  }

  get start(): number {
    return this.length ? this.keys.times[0]! : 0;
  }

  get end(): number {
    return this.length ? this.keys.times[this.length - 1]! : 0;
  }

  /** The value at `time` seconds. */
  evaluate(time: number): number {
    const n = this.length;
    if (n === 0) return this.defaultValue;
    if (n === 1) return this.keys.values[0]!;
    if (time < this.start || time > this.end) return this.extrapolate(time);
    return this.inside(time);
  }

  /** Between the first and the last key. */
  private inside(time: number): number {
    const { times, values, interpolation, leftDx, leftDy, rightDx, rightDy } = this.keys;
    const n = times.length;
    // The first key after `time`, by bisection.
    let lo = 0,
      hi = n;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (times[mid]! <= time) lo = mid + 1;
      else hi = mid;
    }
    if (lo === 0) return values[0]!;
    if (lo === n) return values[n - 1]!;
    const i = lo - 1;
    if (times[i] === time) return values[i]!;
    const span = times[lo]! - times[i]!;
    const s = (time - times[i]!) / span;
    const y0 = values[i]!,
      y3 = values[lo]!;
    switch (INTERPOLATIONS[interpolation[i]!]) {
      case 'constant':
        return y0;
      case 'constant-next':
        return y3;
      case 'cubic': {
        const t = bezierParameter(rightDx[i]! / span, 1 - leftDx[lo]! / span, s);
        const u = 1 - t;
        const y1 = y0 + rightDy[i]!;
        const y2 = y3 - leftDy[lo]!;
        return u * u * u * y0 + 3 * (u * u * t * y1 + u * t * t * y2) + t * t * t * y3;
      }
      default:
        return y0 * (1 - s) + y3 * s;
    }
  }

  private extrapolate(time: number): number {
    const { times, values, leftDx, leftDy, rightDx, rightDy } = this.keys;
    const n = times.length;
    const before = time < this.start;
    const k = before ? 0 : n - 1;
    const ext = before ? this.pre : this.post;
    const value = values[k]!;
    if (ext.mode === 'constant') return value;
    if (ext.mode === 'slope') {
      const dx = before ? rightDx[k]! : leftDx[k]!;
      const dy = before ? rightDy[k]! : leftDy[k]!;
      return dx > 0 ? value + (dy / dx) * (time - times[k]!) : value;
    }
    if (ext.repeat === 0) return value;
    const duration = this.end - this.start;
    if (!(duration > 0)) return value;
    const delta = before ? this.start - time : time - this.end;
    let reps = Math.floor(delta / duration);
    let into = delta - reps * duration;
    if (ext.repeat > 0 && reps >= ext.repeat) {
      reps = ext.repeat - 1;
      into = duration;
    }
    if (ext.mode === 'mirror' && reps % 2 === 0) into = duration - into;
    if (before) into = duration - into;
    let v = this.inside(this.start + into);
    if (ext.mode === 'repeat-relative') {
      const rise = values[n - 1]! - values[0]!;
      v += (before ? -rise : rise) * (reps + 1);
    }
    return v;
  }
}

/** A curve through (time, value) keys, all with one interpolation; cubic keys get flat tangents a third of the span long. */
export function curveFromKeys(
  keys: readonly (readonly [number, number])[],
  interpolation: Interpolation = 'linear',
): AnimationCurve {
  const n = keys.length;
  const c: CurveKeys = {
    times: Float64Array.from(keys, (k) => k[0]),
    values: Float32Array.from(keys, (k) => k[1]),
    interpolation: new Uint8Array(n).fill(INTERPOLATIONS.indexOf(interpolation)),
    leftDx: new Float32Array(n),
    leftDy: new Float32Array(n),
    rightDx: new Float32Array(n),
    rightDy: new Float32Array(n),
  };
  for (let i = 0; i < n; i++) {
    if (i > 0) c.leftDx[i] = (c.times[i]! - c.times[i - 1]!) / 3;
    if (i + 1 < n) c.rightDx[i] = (c.times[i + 1]! - c.times[i]!) / 3;
  }
  return new AnimationCurve(c);
}

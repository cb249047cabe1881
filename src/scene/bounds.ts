import { vec3, type mat4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';

/** An axis-aligned box. Empty boxes have min > max. */
export interface Bounds {
  min: vec3;
  max: vec3;
}

export function emptyBounds(): Bounds {
  return { min: vec3.fromValues(Infinity, Infinity, Infinity), max: vec3.fromValues(-Infinity, -Infinity, -Infinity) };
}

export function isEmptyBounds(b: Bounds): boolean {
  return !(b.min[0]! <= b.max[0]! && b.min[1]! <= b.max[1]! && b.min[2]! <= b.max[2]!);
}

export function expandBounds(b: Bounds, p: ReadonlyVec3): void {
  vec3.min(b.min, b.min, p);
  vec3.max(b.max, b.max, p);
}

export function unionBounds(out: Bounds, b: Bounds): Bounds {
  if (isEmptyBounds(b)) return out;
  vec3.min(out.min, out.min, b.min);
  vec3.max(out.max, out.max, b.max);
  return out;
}

/** Bounds of positions stored `stride` floats apart, starting at `offset`. */
export function boundsOfPositions(data: Float32Array, stride = 3, offset = 0): Bounds {
  const b = emptyBounds();
  const p = vec3.create();
  for (let i = offset; i + 2 < data.length; i += stride) {
    vec3.set(p, data[i]!, data[i + 1]!, data[i + 2]!);
    expandBounds(b, p);
  }
  return b;
}

/** The world box of a local box under a transform: the box around its 8 moved corners. */
/**
 * The box around `b`'s eight corners moved by `m`, into `out` when given. Each corner is
 * computed as vec3.transformMat4 computes it, rounded to float32 as a vec3 stores it, but
 * without a vector per corner: the renderer does this for every mesh every frame.
 */
export function transformBounds(b: Bounds, m: ReadonlyMat4 | mat4, out: Bounds = emptyBounds()): Bounds {
  const lo = out.min,
    hi = out.max;
  lo[0] = lo[1] = lo[2] = Infinity;
  hi[0] = hi[1] = hi[2] = -Infinity;
  if (isEmptyBounds(b)) return out;
  const f = Math.fround;
  for (let i = 0; i < 8; i++) {
    const x = i & 1 ? b.max[0]! : b.min[0]!,
      y = i & 2 ? b.max[1]! : b.min[1]!,
      z = i & 4 ? b.max[2]! : b.min[2]!;
    const w = m[3]! * x + m[7]! * y + m[11]! * z + m[15]! || 1.0;
    const px = f((m[0]! * x + m[4]! * y + m[8]! * z + m[12]!) / w);
    const py = f((m[1]! * x + m[5]! * y + m[9]! * z + m[13]!) / w);
    const pz = f((m[2]! * x + m[6]! * y + m[10]! * z + m[14]!) / w);
    if (px < lo[0]!) lo[0] = px;
    if (py < lo[1]!) lo[1] = py;
    if (pz < lo[2]!) lo[2] = pz;
    if (px > hi[0]!) hi[0] = px;
    if (py > hi[1]!) hi[1] = py;
    if (pz > hi[2]!) hi[2] = pz;
  }
  return out;
}

export function boundsCenter(b: Bounds): vec3 {
  return vec3.lerp(vec3.create(), b.min, b.max, 0.5);
}

/** Half the diagonal: the radius of a sphere around the box. */
export function boundsRadius(b: Bounds): number {
  return isEmptyBounds(b) ? 0 : vec3.distance(b.min, b.max) / 2;
}

import type { ReadonlyMat4 } from 'gl-matrix';
import type { Bounds } from '../scene/bounds.js';

/** Six planes (a, b, c, d) facing inwards, from a view-projection matrix (Gribb & Hartmann). */
export type Frustum = Float64Array;

export function frustumFromMatrix(m: ReadonlyMat4, out: Frustum = new Float64Array(24)): Frustum {
  // Column-major: row r of the matrix is (m[r], m[4+r], m[8+r], m[12+r]).
  const row = (r: number, i: number): number => m[i * 4 + r]!;
  for (let p = 0; p < 6; p++) {
    const axis = p >> 1;
    const sign = p & 1 ? -1 : 1;
    let len = 0;
    for (let i = 0; i < 4; i++) {
      out[p * 4 + i] = row(3, i) + sign * row(axis, i);
      if (i < 3) len += out[p * 4 + i]! ** 2;
    }
    len = Math.sqrt(len) || 1;
    for (let i = 0; i < 4; i++) out[p * 4 + i]! /= len;
  }
  return out;
}

/** False only when the box is wholly outside one plane. */
export function boundsInFrustum(f: Frustum, b: Bounds): boolean {
  for (let p = 0; p < 6; p++) {
    const a = f[p * 4]!,
      bb = f[p * 4 + 1]!,
      c = f[p * 4 + 2]!,
      d = f[p * 4 + 3]!;
    // The corner furthest along the plane normal.
    const x = a >= 0 ? b.max[0]! : b.min[0]!;
    const y = bb >= 0 ? b.max[1]! : b.min[1]!;
    const z = c >= 0 ? b.max[2]! : b.min[2]!;
    if (a * x + bb * y + c * z + d < 0) return false;
  }
  return true;
}

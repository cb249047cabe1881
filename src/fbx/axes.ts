import { mat4 } from 'gl-matrix';
import type { Axis, AxisSystem } from './preflight.js';

export type UpAxisOption = 'auto' | 'y' | 'z';

const INDEX: Record<Axis, number> = { x: 0, y: 1, z: 2 };

/** Y up, Z front, X right: valo's world, as OpenGL and Maya have it. */
export const Y_UP: AxisSystem = {
  up: 'y',
  upSign: 1,
  front: 'z',
  frontSign: 1,
  coord: 'x',
  coordSign: 1,
  defaulted: false,
};
/** 3ds Max and most CAD tools: Z up, -Y front, X right. */
export const Z_UP: AxisSystem = {
  up: 'z',
  upSign: 1,
  front: 'y',
  frontSign: -1,
  coord: 'x',
  coordSign: 1,
  defaulted: false,
};

/** The axis system to convert from, after the caller's override. */
export function effectiveAxes(file: AxisSystem, option: UpAxisOption = 'auto'): AxisSystem {
  if (option === 'y') return Y_UP;
  if (option === 'z') return Z_UP;
  return file;
}

/**
 * The matrix taking file coordinates into valo's Y-up world: the file's right, up and front
 * axes become +X, +Y and +Z. For a Z-up file that is a -90° turn about X. A file whose
 * axes are left-handed gets a mirror, which is what it describes.
 */
export function axisConversion(a: AxisSystem, scale = 1): mat4 {
  const row = (axis: Axis, sign: number) => {
    const r = [0, 0, 0];
    r[INDEX[axis]] = sign;
    return r;
  };
  const r = row(a.coord, a.coordSign);
  const u = row(a.up, a.upSign);
  const f = row(a.front, a.frontSign);
  // Column-major: element (row i, column j) at j * 4 + i.
  const m = mat4.create();
  for (let j = 0; j < 3; j++) {
    m[j * 4] = r[j]! * scale;
    m[j * 4 + 1] = u[j]! * scale;
    m[j * 4 + 2] = f[j]! * scale;
  }
  // Degenerate systems (an axis named twice) fall back to no conversion.
  if (Math.abs(mat4.determinant(m)) < 1e-12) return mat4.fromScaling(mat4.create(), [scale, scale, scale]);
  return m;
}

export function describeAxes(a: AxisSystem): string {
  const s = (sign: number) => (sign < 0 ? '-' : '+');
  return `${s(a.upSign)}${a.up.toUpperCase()} up, ${s(a.frontSign)}${a.front.toUpperCase()} front, ${s(a.coordSign)}${a.coord.toUpperCase()} right`;
}

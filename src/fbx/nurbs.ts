// NURBS surfaces, which FBXLoader skips: evaluated from the file's control points, knots
// and orders, and tessellated as the file's Step asks (that many segments per knot span in
// each direction), into the polygon form the subdivision code triangulates.
import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import type { FBXNode } from './fbx-tree.js';
import type { PolygonMesh } from './subdivide.js';

/** Orders past this are refused: each point evaluated costs the order squared, and real surfaces use low orders. */
const MAX_ORDER = 64;

const numbers = (v: unknown): number[] =>
  ArrayBuffer.isView(v) ? Array.from(v as unknown as ArrayLike<number>, Number) : Array.isArray(v) ? v.map(Number) : [];

/** The B-spline basis functions at `t` (Cox–de Boor) that can be non-zero: `degree + 1` weights, for control points `lo` on. */
function basis(knots: number[], degree: number, count: number, t: number): { lo: number; w: Float64Array } {
  // The span holding t; the last one for the end of the range.
  let span = degree;
  while (span < count - 1 && t >= knots[span + 1]!) span++;
  const n = new Float64Array(degree + 1);
  const left = new Float64Array(degree + 1);
  const right = new Float64Array(degree + 1);
  n[0] = 1;
  for (let j = 1; j <= degree; j++) {
    left[j] = t - knots[span + 1 - j]!;
    right[j] = knots[span + j]! - t;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const denom = right[r + 1]! + left[j - r]!;
      const temp = denom !== 0 ? n[r]! / denom : 0;
      n[r] = saved + right[r + 1]! * temp;
      saved = left[j - r]! * temp;
    }
    n[j] = saved;
  }
  return { lo: span - degree, w: n };
}

/** The distinct knots across the surface's range, in order: the ends of its spans. */
function breaksOf(knots: number[], degree: number, count: number): number[] {
  const lo = knots[degree]!,
    hi = knots[count]!;
  return [...new Set(knots.slice(degree, count + 1))].filter((k) => k >= lo && k <= hi).sort((a, b) => a - b);
}

/** Parameters to sample: `step` per knot span across the surface's range, ends included. */
function samples(breaks: number[], hi: number, step: number): number[] {
  const out: number[] = [];
  for (let s = 0; s + 1 < breaks.length; s++)
    for (let k = 0; k < step; k++) out.push(breaks[s]! + ((breaks[s + 1]! - breaks[s]!) * k) / step);
  out.push(hi);
  return out;
}

/** A grid of quads over the surface, or null when the node is not a readable NURBS surface. */
export function tessellateNurbsSurface(g: FBXNode, limits: Limits = DEFAULT_LIMITS): PolygonMesh | null {
  if (g.props[2] !== 'NurbsSurface') return null;
  const field = (name: string) => g.children.find((c) => c.name === name);
  const pair = (name: string) => {
    const n = field(name);
    return n ? n.props.map(Number) : [];
  };
  const [order0, order1] = pair('NurbsSurfaceOrder');
  const [du, dv] = pair('Dimensions');
  const [stepU, stepV] = pair('Step');
  const points = numbers(field('Points')?.props[0]);
  const ku = numbers(field('KnotVectorU')?.props[0]);
  const kv = numbers(field('KnotVectorV')?.props[0]);
  if (!order0 || !order1 || !du || !dv || points.length < du * dv * 4) return null;
  if (order0 > MAX_ORDER || order1 > MAX_ORDER) return null;
  const pu = order0 - 1,
    pv = order1 - 1;
  // A periodic direction repeats its first `degree` rows of control points past the end.
  const form = field('Form')?.props.map(String) ?? [];
  const nu = form[0] === 'Periodic' ? du + pu : du;
  const nv = form[1] === 'Periodic' ? dv + pv : dv;
  if (ku.length !== nu + order0 || kv.length !== nv + order1) return null;
  const [su, sv] = [Math.max(1, Math.min(stepU ?? 4, 64)), Math.max(1, Math.min(stepV ?? 4, 64))];
  const [breaksU, breaksV] = [breaksOf(ku, pu, nu), breaksOf(kv, pv, nv)];
  // The grid's size is known from the spans before a point of it is made.
  const grid = ((breaksU.length - 1) * su + 1) * ((breaksV.length - 1) * sv + 1);
  within(limits, 'nurbsSamples', grid, 'the points of a NURBS surface');
  const us = samples(breaksU, ku[nu]!, su);
  const vs = samples(breaksV, kv[nv]!, sv);
  const positions: number[] = [];
  for (const v of vs) {
    const bv = basis(kv, pv, nv, v);
    for (const u of us) {
      const bu = basis(ku, pu, nu, u);
      let x = 0,
        y = 0,
        z = 0,
        w = 0;
      // Only `order` basis functions are non-zero at a point: those, not every control point.
      for (let b1 = 0; b1 <= pv; b1++) {
        const j = bv.lo + b1;
        if (j < 0 || j >= nv || !bv.w[b1]) continue;
        for (let b0 = 0; b0 <= pu; b0++) {
          const i = bu.lo + b0;
          if (i < 0 || i >= nu) continue;
          const b = bu.w[b0]! * bv.w[b1]!;
          if (!b) continue;
          const o = ((j % dv) * du + (i % du)) * 4;
          const wt = points[o + 3] || 1;
          x += b * wt * points[o]!;
          y += b * wt * points[o + 1]!;
          z += b * wt * points[o + 2]!;
          w += b * wt;
        }
      }
      positions.push(x / (w || 1), y / (w || 1), z / (w || 1));
    }
  }
  // A surface that does not evaluate to finite points (bad weights or knots) is skipped.
  if (!positions.every(Number.isFinite)) return null;
  const faces: number[][] = [];
  const rows = us.length;
  const flip = Number(field('FlipNormals')?.props[0] ?? 0) !== 0;
  for (let j = 0; j + 1 < vs.length; j++)
    for (let i = 0; i + 1 < rows; i++) {
      const q = [j * rows + i, j * rows + i + 1, (j + 1) * rows + i + 1, (j + 1) * rows + i];
      faces.push(flip ? q.reverse() : q);
    }
  return { positions, faces, materials: faces.map(() => 0) };
}

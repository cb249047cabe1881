// The tessellation primitive generator on the CPU, for WebGL2, which has no tessellation
// stage. It places domain points as Mesa's llvmpipe does (its tessellator follows the
// Direct3D 11 reference design, which OpenGL's section 11.2.2 leaves room for): tess
// levels and positions in 16.16 fixed point, fractional levels split into a floor and a
// ceiling tessellation blended by the fraction, and rings built from the outside in. The
// same levels therefore give the same points, bit for bit, as the desktop twin's real
// stage on llvmpipe, and the same number of primitives.

export type TessMode = 'triangles' | 'quads' | 'isolines';
export type TessSpacing = 'equal_spacing' | 'fractional_even_spacing' | 'fractional_odd_spacing';

export interface TessLevels {
  /** gl_TessLevelOuter[0..3]; isolines use [0] (lines) and [1] (segments per line). */
  outer: readonly number[];
  /** gl_TessLevelInner[0..1]. */
  inner: readonly number[];
}

export interface TessDomain {
  /** Domain coordinates (gl_TessCoord), three per point; w is 0 for quads and isolines. */
  coords: Float32Array;
  /** The primitives over those points: triangles, line segments for isolines, or each point once in point mode. */
  indices: Uint16Array | Uint32Array;
  /** Primitives the generator emits: triangles, or line segments for isolines (points in point mode). */
  primitives: number;
}

const ONE = 1 << 16;
const HALF = 1 << 15;
const ONE_THIRD = 0x5555;
const TWO_THIRDS = 0xaaaa;
const EPSILON = 1 / ONE;
const MAX_FACTOR = 64;

/** 1/n in 16.16, n = 0..64 (entry 0 unused). */
const RECIPROCAL = Array.from({ length: MAX_FACTOR + 1 }, (_, n) => (n ? Math.round(ONE / n) : 0));

/** A float32 level in 16.16, rounded to nearest, ties to even, as the hardware converts it. */
function toFixed(f: number): number {
  const x = Math.fround(f) * ONE;
  const r = Math.round(x);
  return r - x === 0.5 && r % 2 !== 0 ? r - 1 : r;
}
const floorFixed = (x: number) => x & ~0xffff;
const ceilFixed = (x: number) => (x & 0xffff ? (x & ~0xffff) + ONE : x);
const isEven = (f: number) => Math.floor(f) % 2 === 0;

/** The value with its highest set bit cleared (within the low 32 bits). */
function removeMSB(v: number): number {
  for (let bit = 31; bit >= 0; bit--) if (v & (1 << bit)) return v & ~(1 << bit);
  return 0;
}

type Parity = 'even' | 'odd';

/** One tess level's split into a floor and a ceiling tessellation of its half. */
interface FactorContext {
  parity: Parity;
  halfFraction: number;
  halfPoints: number;
  splitPoint: number;
  invFloorSegments: number;
  invCeilSegments: number;
}

function factorContext(fxp: number, parity: Parity): FactorContext {
  let half = Math.floor((fxp + 1) / 2);
  // Odd parity, or a factor of 1 under even parity, tessellates the half one step further.
  if (parity === 'odd' || half === HALF) half += HALF;
  const floor = floorFixed(half);
  const ceil = ceilFixed(half);
  const halfPoints = ceil >> 16;
  let splitPoint: number;
  if (ceil === floor) splitPoint = halfPoints + 1;
  else if (parity === 'odd') splitPoint = floor === ONE ? 0 : (removeMSB((floor >> 16) - 1) << 1) + 1;
  else splitPoint = (removeMSB(floor >> 16) << 1) + 1;
  let floorSegments = (floor * 2) >> 16;
  let ceilSegments = (ceil * 2) >> 16;
  if (parity === 'odd') {
    floorSegments -= 1;
    ceilSegments -= 1;
  }
  return {
    parity,
    halfFraction: half - floor,
    halfPoints,
    splitPoint,
    invFloorSegments: RECIPROCAL[floorSegments]!,
    invCeilSegments: RECIPROCAL[ceilSegments]!,
  };
}

function pointsFor(fxp: number, parity: Parity): number {
  return parity === 'odd'
    ? (ceilFixed(HALF + Math.floor((fxp + 1) / 2)) * 2) >> 16
    : ((ceilFixed(Math.floor((fxp + 1) / 2)) * 2) >> 16) + 1;
}

/** The 16.16 position of point `point` along an edge tessellated by `c`. */
function placePoint(c: FactorContext, point: number): number {
  let flip = false;
  if (point >= c.halfPoints) {
    point = (c.halfPoints << 1) - point;
    if (c.parity === 'odd') point -= 1;
    flip = true;
  }
  if (point === c.halfPoints) return HALF;
  const onCeil = point;
  const onFloor = point > c.splitPoint ? point - 1 : point;
  const locFloor = onFloor * c.invFloorSegments;
  const locCeil = onCeil * c.invCeilSegments;
  // Both are at most 0.5 (0x8000), so the blend stays below 2^31.
  const loc = Math.floor((locFloor * (ONE - c.halfFraction) + locCeil * c.halfFraction + HALF) / ONE);
  return flip ? ONE - loc : loc;
}

interface Partitioning {
  integer: boolean;
  parity: Parity;
  lower: number;
  upper: number;
}

function partitioning(spacing: TessSpacing): Partitioning {
  if (spacing === 'fractional_even_spacing') return { integer: false, parity: 'even', lower: 2, upper: 64 };
  if (spacing === 'fractional_odd_spacing') return { integer: false, parity: 'odd', lower: 1, upper: 63 };
  return { integer: true, parity: 'odd', lower: 1, upper: 64 };
}

const clamp = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x)); // NaN → lo

/** A level clamped for the partitioning, rounded up for integer spacing, in 16.16, with its parity. */
function level(f: number, p: Partitioning, lower = p.lower): { fxp: number; parity: Parity } {
  let v = clamp(Number.isNaN(f) ? lower : f, lower, p.upper);
  if (p.integer) v = Math.ceil(v);
  return { fxp: toFixed(v), parity: p.integer ? (isEven(v) ? 'even' : 'odd') : p.parity };
}

/** Index remapping that lets a stitch treat the ring's wrap-around as one increasing row. */
interface WrapPatch {
  insideDelta: number;
  insideBad: number;
  insideReplacement: number;
  outsideBase: number;
  outsideDelta: number;
  outsideBad: number;
  outsideReplacement: number;
}
/** Index remapping for the degenerate middle row of an even quad tessellation, walked backwards. */
interface InvertPatch {
  base: number;
  bad: number;
  replacement: number;
  end: number;
}

type Diagonals = 'inside-to-outside' | 'inside-to-outside-except-middle' | 'mirrored';

/**
 * Points in the order the hardware stores them, and the primitives over them. Triangles
 * are defined clockwise and stored in the winding the evaluation shader asks for.
 */
class DomainBuilder {
  private values: number[] = [];
  private indices: number[] = [];
  wrap: WrapPatch | null = null;
  invert: InvertPatch | null = null;
  constructor(private readonly clockwise: boolean) {}

  add(u: number, v: number, w?: number): void {
    this.values.push(u / ONE, v / ONE, w === undefined ? 0 : w / ONE);
  }
  get count(): number {
    return this.values.length / 3;
  }
  private index(i: number): void {
    const wp = this.wrap,
      ip = this.invert;
    if (wp) {
      if (i >= wp.outsideBase) i = i === wp.outsideBad ? wp.outsideReplacement : i + wp.outsideDelta;
      else i = i === wp.insideBad ? wp.insideReplacement : i + wp.insideDelta;
    } else if (ip) {
      if (i >= ip.base) i = i === ip.bad ? ip.replacement : ip.end - i;
      else if (i === ip.bad) i = ip.replacement;
    }
    this.indices.push(i);
  }
  /** A triangle given clockwise in the domain. */
  triangle(a: number, b: number, c: number): void {
    this.index(a);
    if (this.clockwise) {
      this.index(b);
      this.index(c);
    } else {
      this.index(c);
      this.index(b);
    }
  }
  line(a: number, b: number): void {
    this.index(a);
    this.index(b);
  }
  allPoints(): void {
    for (let p = 0; p < this.count; p++) this.index(p);
  }

  /** Stitches two rows of equal point counts (less one for a trapezoid's ends) with diagonals as asked. */
  stitchRegular(trapezoid: boolean, diagonals: Diagonals, insidePoints: number, inside: number, outside: number): void {
    if (trapezoid) this.triangle(outside, outside + 1, inside), outside++;
    let p = 0;
    const outsideFirst = () => {
      this.triangle(outside, outside + 1, inside);
      this.triangle(inside, outside + 1, inside + 1);
      inside++, outside++;
    };
    const insideFirst = () => {
      this.triangle(inside, outside, outside + 1);
      this.triangle(inside, outside + 1, inside + 1);
      inside++, outside++;
    };
    if (diagonals === 'inside-to-outside') {
      for (; p < insidePoints - 1; p++) insideFirst();
    } else if (diagonals === 'inside-to-outside-except-middle') {
      for (; p < (insidePoints >> 1) - 1; p++) outsideFirst();
      this.triangle(outside, inside + 1, inside);
      this.triangle(outside, outside + 1, inside + 1);
      inside++, outside++, (p += 2);
      for (; p < insidePoints; p++) outsideFirst();
    } else {
      for (; p < insidePoints >> 1; p++) {
        this.triangle(outside, inside + 1, inside);
        this.triangle(outside, outside + 1, inside + 1);
        inside++, outside++;
      }
      for (; p < insidePoints - 1; p++) insideFirst();
    }
    if (trapezoid) this.triangle(outside, outside + 1, inside);
  }

  /**
   * Stitches an outer row to an inner row of another tess level. Points are advanced in
   * the order a ruler function splits an edge, so both halves of the edge mirror each other.
   */
  stitchTransition(
    inside: number,
    insideHalf: number,
    insideParity: Parity,
    outside: number,
    outsideHalf: number,
    outsideParity: Parity,
  ): void {
    if (insideParity === 'odd') insideHalf -= 1;
    if (outsideParity === 'odd') outsideHalf -= 1;
    const start = Math.min(LOOP_START[insideHalf]!, LOOP_START[outsideHalf]!);
    const end = Math.max(LOOP_END[insideHalf]!, LOOP_END[outsideHalf]!);
    const advanceOutside = () => (this.triangle(outside, outside + 1, inside), outside++);
    const advanceInside = () => (this.triangle(inside, outside, inside + 1), inside++);
    if (FINAL_POSITION[0]! < outsideHalf) advanceOutside();
    for (let i = start; i <= end; i++) {
      if (FINAL_POSITION[i]! < insideHalf) advanceInside();
      if (FINAL_POSITION[i]! < outsideHalf) advanceOutside();
    }
    if (insideParity !== outsideParity || insideParity === 'odd') {
      if (insideParity === outsideParity) {
        this.triangle(inside, outside, inside + 1);
        this.triangle(inside + 1, outside, outside + 1);
        inside++, outside++;
      } else if (insideParity === 'even') {
        this.triangle(inside, outside, outside + 1);
        outside++;
      } else {
        this.triangle(inside, outside, inside + 1);
        inside++;
      }
    }
    for (let i = end; i >= start; i--) {
      if (FINAL_POSITION[i]! < outsideHalf) advanceOutside();
      if (FINAL_POSITION[i]! < insideHalf) advanceInside();
    }
    if (FINAL_POSITION[0]! < outsideHalf) advanceOutside();
  }

  done(perPrimitive: number): TessDomain {
    const n = this.values.length / 3;
    const indices = n > 0xffff ? Uint32Array.from(this.indices) : Uint16Array.from(this.indices);
    return { coords: Float32Array.from(this.values), indices, primitives: indices.length / perPrimitive };
  }
}

// Where point i of a half edge lands at the largest tess level, in ruler-function split
// order (odd levels up to 65, even up to 64), and the loop bounds over it per half level.
const FINAL_POSITION = [
  0, 32, 16, 8, 17, 4, 18, 9, 19, 2, 20, 10, 21, 5, 22, 11, 23, 1, 24, 12, 25, 6, 26, 13, 27, 3, 28, 14, 29, 7, 30, 15,
  31,
];
const LOOP_START = [1, 1, 17, 9, 9, 5, 5, 5, 5, 3, 3, 3, 3, 3, 3, 3, 3, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2];
const LOOP_END = [
  0, 0, 17, 17, 25, 25, 25, 25, 29, 29, 29, 29, 29, 29, 29, 29, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31,
  31, 31, 32,
];

const culled = (levels: readonly number[]) => levels.some((l) => !(l > 0));

function isolines(levels: TessLevels, p: Partitioning, out: DomainBuilder, pointMode: boolean): TessDomain {
  const density = levels.outer[0] ?? 1,
    detail = levels.outer[1] ?? 1;
  if (culled([density, detail])) return out.done(1);
  const d = level(detail, p);
  const detailCtx = factorContext(d.fxp, d.parity);
  const perLine = pointsFor(d.fxp, d.parity);
  // Line density is always integer spacing; the line at v = 1 is not drawn.
  const lines = Math.ceil(clamp(density, 1, 64));
  const densityParity: Parity = isEven(lines) ? 'even' : 'odd';
  const densityCtx = factorContext(toFixed(lines), densityParity);
  const count = pointsFor(toFixed(lines), densityParity) - 1;
  for (let line = 0; line < count; line++) {
    const v = placePoint(densityCtx, line);
    for (let k = 0; k < perLine; k++) out.add(placePoint(detailCtx, k), v);
  }
  if (pointMode) {
    out.allPoints();
    return out.done(1);
  }
  for (let line = 0; line < count; line++)
    for (let k = 1; k < perLine; k++) out.line(line * perLine + k - 1, line * perLine + k);
  return out.done(2);
}

function triangles(levels: TessLevels, p: Partitioning, out: DomainBuilder, pointMode: boolean): TessDomain {
  const outerF = [0, 1, 2].map((i) => levels.outer[i] ?? 1);
  const per = pointMode ? 1 : 3;
  if (culled(outerF)) return out.done(per);
  const outer = outerF.map((f) => level(f, p));
  // Integer and fractional odd spacing: any outer level above 1 keeps a ring inside.
  const frame = (p.integer || p.parity === 'odd') && outerF.some((f) => clamp(f, p.lower, p.upper) > 1 + EPSILON / 2);
  const inside = level(levels.inner[0] ?? 1, p, frame ? 1 + EPSILON : p.lower);
  if ((p.integer || p.parity === 'odd') && inside.fxp === ONE && outer.every((o) => o.fxp === ONE)) {
    out.add(0, ONE, 0);
    out.add(0, 0, ONE);
    out.add(ONE, 0, 0);
    if (pointMode) out.allPoints();
    else out.triangle(0, 1, 2);
    return out.done(per);
  }
  const outerCtx = outer.map((o) => factorContext(o.fxp, o.parity));
  const outerPoints = outer.map((o) => pointsFor(o.fxp, o.parity));
  const insideCtx = factorContext(inside.fxp, inside.parity);
  const insidePoints = Math.max(inside.parity === 'odd' ? 4 : 3, pointsFor(inside.fxp, inside.parity));
  const point = (u: number, v: number) => out.add(u, v, ONE - u - v);
  // The outer ring: edge 0 is u = 0, edge 1 v = 0, edge 2 w = 0; each edge leaves its last
  // point to the next, walking edges 0 and 2 backwards.
  outerCtx.forEach((c, edge) => {
    const end = outerPoints[edge]! - 1;
    for (let k = 0; k < end; k++) {
      const t = placePoint(c, edge & 1 ? k : end - k);
      if (edge === 0) point(0, t);
      else point(t, edge === 2 ? ONE - t : 0);
    }
  });
  const rings = insidePoints >> 1;
  for (let ring = 1; ring < rings; ring++) {
    const start = ring,
      end = insidePoints - 1 - ring;
    let perp = placePoint(insideCtx, start) * TWO_THIRDS;
    perp = Math.floor((perp + HALF) / ONE);
    const shift = Math.floor((perp + 1) / 2);
    for (let edge = 0; edge < 3; edge++) {
      for (let k = start; k < end; k++) {
        const t = placePoint(insideCtx, edge & 1 ? k : end - (k - start)) - shift;
        if (edge === 0) point(perp, t);
        else if (edge === 1) point(t, perp);
        else point(t, ONE - t - perp);
      }
    }
  }
  const odd = inside.parity === 'odd';
  if (!odd) point(ONE_THIRD, ONE_THIRD);
  if (pointMode) {
    out.allPoints();
    return out.done(1);
  }
  // Rings, outside in, one side at a time: the first transition stitches the outer levels
  // to the inner one, the rest are regular.
  const ringCount = (insidePoints + 1) >> 1;
  const outsideHalf = outerCtx.map((c) => c.halfPoints);
  const outsideParity = outer.map((o) => o.parity);
  const outsideCount = outerPoints.slice();
  let insideBase = outerPoints.reduce((a, b) => a + b, 0) - 3;
  let outsideBase = 0;
  for (let ring = 1; ring < ringCount; ring++) {
    const insideCount = insidePoints - 2 * ring;
    const edge0Inside = insideBase,
      edge0Outside = outsideBase;
    for (let edge = 0; edge < 3; edge++) {
      let ib = insideBase,
        ob = outsideBase;
      if (edge === 2) {
        // The last side wraps to the ring's first point.
        out.wrap = {
          insideDelta: insideBase,
          insideBad: insideCount - 1,
          insideReplacement: edge0Inside,
          outsideBase: insideCount,
          outsideDelta: outsideBase - insideCount,
          outsideBad: insideCount + outsideCount[edge]! - 1,
          outsideReplacement: edge0Outside,
        };
        ib = 0;
        ob = insideCount;
      }
      if (ring === 1)
        out.stitchTransition(ib, insideCtx.halfPoints, inside.parity, ob, outsideHalf[edge]!, outsideParity[edge]!);
      else out.stitchRegular(true, 'mirrored', insideCount, ib, ob);
      out.wrap = null;
      outsideBase += outsideCount[edge]! - 1;
      insideBase += insideCount - 1;
      outsideCount[edge] = insideCount;
    }
    if (ring === 1) {
      outsideHalf.fill(insideCtx.halfPoints);
      outsideParity.fill(inside.parity);
    }
  }
  if (odd) out.triangle(outsideBase, outsideBase + 1, outsideBase + 2);
  return out.done(3);
}

function quads(levels: TessLevels, p: Partitioning, out: DomainBuilder, pointMode: boolean): TessDomain {
  const outerF = [0, 1, 2, 3].map((i) => levels.outer[i] ?? 1);
  const innerF = [0, 1].map((i) => levels.inner[i] ?? 1);
  const per = pointMode ? 1 : 3;
  if (culled(outerF)) return out.done(per);
  const outer = outerF.map((f) => level(f, p));
  const frame =
    (p.integer || p.parity === 'odd') &&
    [...outerF, ...innerF].some((f) => clamp(f, p.lower, p.upper) > 1 + EPSILON / 2);
  const inside = innerF.map((f) => level(f, p, frame ? 1 + EPSILON : p.lower));
  if ((p.integer || p.parity === 'odd') && inside.every((i) => i.fxp === ONE) && outer.every((o) => o.fxp === ONE)) {
    out.add(0, 0);
    out.add(ONE, 0);
    out.add(ONE, ONE);
    out.add(0, ONE);
    if (pointMode) out.allPoints();
    else out.triangle(0, 1, 3), out.triangle(1, 2, 3);
    return out.done(per);
  }
  const outerCtx = outer.map((o) => factorContext(o.fxp, o.parity));
  const outerPoints = outer.map((o) => pointsFor(o.fxp, o.parity));
  const insideCtx = inside.map((i) => factorContext(i.fxp, i.parity));
  const insidePoints = inside.map((i) => Math.max(i.parity === 'odd' ? 4 : 3, pointsFor(i.fxp, i.parity)));
  // The outer ring: edge 0 is u = 0, edge 1 v = 0, edge 2 u = 1, edge 3 v = 1, edges 0 and 3
  // walked backwards, each leaving its last point to the next.
  outerCtx.forEach((c, edge) => {
    const end = outerPoints[edge]! - 1;
    for (let k = 0; k < end; k++) {
      const t = placePoint(c, edge === 1 || edge === 2 ? k : end - k);
      if (edge & 1) out.add(t, edge === 3 ? ONE : 0);
      else out.add(edge === 2 ? ONE : 0, t);
    }
  });
  const [nu, nv] = insidePoints as [number, number];
  const rings = Math.min(nu, nv) >> 1;
  for (let ring = 1; ring < rings; ring++) {
    const start = ring;
    const end = [nu - 1 - ring, nv - 1 - ring];
    for (let edge = 0; edge < 4; edge++) {
      const across = edge & 1,
        along = (edge + 1) & 1;
      const perp = placePoint(insideCtx[across]!, edge < 2 ? start : end[across]!);
      for (let k = start; k < end[along]!; k++) {
        const t = placePoint(insideCtx[along]!, edge === 1 || edge === 2 ? k : end[along]! - (k - start));
        if (along) out.add(perp, t);
        else out.add(t, perp);
      }
    }
  }
  // An even tessellation ends in a row of points across the middle, along the longer axis
  // (walked backwards along v).
  const row = nu > nv && inside[1]!.parity === 'even' ? 0 : nv >= nu && inside[0]!.parity === 'even' ? 1 : null;
  if (row === 0) {
    for (let k = rings; k <= nu - 1 - rings; k++) out.add(placePoint(insideCtx[0]!, k), HALF);
  } else if (row === 1) {
    for (let k = nv - 1 - rings; k >= rings; k--) out.add(HALF, placePoint(insideCtx[1]!, k));
  }
  if (pointMode) {
    out.allPoints();
    return out.done(1);
  }
  const rowsToCentre = [(nu + 1) >> 1, (nv + 1) >> 1] as const;
  const ringCount = Math.min(rowsToCentre[0], rowsToCentre[1]);
  // Even partitioning leaves a degenerate ring (a row of points) that breaks the usual order.
  const degenerateRing = [
    inside[1]!.parity === 'even' ? rowsToCentre[1] - 1 : -1,
    inside[0]!.parity === 'even' ? rowsToCentre[0] - 1 : -1,
  ];
  const outsideHalf = outerCtx.map((c) => c.halfPoints);
  const outsideParity = outer.map((o) => o.parity);
  const outsideCount = outerPoints.slice();
  let insideBase = outerPoints.reduce((a, b) => a + b, 0) - 4;
  let outsideBase = 0;
  for (let ring = 1; ring < ringCount; ring++) {
    const insideCount = [nu - 2 * ring, nv - 2 * ring];
    const edge0Inside = insideBase,
      edge0Outside = outsideBase;
    for (let edge = 0; edge < 4; edge++) {
      const axis = (edge + 1) & 1;
      let ib = insideBase,
        ob = outsideBase;
      if (edge === 3) {
        if (ring === degenerateRing[axis]) {
          const base = insideBase + 1;
          out.invert = {
            base,
            bad: outsideBase + outsideCount[edge]! - 1,
            replacement: edge0Outside,
            end: (base << 1) - 1,
          };
          ib = base;
        } else {
          out.wrap = {
            insideDelta: insideBase,
            insideBad: insideCount[axis]! - 1,
            insideReplacement: edge0Inside,
            outsideBase: insideCount[axis]!,
            outsideDelta: outsideBase - insideCount[axis]!,
            outsideBad: insideCount[axis]! + outsideCount[edge]! - 1,
            outsideReplacement: edge0Outside,
          };
          ib = 0;
          ob = insideCount[axis]!;
        }
      } else if (edge === 2 && ring === degenerateRing[axis]) {
        out.invert = { base: insideBase, bad: -1, replacement: -1, end: insideBase << 1 };
      }
      if (ring === 1)
        out.stitchTransition(
          ib,
          insideCtx[axis]!.halfPoints,
          inside[axis]!.parity,
          ob,
          outsideHalf[edge]!,
          outsideParity[edge]!,
        );
      else out.stitchRegular(true, 'mirrored', insideCount[axis]!, ib, ob);
      out.wrap = null;
      out.invert = null;
      outsideBase += outsideCount[edge]! - 1;
      if (edge === 2 && ring === degenerateRing[axis]) insideBase -= insideCount[axis]! - 1;
      else insideBase += insideCount[axis]! - 1;
      outsideCount[edge] = insideCount[axis]!;
    }
    if (ring === 1) {
      for (let edge = 0; edge < 4; edge++) {
        outsideHalf[edge] = insideCtx[edge & 1]!.halfPoints;
        outsideParity[edge] = inside[edge & 1]!.parity;
      }
    }
  }
  // The middle: a strip of quads along the longer axis when the shorter one is odd.
  if (nu > nv && inside[1]!.parity === 'odd') {
    const quadsInStrip = (((nu >> 1) - (nv >> 1)) << 1) + (inside[0]!.parity === 'even' ? 2 : 1);
    const base = outsideBase + quadsInStrip + 2;
    out.invert = { base, bad: base, replacement: outsideBase, end: base + base + quadsInStrip };
    out.stitchRegular(false, 'inside-to-outside', quadsInStrip + 1, base, outsideBase + 1);
    out.invert = null;
  } else if (nv >= nu && inside[0]!.parity === 'odd') {
    const quadsInStrip = (((nv >> 1) - (nu >> 1)) << 1) + (inside[1]!.parity === 'even' ? 2 : 1);
    const base = outsideBase + quadsInStrip + 1;
    out.invert = { base, bad: -1, replacement: -1, end: base + base + quadsInStrip };
    out.stitchRegular(
      false,
      inside[1]!.parity === 'even' ? 'inside-to-outside' : 'inside-to-outside-except-middle',
      quadsInStrip + 1,
      base,
      outsideBase,
    );
    out.invert = null;
  }
  return out.done(3);
}

const cache = new Map<string, TessDomain>();
/** Domains kept, oldest dropped first. */
const CACHE_LIMIT = 4096;

// The reference design defines triangles clockwise in its (u, v) frame, which is GL's ccw.
const CLOCKWISE_ORDER: TessOrder = 'ccw';

/** Triangle winding in the domain, as the evaluation shader's `cw` or `ccw` layout asks. */
export type TessOrder = 'cw' | 'ccw';

/** The domain points and primitives of a patch, generated afresh (tessellate() caches them). */
export function generateDomain(
  mode: TessMode,
  spacing: TessSpacing,
  levels: TessLevels,
  pointMode = false,
  order: TessOrder = 'ccw',
): TessDomain {
  const p = partitioning(spacing);
  const out = new DomainBuilder(order === CLOCKWISE_ORDER);
  return mode === 'isolines'
    ? isolines(levels, p, out, pointMode)
    : mode === 'triangles'
      ? triangles(levels, p, out, pointMode)
      : quads(levels, p, out, pointMode);
}

/**
 * The domain points and primitives of a patch, cached per mode, spacing, levels, winding
 * and point mode. `pointMode` gives every point once instead of triangles or lines.
 */
export function tessellate(
  mode: TessMode,
  spacing: TessSpacing,
  levels: TessLevels,
  pointMode = false,
  order: TessOrder = 'ccw',
): TessDomain {
  const key = `${mode}/${spacing}/${levels.outer.join(',')}/${levels.inner.join(',')}/${pointMode ? 'p' : ''}${order}`;
  let d = cache.get(key);
  if (!d) {
    d = generateDomain(mode, spacing, levels, pointMode, order);
    // Levels that change every frame (by distance, by time) would grow it without end.
    if (cache.size >= CACHE_LIMIT) cache.delete(cache.keys().next().value!);
    cache.set(key, d);
  }
  return d;
}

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
  return { parity, halfFraction: half - floor, halfPoints, splitPoint, invFloorSegments: RECIPROCAL[floorSegments]!, invCeilSegments: RECIPROCAL[ceilSegments]! };
}

function pointsFor(fxp: number, parity: Parity): number {
  return parity === 'odd' ? (ceilFixed(HALF + Math.floor((fxp + 1) / 2)) * 2) >> 16 : ((ceilFixed(Math.floor((fxp + 1) / 2)) * 2) >> 16) + 1;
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

class PointSink {
  private values: number[] = [];
  add(u: number, v: number, w?: number): void {
    this.values.push(u / ONE, v / ONE, w === undefined ? 0 : w / ONE);
  }
  get count(): number {
    return this.values.length / 3;
  }
  done(primitives: number): TessDomain {
    return { coords: Float32Array.from(this.values), primitives };
  }
}

const culled = (levels: readonly number[]) => levels.some((l) => !(l > 0));

function isolines(levels: TessLevels, p: Partitioning, pointMode: boolean): TessDomain {
  const density = levels.outer[0] ?? 1, detail = levels.outer[1] ?? 1;
  const out = new PointSink();
  if (culled([density, detail])) return out.done(0);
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
  return out.done(pointMode ? count * perLine : count * (perLine - 1));
}

function triangles(levels: TessLevels, p: Partitioning, pointMode: boolean): TessDomain {
  const outerF = [0, 1, 2].map((i) => levels.outer[i] ?? 1);
  const out = new PointSink();
  if (culled(outerF)) return out.done(0);
  const outer = outerF.map((f) => level(f, p));
  // Integer and fractional odd spacing: any outer level above 1 keeps a ring inside.
  const frame = (p.integer || p.parity === 'odd') && outerF.some((f) => clamp(f, p.lower, p.upper) > 1 + EPSILON / 2);
  const inside = level(levels.inner[0] ?? 1, p, frame ? 1 + EPSILON : p.lower);
  if ((p.integer || p.parity === 'odd') && inside.fxp === ONE && outer.every((o) => o.fxp === ONE)) {
    out.add(0, 0, ONE);
    out.add(ONE, 0, 0);
    out.add(0, ONE, 0);
    return out.done(pointMode ? 3 : 1);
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
    const start = ring, end = insidePoints - 1 - ring;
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
  const even = inside.parity === 'even';
  if (even) point(ONE_THIRD, ONE_THIRD);
  // Primitives: each ring transition stitches, side by side, an outer run of a segments to
  // an inner run of b in a + b triangles.
  const segments = (ring: number) => insidePoints - 1 - 2 * ring; // per side of inner ring `ring`
  let count = 0;
  for (let edge = 0; edge < 3; edge++) count += outerPoints[edge]! - 1 + (rings > 1 ? segments(1) : 0);
  for (let ring = 1; ring + 1 < rings; ring++) count += 3 * (segments(ring) + segments(ring + 1));
  // The centre: an odd tessellation ends in one triangle; an even one in a point the last ring fans to.
  if (rings > 1) count += even ? 3 * segments(rings - 1) : 1;
  return out.done(pointMode ? out.count : count);
}

function quads(levels: TessLevels, p: Partitioning, pointMode: boolean): TessDomain {
  const outerF = [0, 1, 2, 3].map((i) => levels.outer[i] ?? 1);
  const innerF = [0, 1].map((i) => levels.inner[i] ?? 1);
  const out = new PointSink();
  if (culled(outerF)) return out.done(0);
  const outer = outerF.map((f) => level(f, p));
  const frame = (p.integer || p.parity === 'odd') && [...outerF, ...innerF].some((f) => clamp(f, p.lower, p.upper) > 1 + EPSILON / 2);
  const inside = innerF.map((f) => level(f, p, frame ? 1 + EPSILON : p.lower));
  if ((p.integer || p.parity === 'odd') && inside.every((i) => i.fxp === ONE) && outer.every((o) => o.fxp === ONE)) {
    out.add(0, 0);
    out.add(ONE, 0);
    out.add(ONE, ONE);
    out.add(0, ONE);
    return out.done(pointMode ? 4 : 2);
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
      const across = edge & 1, along = (edge + 1) & 1;
      const perp = placePoint(insideCtx[across]!, edge < 2 ? start : end[across]!);
      for (let k = start; k < end[along]!; k++) {
        const t = placePoint(insideCtx[along]!, edge === 1 || edge === 2 ? k : end[along]! - (k - start));
        if (along) out.add(perp, t);
        else out.add(t, perp);
      }
    }
  }
  // An even tessellation ends in a row of points across the middle, along the longer axis.
  const row = nu > nv && inside[1]!.parity === 'even' ? 0 : nv >= nu && inside[0]!.parity === 'even' ? 1 : null;
  if (row !== null) {
    for (let k = rings; k <= insidePoints[row]! - 1 - rings; k++) {
      const t = placePoint(insideCtx[row]!, k);
      if (row === 0) out.add(t, HALF);
      else out.add(HALF, t);
    }
  }
  if (pointMode) return out.done(out.count);
  // Primitives: each ring transition stitches, side by side, an outer run of a segments to
  // an inner run of b in a + b triangles; the middle is the row, or a strip of quads.
  const along = (edge: number) => (edge & 1 ? 0 : 1); // edges 0 and 2 run along v, 1 and 3 along u
  const seg = (ring: number, edge: number) => insidePoints[along(edge)]! - 1 - 2 * ring;
  const rowSeg = (edge: number) => (row !== null && along(edge) === row ? insidePoints[row]! - 1 - 2 * rings : 0);
  let count = 0;
  for (let edge = 0; edge < 4; edge++) {
    count += outerPoints[edge]! - 1 + (rings > 1 ? seg(1, edge) : rowSeg(edge));
    for (let ring = 1; ring + 1 < rings; ring++) count += seg(ring, edge) + seg(ring + 1, edge);
    if (rings > 1 && row !== null) count += seg(rings - 1, edge) + rowSeg(edge);
  }
  if (rings > 1 && row === null) count += 2 * seg(rings - 1, 0) * seg(rings - 1, 1);
  return out.done(count);
}

const cache = new Map<string, TessDomain>();

/**
 * The domain points and primitive count for a patch, cached per mode, spacing and levels.
 * `pointMode` counts points instead of triangles or lines.
 */
export function tessellate(mode: TessMode, spacing: TessSpacing, levels: TessLevels, pointMode = false): TessDomain {
  const key = `${mode}/${spacing}/${levels.outer.join(',')}/${levels.inner.join(',')}/${pointMode ? 'p' : ''}`;
  let d = cache.get(key);
  if (!d) {
    const p = partitioning(spacing);
    d = mode === 'isolines' ? isolines(levels, p, pointMode) : mode === 'triangles' ? triangles(levels, p, pointMode) : quads(levels, p, pointMode);
    cache.set(key, d);
  }
  return d;
}

// Compares loaded geometry with a ufbx reference .obj: bounds, surface area, and the largest
// distance from our vertices to the reference surface, each relative to the reference's
// bounding-box diagonal.

/**
 * References in a frame of their own rather than the file's: valo's world (Y-up) or
 * Blender's (Z-up), in metres or centimetres. `blender_340_z_up.obj` is the one ufbx's own
 * suite compares Y-up in metres (its `_root` variant with `ufbxt_y_up_meters_root_opts`; its
 * plain comparison of the file is marked expected to fail). Its sibling
 * `blender_340_y_up.obj` is the same Blender scene in Blender's own frame, Z-up in metres,
 * and `revit_wall_square.obj` is Y-up in centimetres (its file is Z-up in feet): each
 * matches there to about 1e-7, nowhere else. All others are in the file's own units and axes.
 */
export const REFERENCE_FRAMES = new Map<string, 'y-up-metres' | 'z-up-metres' | 'y-up-centimetres'>([
  ['ufbx/blender_340_z_up.obj', 'y-up-metres'],
  ['ufbx/blender_340_y_up.obj', 'z-up-metres'],
  ['ufbx/revit_wall_square.obj', 'y-up-centimetres'],
]);

export interface ObjReference {
  positions: Float64Array;
  /** Triangles as vertex indices (polygons fanned). */
  triangles: Uint32Array;
  /** Total polygon area by Newell's formula, right for concave polygons too. */
  area: number;
  /**
   * Its `# ufbx:` flags. `position_scale` is not applied: it undoes ufbx's own unit
   * normalisation, and this comparison is in the file's units (the files that carry it
   * match as they are).
   */
  flags: Set<string>;
  tolerance: number;
  /** Object names of its `g` and `o` lines (`default` left out), or of 3ds Max's `# object` comments. */
  groups: string[];
}

export function parseObj(text: string): ObjReference {
  const pos: number[] = [];
  const tri: number[] = [];
  let polygonArea = 0;
  const flags = new Set<string>();
  let tolerance = 1e-3;
  const groups = new Set<string>();
  for (const raw of text.split('\n')) {
    const line = raw.trim();
    // 3ds Max's OBJ exporter names its objects in comments (`# object Plane001`), not g/o lines.
    const maxObject = /^# object (\S+)$/.exec(line);
    if (maxObject) groups.add(maxObject[1]!);
    if (/^[go] /.test(line)) {
      for (const g of line.slice(2).trim().split(/\s+/)) if (g && g !== 'default') groups.add(g);
      continue;
    }
    if (line.startsWith('# ufbx:')) {
      for (const f of line.slice(7).trim().split(/\s+/)) {
        const [k, v] = f.split('=');
        flags.add(k!);
        if (k === 'tolerance') tolerance = Number(v);
      }
      continue;
    }
    if (line.startsWith('v ')) {
      const [, x, y, z] = line.split(/\s+/);
      pos.push(Number(x), Number(y), Number(z));
    } else if (line.startsWith('f ')) {
      const count = pos.length / 3;
      const idx = line
        .split(/\s+/)
        .slice(1)
        .map((t) => {
          const i = parseInt(t.split('/')[0]!, 10);
          return i < 0 ? count + i : i - 1;
        });
      for (let k = 1; k + 1 < idx.length; k++) tri.push(idx[0]!, idx[k]!, idx[k + 1]!);
      // Quads and triangles: the sum of their triangles (non-planar quads have no other
      // area). N-gons: Newell's area, right for the concave ones a fan would overlap.
      if (idx.length <= 4) {
        for (let k = 1; k + 1 < idx.length; k++) polygonArea += triangleArea(pos, idx[0]!, idx[k]!, idx[k + 1]!);
        continue;
      }
      let nx = 0,
        ny = 0,
        nz = 0;
      for (let k = 0; k < idx.length; k++) {
        const a = idx[k]! * 3,
          b = idx[(k + 1) % idx.length]! * 3;
        nx += (pos[a + 1]! - pos[b + 1]!) * (pos[a + 2]! + pos[b + 2]!);
        ny += (pos[a + 2]! - pos[b + 2]!) * (pos[a]! + pos[b]!);
        nz += (pos[a]! - pos[b]!) * (pos[a + 1]! + pos[b + 1]!);
      }
      polygonArea += Math.hypot(nx, ny, nz) / 2;
    }
  }
  return {
    positions: Float64Array.from(pos),
    triangles: Uint32Array.from(tri),
    area: polygonArea,
    flags,
    tolerance,
    groups: [...groups],
  };
}

function triangleArea(p: number[], i0: number, i1: number, i2: number): number {
  const [a, b, c] = [i0 * 3, i1 * 3, i2 * 3];
  const ux = p[b]! - p[a]!,
    uy = p[b + 1]! - p[a + 1]!,
    uz = p[b + 2]! - p[a + 2]!;
  const vx = p[c]! - p[a]!,
    vy = p[c + 1]! - p[a + 1]!,
    vz = p[c + 2]! - p[a + 2]!;
  return Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
}

export interface Comparison {
  ok: boolean;
  aabbRelErr: number;
  areaRelErr: number;
  maxDistRel: number;
}

type V = [number, number, number];

/** Bounds of the vertices the triangles use (a reference's loose vertices are not geometry), or of all without triangles. */
function bounds(p: ArrayLike<number>, t?: ArrayLike<number>): { min: V; max: V } {
  const min: V = [Infinity, Infinity, Infinity];
  const max: V = [-Infinity, -Infinity, -Infinity];
  const add = (i: number) => {
    for (let c = 0; c < 3; c++) {
      min[c] = Math.min(min[c]!, p[i + c]!);
      max[c] = Math.max(max[c]!, p[i + c]!);
    }
  };
  if (t?.length) for (let k = 0; k < t.length; k++) add(t[k]! * 3);
  else for (let i = 0; i + 2 < p.length; i += 3) add(i);
  return { min, max };
}

function area(p: ArrayLike<number>, t: ArrayLike<number>): number {
  let a = 0;
  for (let i = 0; i + 2 < t.length; i += 3) {
    const [i0, i1, i2] = [t[i]! * 3, t[i + 1]! * 3, t[i + 2]! * 3];
    const ux = p[i1]! - p[i0]!,
      uy = p[i1 + 1]! - p[i0 + 1]!,
      uz = p[i1 + 2]! - p[i0 + 2]!;
    const vx = p[i2]! - p[i0]!,
      vy = p[i2 + 1]! - p[i0 + 1]!,
      vz = p[i2 + 2]! - p[i0 + 2]!;
    a += Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / 2;
  }
  return a;
}

/** Squared distance from p to triangle abc; degenerate triangles fall back to their edges. */
function pointTriangle2(p: V, a: V, b: V, c: V): number {
  const d = closest2(p, a, b, c);
  if (Number.isFinite(d)) return d;
  const sub = (x: V, y: V): V => [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
  const dot = (x: V, y: V) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  const seg = (x: V, y: V) => {
    const e = sub(y, x);
    const len2 = dot(e, e);
    const t = len2 > 0 ? Math.max(0, Math.min(1, dot(sub(p, x), e) / len2)) : 0;
    const q: V = [x[0] + e[0] * t, x[1] + e[1] * t, x[2] + e[2] * t];
    return dot(sub(p, q), sub(p, q));
  };
  return Math.min(seg(a, b), seg(b, c), seg(c, a));
}

/** Squared distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5). */
function closest2(p: V, a: V, b: V, c: V): number {
  const sub = (x: V, y: V): V => [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
  const dot = (x: V, y: V) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  const ab = sub(b, a),
    ac = sub(c, a),
    ap = sub(p, a);
  const d1 = dot(ab, ap),
    d2 = dot(ac, ap);
  const at = (q: V) => dot(sub(p, q), sub(p, q));
  const lerp = (x: V, y: V, t: number): V => [
    x[0] + (y[0] - x[0]) * t,
    x[1] + (y[1] - x[1]) * t,
    x[2] + (y[2] - x[2]) * t,
  ];
  if (d1 <= 0 && d2 <= 0) return at(a);
  const bp = sub(p, b);
  const d3 = dot(ab, bp),
    d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(b);
  const vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(lerp(a, b, d1 / (d1 - d3)));
  const cp = sub(p, c);
  const d5 = dot(ab, cp),
    d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(c);
  const vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(lerp(a, c, d2 / (d2 - d6)));
  const va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return at(lerp(b, c, (d4 - d3) / (d4 - d3 + (d5 - d6))));
  const denom = 1 / (va + vb + vc);
  const v = vb * denom,
    w = vc * denom;
  return at([a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w]);
}

/** Largest distance from any of `points` to the triangle soup, through a uniform grid. */
function maxDistance(points: ArrayLike<number>, ref: ObjReference, diag: number): number {
  const p = ref.positions;
  const t = ref.triangles;
  if (t.length === 0) {
    // A reference without faces: distance to its points.
    let worst = 0;
    for (let v = 0; v + 2 < points.length; v += 3) {
      let best = Infinity;
      for (let r = 0; r + 2 < p.length; r += 3)
        best = Math.min(best, Math.hypot(points[v]! - p[r]!, points[v + 1]! - p[r + 1]!, points[v + 2]! - p[r + 2]!));
      worst = Math.max(worst, best);
    }
    return worst;
  }
  const b = bounds(p);
  const n = Math.max(1, Math.min(64, Math.round(Math.cbrt(t.length / 3))));
  const size: V = [0, 1, 2].map((c) => Math.max((b.max[c]! - b.min[c]!) / n, diag * 1e-6)) as V;
  const h = Math.min(...size);
  const cells = new Map<number, number[]>();
  const cell = (x: number, c: number) => Math.max(0, Math.min(n - 1, Math.floor((x - b.min[c]!) / size[c]!)));
  const key = (i: number, j: number, k: number) => (i * n + j) * n + k;
  const corner = (v: number): V => [p[v * 3]!, p[v * 3 + 1]!, p[v * 3 + 2]!];
  for (let i = 0; i < t.length; i += 3) {
    const vs = [corner(t[i]!), corner(t[i + 1]!), corner(t[i + 2]!)];
    const lo = [0, 1, 2].map((c) => cell(Math.min(...vs.map((v) => v[c]!)), c));
    const hi = [0, 1, 2].map((c) => cell(Math.max(...vs.map((v) => v[c]!)), c));
    for (let x = lo[0]!; x <= hi[0]!; x++)
      for (let y = lo[1]!; y <= hi[1]!; y++)
        for (let z = lo[2]!; z <= hi[2]!; z++) {
          const k = key(x, y, z);
          (cells.get(k) ?? cells.set(k, []).get(k)!).push(i);
        }
  }
  let worst = 0;
  for (let v = 0; v + 2 < points.length; v += 3) {
    const q: V = [points[v]!, points[v + 1]!, points[v + 2]!];
    const ci = [0, 1, 2].map((c) => cell(q[c]!, c));
    let best = Infinity;
    const seen = new Set<number>();
    for (let ring = 0; ring <= n; ring++) {
      for (let x = ci[0]! - ring; x <= ci[0]! + ring; x++)
        for (let y = ci[1]! - ring; y <= ci[1]! + ring; y++)
          for (let z = ci[2]! - ring; z <= ci[2]! + ring; z++) {
            if (Math.max(Math.abs(x - ci[0]!), Math.abs(y - ci[1]!), Math.abs(z - ci[2]!)) !== ring) continue;
            if (x < 0 || y < 0 || z < 0 || x >= n || y >= n || z >= n) continue;
            for (const tri of cells.get(key(x, y, z)) ?? []) {
              if (seen.has(tri)) continue;
              seen.add(tri);
              best = Math.min(best, pointTriangle2(q, corner(t[tri]!), corner(t[tri + 1]!), corner(t[tri + 2]!)));
            }
          }
      // Anything in a further ring is at least `ring * h` away.
      if (best !== Infinity && Math.sqrt(best) <= ring * h) break;
    }
    worst = Math.max(worst, Math.sqrt(best));
  }
  return worst;
}

export function compare(positions: Float64Array, triangles: Uint32Array, ref: ObjReference): Comparison {
  const rb = bounds(ref.positions, ref.triangles);
  const ob = bounds(positions, triangles);
  const diag = Math.hypot(rb.max[0] - rb.min[0], rb.max[1] - rb.min[1], rb.max[2] - rb.min[2]) || 1;
  let aabb = 0;
  for (let c = 0; c < 3; c++)
    aabb = Math.max(aabb, Math.abs(ob.min[c]! - rb.min[c]!), Math.abs(ob.max[c]! - rb.max[c]!));
  const aabbRelErr = aabb / diag;
  // A reference without faces has no area to compare.
  const areaRelErr = ref.triangles.length ? Math.abs(area(positions, triangles) - ref.area) / (diag * diag) : 0;
  const maxDistRel = maxDistance(positions, ref, diag) / diag;
  const tol = ref.tolerance;
  return { ok: aabbRelErr <= tol && areaRelErr <= tol && maxDistRel <= tol, aabbRelErr, areaRelErr, maxDistRel };
}

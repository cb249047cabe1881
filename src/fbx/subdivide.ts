// Catmull-Clark subdivision for meshes the file marks as subdivision surfaces (Maya's smooth
// mesh preview, Blender's Subdivision Surface modifier): FBXLoader gives the control cage,
// and a modeller shows the smooth surface. Boundaries follow the file's BoundaryRule: edges
// stay on the boundary curve, and corners stay put where the rule makes them sharp. UVs are
// interpolated linearly within each face. Edge and vertex creases are semi-sharp, as in
// OpenSubdiv: sharpness falls by 1 a level, and a fractional sharpness blends the smooth and
// the sharp rule.
import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import { properties, type FBXNode } from './fbx-tree.js';

export interface PolygonMesh {
  /** xyz per control vertex. */
  positions: number[];
  /** Control-vertex indices of each face. */
  faces: number[][];
  /** UV per face corner, in the order of `faces` flattened; absent without UVs. */
  uvs?: number[][];
  /** Material index per face. */
  materials: number[];
  /** Crease sharpness of edges (by `edgeKey`), 0 smooth; each level takes 1 off. */
  edgeSharpness?: Map<string, number>;
  /** Crease sharpness of control vertices (corners), 0 smooth. */
  vertexSharpness?: number[];
}

/** The key of the edge between two control vertices, either way round. */
export function edgeKey(a: number, b: number): string {
  return a < b ? `${a},${b}` : `${b},${a}`;
}

export interface SubdivisionSettings {
  levels: number;
  /** Boundary corners (vertices on two boundary edges only) stay where they are. */
  sharpCorners: boolean;
}

/**
 * The subdivision a Geometry node asks for: Smoothness 2 or 3 (medium, fine) with preview
 * levels above zero and a boundary rule set. ZBrush writes Smoothness 3 with the legacy
 * boundary rule (0) on meshes it does not mean to smooth, and their reference files are
 * the cage. Null for a plain polygon mesh.
 */
export function subdivisionSettings(geometry: FBXNode): SubdivisionSettings | null {
  const field = (name: string) => {
    const n = geometry.children.find((c) => c.name === name);
    return n ? Number(n.props[0]) : undefined;
  };
  const smoothness = field('Smoothness') ?? Number(properties(geometry).get('Smoothness')?.[0] ?? 0);
  const levels = field('PreviewDivisionLevels') ?? 0;
  // BoundaryRule: 0 legacy, 1 crease all (sharp corners), 2 crease edges only.
  const rule = field('BoundaryRule') ?? 0;
  if (!(smoothness >= 2) || !(levels >= 1) || rule === 0) return null;
  return { levels: Math.min(levels, 4), sharpCorners: rule !== 2 };
}

const numbers = (v: unknown): number[] =>
  ArrayBuffer.isView(v) ? Array.from(v as unknown as ArrayLike<number>, Number) : Array.isArray(v) ? v.map(Number) : [];

/** The control cage of a Geometry node: vertices, polygons, per-corner UVs and per-face materials. */
export function readPolygonMesh(geometry: FBXNode): PolygonMesh | null {
  const get = (name: string, n: FBXNode = geometry) => n.children.find((c) => c.name === name);
  const positions = numbers(get('Vertices')?.props[0]);
  const index = numbers(get('PolygonVertexIndex')?.props[0]);
  // A damaged cage (a partial vertex, or a face naming vertices it lacks) is left to
  // FBXLoader's own triangles.
  if (!positions.length || !index.length || positions.length % 3 !== 0) return null;
  const faces: number[][] = [];
  let face: number[] = [];
  for (const i of index) {
    if (i < 0) {
      face.push(~i);
      faces.push(face);
      face = [];
    } else face.push(i);
  }
  if (face.length) return null;
  const vcount = positions.length / 3;
  if (faces.some((f) => f.some((v) => !Number.isInteger(v) || v < 0 || v >= vcount))) return null;
  const corners = faces.reduce((n, f) => n + f.length, 0);
  let uvs: number[][] | undefined;
  const uvLayer = geometry.children.find((c) => c.name === 'LayerElementUV' && Number(c.props[0] ?? 0) === 0);
  if (uvLayer) {
    const mapping = String(get('MappingInformationType', uvLayer)?.props[0] ?? '');
    const reference = String(get('ReferenceInformationType', uvLayer)?.props[0] ?? '');
    const data = numbers(get('UV', uvLayer)?.props[0]);
    const uvIndex = numbers(get('UVIndex', uvLayer)?.props[0]);
    if (/ByPolygonVertex/i.test(mapping)) {
      uvs = [];
      for (let c = 0; c < corners; c++) {
        const k = /IndexToDirect|Index$/i.test(reference) ? (uvIndex[c] ?? 0) : c;
        uvs.push([data[k * 2] ?? 0, data[k * 2 + 1] ?? 0]);
      }
    } else if (/ByVertice|ByControlPoint/i.test(mapping)) {
      uvs = [];
      for (const f of faces)
        for (const v of f) {
          const k = /IndexToDirect/i.test(reference) ? (uvIndex[v] ?? 0) : v;
          uvs.push([data[k * 2] ?? 0, data[k * 2 + 1] ?? 0]);
        }
    }
  }
  const materialLayer = geometry.children.find((c) => c.name === 'LayerElementMaterial');
  const materialData = numbers(materialLayer && get('Materials', materialLayer)?.props[0]);
  const byPolygon =
    materialLayer && /ByPolygon$/i.test(String(get('MappingInformationType', materialLayer)?.props[0] ?? ''));
  const materials = faces.map((_, f) => (byPolygon ? (materialData[f] ?? 0) : (materialData[0] ?? 0)));
  // Creases: FBX stores Maya's sharpness divided by 10, per edge of the Edges list (each a
  // polygon-vertex index where the edge starts) and per control vertex.
  const edgeSharpness = new Map<string, number>();
  const edgeLayer = geometry.children.find((c) => c.name === 'LayerElementEdgeCrease');
  const edgeStarts = numbers(get('Edges')?.props[0]);
  if (edgeLayer && edgeStarts.length) {
    const values = numbers(get('EdgeCrease', edgeLayer)?.props[0]);
    const next: number[] = [];
    for (const f of faces) for (let k = 0; k < f.length; k++) next.push(f[(k + 1) % f.length]!);
    const flat = faces.flat();
    edgeStarts.forEach((pv, e) => {
      const sharp = (values[e] ?? 0) * 10;
      if (sharp > 0 && flat[pv] !== undefined) edgeSharpness.set(edgeKey(flat[pv]!, next[pv]!), sharp);
    });
  }
  const vertexLayer = geometry.children.find((c) => c.name === 'LayerElementVertexCrease');
  const vertexSharpness = vertexLayer
    ? numbers(get('VertexCrease', vertexLayer)?.props[0]).map((v) => v * 10)
    : undefined;
  return {
    positions,
    faces,
    ...(uvs ? { uvs } : {}),
    materials,
    ...(edgeSharpness.size ? { edgeSharpness } : {}),
    ...(vertexSharpness?.some((v) => v > 0) ? { vertexSharpness } : {}),
  };
}

/**
 * One level of Catmull-Clark subdivision: every face becomes quads, one per corner, each
 * starting at the edge point before its corner (as Maya and ufbx order them, which decides
 * the diagonal a non-planar quad is split along).
 */
export function subdivideOnce(m: PolygonMesh, sharpCorners: boolean): PolygonMesh {
  const vcount = m.positions.length / 3;
  const p = (i: number) => [m.positions[i * 3]!, m.positions[i * 3 + 1]!, m.positions[i * 3 + 2]!];
  const out: number[] = [];
  const add = (v: number[]) => (out.push(v[0]!, v[1]!, v[2]!), out.length / 3 - 1);
  const mean = (vs: number[][]) => [0, 1, 2].map((c) => vs.reduce((s, v) => s + v[c]!, 0) / vs.length);

  // Edges, with the faces on each side.
  const edges = new Map<string, { a: number; b: number; faces: number[] }>();
  m.faces.forEach((f, fi) => {
    for (let k = 0; k < f.length; k++) {
      const a = f[k]!,
        b = f[(k + 1) % f.length]!;
      const key = edgeKey(a, b);
      const e = edges.get(key) ?? edges.set(key, { a: Math.min(a, b), b: Math.max(a, b), faces: [] }).get(key)!;
      e.faces.push(fi);
    }
  });
  const facePoint = m.faces.map((f) => mean(f.map(p)));
  const vertexEdges: string[][] = Array.from({ length: vcount }, () => []);
  const vertexFaces: number[][] = Array.from({ length: vcount }, () => []);
  for (const [key, e] of edges) vertexEdges[e.a]!.push(key), vertexEdges[e.b]!.push(key);
  m.faces.forEach((f, fi) => f.forEach((v) => vertexFaces[v]!.push(fi)));

  // Sharpness: boundary and non-manifold edges are always sharp.
  const sharpness = (key: string) => {
    const e = edges.get(key)!;
    return e.faces.length !== 2 ? Infinity : (m.edgeSharpness?.get(key) ?? 0);
  };
  const vsharp = (v: number) => m.vertexSharpness?.[v] ?? 0;
  const lerp = (a: number[], b: number[], t: number) => [0, 1, 2].map((c) => a[c]! + (b[c]! - a[c]!) * t);

  // New vertices: moved control vertices, then edge points, then face points.
  for (let v = 0; v < vcount; v++) {
    const V = p(v);
    const keys = vertexEdges[v]!;
    if (!keys.length) {
      add(V);
      continue;
    }
    const es = keys.map((k) => edges.get(k)!);
    const open = es.filter((e) => e.faces.length !== 2);
    const smoothPoint = () => {
      const n = es.length;
      const Q = mean(vertexFaces[v]!.map((f) => facePoint[f]!));
      const R = mean(es.map((e) => mean([p(e.a), p(e.b)])));
      return [0, 1, 2].map((c) => (Q[c]! + 2 * R[c]! + (n - 3) * V[c]!) / n);
    };
    const creasePoint = (ks: string[]) => {
      const [x, y] = ks.map((k) => {
        const e = edges.get(k)!;
        return p(e.a === v ? e.b : e.a);
      });
      return [0, 1, 2].map((c) => 0.75 * V[c]! + 0.125 * (x![c]! + y![c]!));
    };
    // A boundary corner is sharp where the boundary rule says so; a non-manifold vertex always.
    if ((open.length === 2 && sharpCorners && es.length === 2) || (open.length > 0 && open.length !== 2)) {
      add(V);
      continue;
    }
    const sharpKeys = keys.filter((k) => sharpness(k) > 0);
    const rule = (count: number, corner: boolean) =>
      corner || count > 2 ? 'corner' : count === 2 ? 'crease' : 'smooth';
    const point = (r: string) => (r === 'corner' ? V : r === 'crease' ? creasePoint(sharpKeys) : smoothPoint());
    const parent = rule(sharpKeys.length, vsharp(v) > 0);
    const child = rule(keys.filter((k) => sharpness(k) > 1).length, vsharp(v) > 1);
    if (parent === child || parent === 'smooth') {
      add(point(parent));
      continue;
    }
    // The rule changes at this level: blend by the fractional sharpness that is running out.
    const finite = sharpKeys.map(sharpness).filter((x) => Number.isFinite(x));
    const w = Math.min(
      1,
      vsharp(v) > 0 && vsharp(v) <= 1
        ? vsharp(v)
        : finite.length
          ? finite.reduce((a, b) => a + b, 0) / finite.length
          : 1,
    );
    add(lerp(point(child === 'crease' && sharpKeys.length !== 2 ? 'smooth' : child), point(parent), w));
  }
  const edgeIndex = new Map<string, number>();
  for (const [key, e] of edges) {
    const ends = [p(e.a), p(e.b)];
    const mid = mean(ends);
    const s = sharpness(key);
    const smoothEdge = e.faces.length === 2 ? mean([...ends, facePoint[e.faces[0]!]!, facePoint[e.faces[1]!]!]) : mid;
    edgeIndex.set(key, add(s >= 1 ? mid : s > 0 ? lerp(smoothEdge, mid, s) : smoothEdge));
  }
  const faceIndex = facePoint.map((fp) => add(fp));

  const faces: number[][] = [];
  const uvs: number[][] = [];
  const materials: number[] = [];
  let corner = 0;
  m.faces.forEach((f, fi) => {
    const fuv = m.uvs?.slice(corner, corner + f.length);
    const center = fuv ? mean(fuv.map((u) => [u[0]!, u[1]!, 0])) : null;
    for (let k = 0; k < f.length; k++) {
      const prev = (k + f.length - 1) % f.length,
        next = (k + 1) % f.length;
      faces.push([
        edgeIndex.get(edgeKey(f[prev]!, f[k]!))!,
        f[k]!,
        edgeIndex.get(edgeKey(f[k]!, f[next]!))!,
        faceIndex[fi]!,
      ]);
      materials.push(m.materials[fi] ?? 0);
      if (fuv && center) {
        const u = fuv[k]!,
          un = fuv[next]!,
          up = fuv[prev]!;
        uvs.push(
          [(u[0]! + up[0]!) / 2, (u[1]! + up[1]!) / 2],
          u,
          [(u[0]! + un[0]!) / 2, (u[1]! + un[1]!) / 2],
          [center[0]!, center[1]!],
        );
      }
    }
    corner += f.length;
  });
  // Child creases: each half of a sharp edge is one level less sharp, and so are corners.
  const childEdges = new Map<string, number>();
  for (const [key, e] of edges) {
    const s = (m.edgeSharpness?.get(key) ?? 0) - 1;
    if (s <= 0) continue;
    const mid = edgeIndex.get(key)!;
    childEdges.set(edgeKey(e.a, mid), s);
    childEdges.set(edgeKey(mid, e.b), s);
  }
  const childVertices = m.vertexSharpness
    ? Array.from({ length: out.length / 3 }, (_, i) => Math.max(0, (m.vertexSharpness![i] ?? 0) - 1))
    : undefined;
  return {
    positions: out,
    faces,
    ...(m.uvs ? { uvs } : {}),
    materials,
    ...(childEdges.size ? { edgeSharpness: childEdges } : {}),
    ...(childVertices?.some((x) => x > 0) ? { vertexSharpness: childVertices } : {}),
  };
}

export function subdivide(m: PolygonMesh, s: SubdivisionSettings, limits: Limits = DEFAULT_LIMITS): PolygonMesh {
  // Each level makes one quad per face corner: the count is known before the level is built.
  let mesh = m;
  for (let i = 0; i < s.levels; i++) {
    let corners = 0;
    for (const f of mesh.faces) corners += f.length;
    within(limits, 'subdivisionFaces', corners, `level ${i + 1} of a subdivision surface`);
    mesh = subdivideOnce(mesh, s.sharpCorners);
  }
  return mesh;
}

/** Triangles (quads split in two) with smooth vertex normals, as flat per-corner arrays. */
/**
 * Triangles with smooth vertex normals, as flat per-corner arrays; polygons are fanned from
 * their first corner. `quadFrom` 1 fans the quads from their second corner instead: a
 * subdivided quad [edge, vertex, edge, face] then splits along its vertex–face diagonal,
 * as Blender draws it, where Maya splits it edge to edge.
 */
export function triangulate(
  m: PolygonMesh,
  quadFrom: 0 | 1 = 0,
): { position: Float32Array; normal: Float32Array; uv?: Float32Array; materials: number[] } {
  const vcount = m.positions.length / 3;
  const normals = new Float64Array(vcount * 3);
  const P = m.positions;
  for (const f of m.faces) {
    // Newell's normal, area-weighted, for any polygon.
    let nx = 0,
      ny = 0,
      nz = 0;
    for (let k = 0; k < f.length; k++) {
      const a = f[k]! * 3,
        b = f[(k + 1) % f.length]! * 3;
      nx += (P[a + 1]! - P[b + 1]!) * (P[a + 2]! + P[b + 2]!);
      ny += (P[a + 2]! - P[b + 2]!) * (P[a]! + P[b]!);
      nz += (P[a]! - P[b]!) * (P[a + 1]! + P[b + 1]!);
    }
    for (const v of f) {
      normals[v * 3]! += nx;
      normals[v * 3 + 1]! += ny;
      normals[v * 3 + 2]! += nz;
    }
  }
  const pos: number[] = [],
    nrm: number[] = [],
    uv: number[] = [],
    materials: number[] = [];
  let corner = 0;
  m.faces.forEach((f, fi) => {
    const first = f.length === 4 ? quadFrom : 0;
    for (let k = 1; k + 1 < f.length; k++) {
      for (const c of [first, (first + k) % f.length, (first + k + 1) % f.length]) {
        const v = f[c]!;
        pos.push(P[v * 3]!, P[v * 3 + 1]!, P[v * 3 + 2]!);
        const len = Math.hypot(normals[v * 3]!, normals[v * 3 + 1]!, normals[v * 3 + 2]!) || 1;
        nrm.push(normals[v * 3]! / len, normals[v * 3 + 1]! / len, normals[v * 3 + 2]! / len);
        const u = m.uvs?.[corner + c];
        if (u) uv.push(u[0]!, u[1]!);
      }
      materials.push(m.materials[fi] ?? 0);
    }
    corner += f.length;
  });
  return {
    position: Float32Array.from(pos),
    normal: Float32Array.from(nrm),
    ...(m.uvs ? { uv: Float32Array.from(uv) } : {}),
    materials,
  };
}

// FBXLoader's geometry as valo's: welded, indexed meshes with a submesh per material group
// and their morph targets; identical geometries found so they share one; subdivision
// surfaces and NURBS surfaces, which FBXLoader draws as their cages or not at all.
import type { BufferAttribute, BufferGeometry, InterleavedBufferAttribute, Mesh as ThreeMesh } from 'three';
import { mat3, mat4, vec3 } from 'gl-matrix';
import { morphNormals } from '../scene/deform.js';
import { Geometry } from '../scene/geometry.js';
import { Material } from '../scene/material.js';
import { Mesh, type MorphTarget } from '../scene/mesh.js';
import type { ConvertContext } from './convert-context.js';
import { tessellateNurbsSurface } from './nurbs.js';
import { readPolygonMesh, subdivide, subdivisionSettings, triangulate } from './subdivide.js';
import { geometricMatrix } from './transform.js';
import { weld, type WeldAttribute } from './weld.js';

/** Subdivision surfaces: the smooth surface the file asks for, in place of FBXLoader's cage, made once per geometry. */
export class SubdivisionSurfaces {
  private smooth = new Map<string, BufferGeometry | null>();

  constructor(private readonly ctx: ConvertContext) {}

  geometry(o: ThreeMesh): BufferGeometry | null {
    const ctx = this.ctx;
    const smooth = this.smooth;
    const info = ctx.models?.get(String((o as ThreeMesh & { ID?: number }).ID));
    const node = info?.geometry !== undefined ? ctx.geometryNode?.(info.geometry) : undefined;
    const kind = o as ThreeMesh & { isSkinnedMesh?: boolean };
    if (!info?.geometry || !node || kind.isSkinnedMesh || o.geometry.morphAttributes.position?.length) return null;
    if (smooth.has(info.geometry)) return smooth.get(info.geometry)!;
    let out: BufferGeometry | null = null;
    const settings = subdivisionSettings(node);
    const cage = settings ? readPolygonMesh(node) : null;
    if (settings && cage) {
      // Split the surface's quads as the authoring tool draws them.
      const t = triangulate(subdivide(cage, settings, ctx.limits), /blender/i.test(ctx.exporter ?? '') ? 1 : 0);
      // The geometric transform FBXLoader baked into its own geometry.
      const baked = info.bakedBy !== undefined ? ctx.models?.get(info.bakedBy) : undefined;
      const gm = geometricMatrix(baked?.geometric ?? null, baked?.loaderOrder);
      const nm = mat3.normalFromMat4(mat3.create(), gm) ?? mat3.create();
      const v = vec3.create();
      for (let i = 0; i < t.position.length; i += 3) {
        vec3.transformMat4(v, [t.position[i]!, t.position[i + 1]!, t.position[i + 2]!], gm);
        t.position.set(v, i);
        vec3.normalize(v, vec3.transformMat3(v, [t.normal[i]!, t.normal[i + 1]!, t.normal[i + 2]!], nm));
        t.normal.set(v, i);
      }
      const groups: { start: number; count: number; materialIndex: number }[] = [];
      t.materials.forEach((m, tri) => {
        const last = groups[groups.length - 1];
        if (last && last.materialIndex === m) last.count += 3;
        else groups.push({ start: tri * 3, count: 3, materialIndex: m });
      });
      const attribute = (array: Float32Array, itemSize: number) => ({
        array,
        itemSize,
        count: array.length / itemSize,
      });
      out = {
        attributes: {
          position: attribute(t.position, 3),
          normal: attribute(t.normal, 3),
          ...(t.uv ? { uv: attribute(t.uv, 2) } : {}),
        },
        groups,
        index: null,
        morphAttributes: {},
        morphTargetsRelative: false,
      } as unknown as BufferGeometry;
      ctx.diagnostics.info(
        'FBX_SUBDIVISION',
        ctx.file,
        `subdivision surface: ${settings.levels} Catmull-Clark level(s), ${t.position.length / 9} triangles.`,
        o.name,
      );
    }
    smooth.set(info.geometry, out);
    return out;
  }
}

/** A NURBS surface, which FBXLoader leaves out, tessellated as the file's Step says; null where it has none. */
export function nurbsMesh(ctx: ConvertContext, geometryId: string, name: string, offset: mat4): Mesh | null {
  const gnode = ctx.geometryNode?.(geometryId);
  const cage = gnode ? tessellateNurbsSurface(gnode, ctx.limits) : null;
  if (!cage) return null;
  const t = triangulate(cage);
  // The model's geometric transform moves its surface, as it would a mesh.
  const nm = mat3.normalFromMat4(mat3.create(), offset) ?? mat3.create();
  const v = vec3.create();
  for (let i = 0; i < t.position.length; i += 3) {
    t.position.set(vec3.transformMat4(v, [t.position[i]!, t.position[i + 1]!, t.position[i + 2]!], offset), i);
    t.normal.set(vec3.normalize(v, vec3.transformMat3(v, [t.normal[i]!, t.normal[i + 1]!, t.normal[i + 2]!], nm)), i);
  }
  const mesh = new Mesh(
    Geometry.fromAttributes({ position: t.position, normal: t.normal }),
    [new Material({ name: 'default' })],
    undefined,
    name || 'nurbs',
  );
  ctx.diagnostics.info(
    'FBX_NURBS',
    ctx.file,
    `NURBS surface tessellated to ${t.position.length / 9} triangles (FBXLoader reads NURBS curves only); it gets a default material.`,
    name,
  );
  return mesh;
}

/** Finds an earlier BufferGeometry with exactly the same attributes, groups and morph targets. */
export class IdenticalGeometries {
  private bySignature = new Map<string, BufferGeometry[]>();

  find(g: BufferGeometry): BufferGeometry | undefined {
    const arrays = IdenticalGeometries.arrays(g);
    if (!arrays) return undefined;
    // Only geometries of the same shape are compared byte for byte.
    const signature = JSON.stringify([
      arrays.map((a) => [a.name, a.itemSize, a.bytes.length]),
      g.groups,
      g.morphTargetsRelative,
    ]);
    const list = this.bySignature.get(signature);
    const twin = list?.find((other) =>
      IdenticalGeometries.arrays(other)!.every((a, i) => equalBytes(a.bytes, arrays[i]!.bytes)),
    );
    if (!twin) {
      if (list) list.push(g);
      else this.bySignature.set(signature, [g]);
    }
    return twin;
  }

  /** Every attribute's bytes, in name order; null for anything not plainly comparable. */
  private static arrays(g: BufferGeometry): { name: string; itemSize: number; bytes: Uint8Array }[] | null {
    if (g.index) return null;
    const out: { name: string; itemSize: number; bytes: Uint8Array }[] = [];
    const add = (name: string, a: BufferAttribute | InterleavedBufferAttribute) => {
      const array = (a as BufferAttribute).array as ArrayLike<number> & ArrayBufferView;
      if ((a as InterleavedBufferAttribute).isInterleavedBufferAttribute || !ArrayBuffer.isView(array)) return false;
      out.push({ name, itemSize: a.itemSize, bytes: new Uint8Array(array.buffer, array.byteOffset, array.byteLength) });
      return true;
    };
    for (const name of Object.keys(g.attributes).sort()) if (!add(name, g.attributes[name]!)) return null;
    for (const [name, list] of Object.entries(g.morphAttributes).sort(([a], [b]) => (a < b ? -1 : 1))) {
      for (const [i, m] of (list ?? []).entries()) if (!add(`morph:${name}:${i}:${m.name}`, m)) return null;
    }
    return out;
  }
}

function equalBytes(a: Uint8Array, b: Uint8Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

function attr(
  a: BufferAttribute | InterleavedBufferAttribute | undefined,
): { data: Float32Array | Uint16Array; size: number } | null {
  if (!a) return null;
  const n = a.count;
  const size = a.itemSize;
  // FBXLoader writes plain Float32/Uint16 attributes; copy out anything else.
  const src = (a as BufferAttribute).array;
  if (
    (src instanceof Float32Array || src instanceof Uint16Array) &&
    !(a as InterleavedBufferAttribute).isInterleavedBufferAttribute &&
    src.length === n * size
  ) {
    return { data: src, size };
  }
  const out = new Float32Array(n * size);
  for (let i = 0; i < n; i++) for (let c = 0; c < size; c++) out[i * size + c] = a.getComponent(i, c);
  return { data: out, size };
}

/** Index ranges per material group; -1 for triangles FBXLoader put in no group. */
type GroupRange = { start: number; count: number; materialIndex: number };

export function convertGeometry(
  g: BufferGeometry,
  name: string,
  ctx: ConvertContext,
): { geometry: Geometry; morph?: MorphTarget[]; ranges: GroupRange[] } | null {
  const d = ctx.diagnostics;
  const pos = attr(g.attributes.position);
  if (!pos || pos.data.length === 0) {
    d.warn('FBX_EMPTY_MESH', ctx.file, 'mesh has no vertices; skipped.', name);
    return null;
  }
  // FBXLoader gives unindexed triangles; expand if an index ever appears.
  const index = g.index ? Array.from(g.index.array) : null;
  const expand = <T extends Float32Array | Uint16Array>(data: T, size: number): T => {
    if (!index) return data;
    const out = new (data.constructor as { new (n: number): T })(index.length * size);
    index.forEach((v, i) => out.set(data.subarray(v * size, v * size + size), i * size));
    return out;
  };
  let position = expand(pos.data as Float32Array, 3);
  let count = position.length / 3;
  count -= count % 3;
  position = position.subarray(0, count * 3);

  // Triangles with a non-finite corner cannot be drawn or bounded; drop them.
  let bad = 0;
  let degenerate = 0;
  const keep = new Uint8Array(count / 3).fill(1);
  // Plain arithmetic over the array: a subarray and vectors per triangle cost more than the
  // test on large meshes.
  for (let t = 0, o = 0; t < count / 3; t++, o += 9) {
    let finite = true;
    for (let k = o; k < o + 9; k++) if (!Number.isFinite(position[k]!)) finite = false;
    if (!finite) {
      keep[t] = 0;
      bad++;
      continue;
    }
    // In float32, as the vectors were: "zero area" means what it did.
    const f = Math.fround;
    const ax = position[o]!,
      ay = position[o + 1]!,
      az = position[o + 2]!;
    const ux = f(position[o + 3]! - ax),
      uy = f(position[o + 4]! - ay),
      uz = f(position[o + 5]! - az);
    const vx = f(position[o + 6]! - ax),
      vy = f(position[o + 7]! - ay),
      vz = f(position[o + 8]! - az);
    if (f(uy * vz - uz * vy) === 0 && f(uz * vx - ux * vz) === 0 && f(ux * vy - uy * vx) === 0) degenerate++;
  }
  if (bad) d.warn('FBX_NONFINITE', ctx.file, `${bad} triangle(s) with non-finite positions were dropped.`, name);
  if (degenerate) d.info('FBX_DEGENERATE', ctx.file, `${degenerate} triangle(s) have zero area.`, name);

  const attributes: WeldAttribute[] = [];
  const push = (
    wname: string,
    a: { data: Float32Array | Uint16Array; size: number } | null,
    type: 'float' | 'ushort' = 'float',
    integer = false,
  ) => {
    if (!a) return;
    const data = expand(a.data, a.size).subarray(0, count * a.size);
    attributes.push({ name: wname, size: a.size as 1 | 2 | 3 | 4, data, type, ...(integer ? { integer: true } : {}) });
  };
  push('aPosition', { data: position, size: 3 });
  const normal = attr(g.attributes.normal);
  if (normal) push('aNormal', normal);
  else {
    d.warn('FBX_NORMALS_COMPUTED', ctx.file, 'mesh has no normals; computed flat normals from the faces.', name);
    push('aNormal', { data: flatNormals(position), size: 3 });
  }
  const uvNames = Object.keys(g.attributes)
    .filter((k) => /^uv\d*$/.test(k))
    .sort();
  uvNames.forEach((k, i) => push(i === 0 ? 'aUv' : `aUv${i + 1}`, attr(g.attributes[k])));
  const color = attr(g.attributes.color);
  if (color)
    push('aColor', color.size === 4 ? color : { data: withAlpha(color.data as Float32Array, color.size), size: 4 });
  const skinIndex = attr(g.attributes.skinIndex);
  if (skinIndex)
    push(
      'aSkinIndex',
      skinIndex.data instanceof Uint16Array ? skinIndex : { data: Uint16Array.from(skinIndex.data), size: 4 },
      'ushort',
      true,
    );
  push('aSkinWeight', attr(g.attributes.skinWeight));
  const morphs = (g.morphAttributes.position ?? []).map((m, i) => ({ name: m.name || `morph${i}`, data: attr(m) }));
  for (const [i, m] of morphs.entries()) {
    if (m.data)
      attributes.push({
        name: `morph${i}`,
        size: 3,
        data: expand(m.data.data, 3).subarray(0, count * 3),
        type: 'float',
        keyOnly: true,
      });
  }
  // Blend shapes at the weights the file stores (DeformPercent): the mesh as its author left
  // it. FBXLoader reads the weights but leaves them to animation.
  const weights = morphs.map((m) => (ctx.morphWeights?.get(m.name) ?? 0) / 100);
  const posAttr = attributes.find((a) => a.name === 'aPosition');
  if (posAttr && g.morphTargetsRelative && weights.some((x) => x !== 0)) {
    const out = Float32Array.from(posAttr.data);
    morphs.forEach((m, i) => {
      const delta = attributes.find((a) => a.name === `morph${i}`)?.data;
      const wgt = weights[i]!;
      if (delta && wgt) for (let k = 0; k < out.length; k++) out[k]! += wgt * delta[k]!;
    });
    posAttr.data = out;
    d.info(
      'FBX_BLEND_SHAPES',
      ctx.file,
      `blend shapes applied at their stored weights: ${morphs.map((m, i) => `${m.name} ${Math.round(weights[i]! * 100)}%`).join(', ')}.`,
      name,
    );
  }

  // Each triangle's material group, then one pass that drops the bad triangles and orders
  // the rest by material (stable), so every material is one contiguous range: one draw per
  // material instead of one per group (Head_69: 266 groups, 44 materials).
  const tris = count / 3;
  const groupOf = new Int32Array(tris).fill(g.groups.length ? -1 : 0);
  for (const grp of g.groups) {
    groupOf.fill(
      grp.materialIndex ?? 0,
      Math.max(0, Math.floor(grp.start / 3)),
      Math.min(tris, Math.floor((grp.start + grp.count) / 3)),
    );
  }
  // One material over every triangle with none dropped (most meshes): already in order.
  const uniform =
    bad === 0 && (g.groups.length === 0 || (g.groups.length === 1 && groupOf[0] !== -1 && groupOf[tris - 1] !== -1));
  const order = uniform ? null : materialOrder(groupOf, keep);
  if (order && (order.length !== tris || order.some((t, o) => t !== o))) {
    // Groups are contiguous in FBXLoader's output, so the order is a few long runs of
    // consecutive triangles: each run is one block copy.
    const runs: number[] = [];
    for (let o = 0; o < order.length; ) {
      let e = o + 1;
      while (e < order.length && order[e] === order[e - 1]! + 1) e++;
      runs.push(o, order[o]!, e - o);
      o = e;
    }
    for (const at of attributes) {
      const size = at.size * 3;
      const out = new (at.data.constructor as { new (n: number): Float32Array | Uint16Array })(order.length * size);
      const src = at.data;
      for (let r = 0; r < runs.length; r += 3)
        out.set(src.subarray(runs[r + 1]! * size, (runs[r + 1]! + runs[r + 2]!) * size), runs[r]! * size);
      at.data = out;
    }
  }
  const ranges: { start: number; count: number; materialIndex: number }[] = [];
  if (!order) {
    if (tris) ranges.push({ start: 0, count, materialIndex: groupOf[0]! });
  } else {
    count = order.length * 3;
    for (let o = 0; o < order.length; ) {
      const m = groupOf[order[o]!]!;
      let e = o;
      while (e < order.length && groupOf[order[e]!] === m) e++;
      ranges.push({ start: o * 3, count: (e - o) * 3, materialIndex: m });
      o = e;
    }
  }
  if (count === 0) {
    d.warn('FBX_EMPTY_MESH', ctx.file, 'mesh has no drawable triangles; skipped.', name);
    return null;
  }
  const w = weld(count, attributes);
  const geometry = new Geometry({ vertices: w.vertices, layout: w.layout, indices: w.indices });
  const morph: MorphTarget[] = morphs.flatMap((m, i) => {
    const src = attributes.find((at) => at.name === `morph${i}`);
    if (!src) return [];
    const out = new Float32Array(w.vertexCount * 3);
    for (let v = 0; v < w.vertexCount; v++) out.set(src.data.subarray(w.source[v]! * 3, w.source[v]! * 3 + 3), v * 3);
    const target: MorphTarget = { name: m.name, position: out, relative: g.morphTargetsRelative, weight: weights[i]! };
    if (target.relative && geometry.hasAttribute('aNormal')) target.normal = morphNormals(geometry, target);
    return [target];
  });
  return { geometry, morph, ranges };
}

/** The kept triangles ordered by material, stably (a counting sort: meshes run to millions of triangles). */
function materialOrder(groupOf: Int32Array, keep: ArrayLike<boolean | number>): Int32Array {
  const values = [...new Set(groupOf)].sort((a, b) => a - b);
  const slot = new Map(values.map((v, i) => [v, i]));
  const counts = new Int32Array(values.length + 1);
  for (let t = 0; t < groupOf.length; t++) if (keep[t]) counts[slot.get(groupOf[t]!)! + 1]!++;
  for (let i = 1; i < counts.length; i++) counts[i]! += counts[i - 1]!;
  const order = new Int32Array(counts[values.length]!);
  for (let t = 0; t < groupOf.length; t++) if (keep[t]) order[counts[slot.get(groupOf[t]!)!]!++] = t;
  return order;
}

function flatNormals(p: Float32Array): Float32Array {
  const out = new Float32Array(p.length);
  const a = vec3.create(),
    b = vec3.create(),
    c = vec3.create(),
    n = vec3.create();
  for (let t = 0; t + 8 < p.length; t += 9) {
    vec3.set(a, p[t]!, p[t + 1]!, p[t + 2]!);
    vec3.set(b, p[t + 3]!, p[t + 4]!, p[t + 5]!);
    vec3.set(c, p[t + 6]!, p[t + 7]!, p[t + 8]!);
    vec3.normalize(n, vec3.cross(n, vec3.subtract(b, b, a), vec3.subtract(c, c, a)));
    for (let k = 0; k < 3; k++) out.set(n, t + k * 3);
  }
  return out;
}

function withAlpha(rgbData: Float32Array, size: number): Float32Array {
  const n = rgbData.length / size;
  const out = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < Math.min(size, 3); c++) out[i * 4 + c] = rgbData[i * size + c]!;
    out[i * 4 + 3] = 1;
  }
  return out;
}

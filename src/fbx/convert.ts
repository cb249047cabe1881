// FBXLoader's output as a valo scene: the same hierarchy, with valo's own local matrices
// (transform.ts), each mesh's geometry and materials, lights and cameras (convert-geometry.ts,
// convert-materials.ts, convert-lights.ts), and skinned meshes in the pose the file stores.
import type { BufferGeometry, Mesh as ThreeMesh, Object3D, SkinnedMesh } from 'three';
import { mat4 } from 'gl-matrix';
import { srgbToLinear } from '../image/mipmaps.js';
import type { Geometry } from '../scene/geometry.js';
import { Material } from '../scene/material.js';
import { Mesh, type Submesh } from '../scene/mesh.js';
import { Node } from '../scene/node.js';
import { deformMesh, makeDeformable } from '../scene/deform.js';
import { RIG_VECTORS, plainState, type RigState, type TransformRig } from '../scene/transform-rig.js';
import type { ClipTargets } from './clips.js';
import type { ConvertContext, TextureRequest } from './convert-context.js';
import { IdenticalGeometries, SubdivisionSurfaces, convertGeometry, nurbsMesh } from './convert-geometry.js';
import { convertCamera, convertLight } from './convert-lights.js';
import { MaterialConverter } from './convert-materials.js';
import type { GeometryInfo } from './preflight.js';
import {
  effectiveTransform,
  composeRig,
  rootState,
  finiteTransform,
  geometricMatrix,
  type FBXTransformData,
} from './transform.js';

export type { ConvertContext, TextureRequest } from './convert-context.js';

export interface Converted {
  root: Node;
  textures: TextureRequest[];
  stats: { meshes: number; triangles: number; vertices: number };
  /** What animation clips can drive (src/fbx/clips.ts). */
  targets: ClipTargets;
}

/**
 * Turns FBXLoader's output into valo's scene: the same hierarchy and local matrices (pivots,
 * pre/post-rotation and geometric transforms already applied by FBXLoader), indexed welded
 * meshes with a submesh per material group, Phong materials, lights and cameras.
 */
export function convertObject3D(group: Object3D, ctx: ConvertContext): Converted {
  const geometries = new Map<BufferGeometry, ReturnType<typeof convertGeometry>>();
  // The preflight's geometry notes by the name FBXLoader gives the object (three's
  // sanitizeNodeName: spaces become _, and []./: go), the first of a name winning; looked
  // up once per mesh, so a scene of thousands of meshes does not scan them all each time.
  const geometryInfo = new Map<string, GeometryInfo>();
  for (const i of ctx.geometries) {
    const name = i.name.replace(/\s/g, '_').replace(/[[\]./:]/g, '');
    if (!geometryInfo.has(name)) geometryInfo.set(name, i);
  }
  const nodes = new Map<Object3D, Node>();
  const textures: TextureRequest[] = [];
  const stats = { meshes: 0, triangles: 0, vertices: 0 };
  const skinned: [SkinnedMesh, Mesh, Node][] = [];
  const alike = new IdenticalGeometries();
  const materials = new MaterialConverter(ctx, textures);
  const surfaces = new SubdivisionSurfaces(ctx);
  let shared = 0;
  const targets: ClipTargets = { rigs: new Map(), meshes: new Map(), lights: new Map(), cameras: new Map() };

  const convertMesh = (o: ThreeMesh): Mesh | null => {
    const g = surfaces.geometry(o) ?? o.geometry;
    let entry = geometries.get(g);
    if (entry === undefined) {
      // Copies of one object exported as separate geometries share one valo geometry, so
      // one vertex buffer: no second weld, upload or transfer.
      const twin = alike.find(g);
      if (twin) shared++;
      entry = twin ? geometries.get(twin)! : convertGeometry(g, o.name, ctx);
      geometries.set(g, entry);
    }
    if (!entry) return null;
    const list = Array.isArray(o.material) ? o.material : [o.material];
    const mats = list.map((x) => materials.convert(x));
    const count = entry.geometry.indices.length;
    // Never drop triangles, and colour them as FBXLoader does: a model with one material (or
    // none, then FBXLoader's grey default) draws every polygon with it, whatever its index;
    // with more, a group without a material gets a new MeshPhongMaterial.
    const single = !Array.isArray(o.material);
    let fallback = -1;
    const def = () => (fallback < 0 ? (fallback = mats.push(threeDefaultMaterial()) - 1) : fallback);
    const submeshes: Submesh[] = entry.ranges.map((r) =>
      single ? { ...r, materialIndex: 0 } : mats[r.materialIndex] ? r : { ...r, materialIndex: def() },
    );
    const mesh = new Mesh(entry.geometry, mats, submeshes, o.name || 'mesh');
    if (entry.morph?.length) mesh.morphTargets = entry.morph;
    stats.meshes++;
    stats.triangles += count / 3;
    stats.vertices += entry.geometry.vertexCount;
    const info = geometryInfo.get(o.name);
    const modes = info
      ? `; normals ${info.normals ?? 'none'}, UVs ${info.uvs.join(' + ') || 'none'}${info.colors ? `, colours ${info.colors}` : ''}`
      : '';
    ctx.diagnostics.info(
      'FBX_MESH',
      ctx.file,
      `${g.attributes.position!.count} corners welded to ${entry.geometry.vertexCount} vertices, ${count / 3} triangles, ${submeshes.length} submesh(es), ${mats.length} material(s)${modes}`,
      mesh.name,
    );
    if (
      info &&
      info.modelMaterials !== null &&
      (info.maxMaterialIndex >= Math.max(info.modelMaterials, 1) || info.minMaterialIndex < 0)
    ) {
      ctx.diagnostics.warn(
        'FBX_MATERIAL_INDEX',
        ctx.file,
        `polygons use material index ${info.minMaterialIndex < 0 ? info.minMaterialIndex : info.maxMaterialIndex} but the model has ${info.modelMaterials} material(s); ${single ? "those polygons are drawn with the model's one material, as FBXLoader draws them" : "those polygons get FBXLoader's default material"}.`,
        mesh.name,
      );
    }
    return mesh;
  };

  const visit = (o: Object3D, parent: RigState): Node => {
    o.updateMatrix();
    const node = new Node({ name: o.name });
    const id = (o as Object3D & { ID?: number }).ID;
    const raw = (o.userData as { transformData?: FBXTransformData }).transformData;
    const info = id === undefined ? undefined : ctx.models?.get(String(id));
    const finite = raw && finiteTransform(raw);
    if (finite?.dropped.length) {
      ctx.diagnostics.warn(
        'FBX_NONFINITE',
        ctx.file,
        `non-finite ${finite.dropped.join(', ')} in the transform; the default was used.`,
        o.name,
      );
    }
    const td = finite && rigOf(effectiveTransform(finite.transform, info?.flags), info?.inheritType);
    // Cameras and lights keep FBXLoader's matrices, which turn them to look along three.js's
    // axes. Bones take their own, like any model: FBXLoader resets bones outside a cluster to
    // the bind pose, and skins are posed from the transforms the file stores.
    const special = o as Object3D & { isCamera?: boolean; isLight?: boolean };
    const rigged = td && !special.isCamera && !special.isLight ? composeRig(td, parent) : null;
    const local = rigged?.local ?? mat4.clone(o.matrix.elements as unknown as mat4);
    if (rigged && !mat4.equals(local, o.matrix.elements as unknown as mat4)) placed.push(o.name);
    node.matrix = local;
    const state = rigged?.state ?? plainState(local, parent);
    if (rigged) {
      node.rig = td!;
      if (id !== undefined) targets.rigs.set(String(id), { node, rig: td! });
    }
    node.visible = o.visible;
    if (info) {
      node.castShadow = info.castsShadows;
      node.receiveShadow = info.receivesShadows;
    }
    nodes.set(o, node);
    const kind = o as Object3D & {
      isMesh?: boolean;
      isSkinnedMesh?: boolean;
      isLine?: boolean;
      isPoints?: boolean;
      isCamera?: boolean;
      isLight?: boolean;
    };
    if (kind.isMesh) {
      const mesh = convertMesh(o as ThreeMesh);
      // FBXLoader bakes one model's geometric transform into a shared geometry; a model with
      // another one draws it through a child node that swaps the baked offset for its own.
      const baked = info?.bakedBy !== undefined ? ctx.models?.get(info.bakedBy) : undefined;
      const fix =
        info &&
        baked &&
        mat4.multiply(
          mat4.create(),
          geometricMatrix(info.geometric),
          mat4.invert(mat4.create(), geometricMatrix(baked.geometric, baked.loaderOrder)) ?? mat4.create(),
        );
      // A mesh that bones or animated blend shapes move draws its own copy of the geometry.
      const moving =
        mesh && (kind.isSkinnedMesh || (ctx.animatedMorphs && mesh.morphTargets?.length)) ? makeDeformable(mesh) : mesh;
      if (moving && id !== undefined) targets.meshes.set(String(id), moving);
      if (moving && fix && !mat4.equals(fix, mat4.create())) {
        placed.push(o.name);
        const offset = new Node({ name: `${o.name} (geometric transform)` });
        offset.matrix = fix;
        offset.mesh = moving;
        // The model's shadow switches are its mesh's.
        offset.castShadow = node.castShadow;
        offset.receiveShadow = node.receiveShadow;
        node.add(offset);
        if (kind.isSkinnedMesh) skinned.push([o as SkinnedMesh, moving, offset]);
      } else if (moving) {
        node.mesh = moving;
        if (kind.isSkinnedMesh) skinned.push([o as SkinnedMesh, moving, node]);
      }
    } else if (kind.isLine || kind.isPoints) {
      ctx.diagnostics.info(
        'FBX_UNSUPPORTED_PRIMITIVE',
        ctx.file,
        `${kind.isLine ? 'curves' : 'points'} are kept as a node but not drawn.`,
        o.name,
      );
    } else if (kind.isCamera) {
      node.camera = convertCamera(o);
      if (id !== undefined) targets.cameras.set(String(id), node.camera);
    } else if (kind.isLight) {
      const l = convertLight(o);
      if (l) node.light = l;
      if (l && id !== undefined) targets.lights.set(String(id), l);
    } else if (info?.geometry !== undefined) {
      const nurbs = nurbsMesh(ctx, info.geometry, o.name, geometricMatrix(info.geometric));
      if (nurbs) {
        node.mesh = nurbs;
        stats.meshes++;
        stats.triangles += nurbs.geometry.triangleCount;
        stats.vertices += nurbs.geometry.vertexCount;
      }
    }
    for (const c of o.children) node.add(visit(c, state));
    return node;
  };

  // Nodes valo places as the FBX SDK does where FBXLoader places them otherwise: a user
  // comparing with three.js learns why the two pictures differ there.
  const placed: string[] = [];
  const root = visit(group, rootState());
  if (placed.length)
    ctx.diagnostics.info(
      'FBX_TRANSFORM_FIXED',
      ctx.file,
      `${placed.length} node(s) placed as the FBX SDK places them (rotation order, pivots, inheritance, geometric transforms), where three.js's FBXLoader places them otherwise: ${placed.slice(0, 5).join(', ')}${placed.length > 5 ? ', …' : ''}.`,
    );
  if (skinned.length) root.updateWorldMatrix();
  for (const [three, mesh, holder] of skinned) {
    const bones = three.skeleton?.bones ?? [];
    const geometry = ctx.models?.get(String((three as SkinnedMesh & { ID?: number }).ID))?.geometry;
    const deformer = geometry === undefined ? undefined : ctx.skins?.get(geometry);
    if (!deformer) continue;
    // A bone FBXLoader made outside the converted tree stands in as the mesh's own node, so
    // indices keep their meaning.
    const own = nodes.get(three)!;
    const bindTransforms = new Float32Array(bones.length * 16);
    bones.forEach((_, i) => {
      const t = deformer.clusters[i]?.transform;
      if (t) bindTransforms.set(t, i * 16);
      else mat4.identity(bindTransforms.subarray(i * 16, i * 16 + 16) as unknown as mat4);
    });
    mesh.skin = { bones: bones.map((b) => nodes.get(b) ?? own), bindTransforms, method: deformer.method };
    deformMesh(mesh, holder.worldMatrix);
    const unweighted = unweightedVertices(mesh.base ?? mesh.geometry);
    ctx.diagnostics.info(
      'FBX_SKIN_POSE',
      ctx.file,
      `skinned mesh drawn in the pose the file stores (${deformer.clusters.length} bone(s), ${deformer.method} skinning)${unweighted ? `; ${unweighted} vertex(es) no cluster weights stay with the mesh, as the FBX SDK leaves them (three.js binds them to the first bone)` : ''}.`,
      mesh.name,
    );
  }
  if (shared)
    ctx.diagnostics.info(
      'FBX_SHARED_GEOMETRY',
      ctx.file,
      `${shared} mesh(es) have the same vertices, normals, UVs and materials as an earlier one and share its geometry.`,
    );
  return { root, textures, stats, targets };
}

/** The transform fields a rig keeps (FBXLoader's transformData carries three.js matrices too), with the inherit type valo read. */
function rigOf(t: FBXTransformData, inheritType: number | undefined): TransformRig {
  const out: TransformRig = {};
  // A damaged property line can leave FBXLoader a string or a number here: only vectors are kept.
  for (const k of RIG_VECTORS) {
    const v: unknown = t[k];
    if (Array.isArray(v) && v.length >= 3 && v.every((x) => typeof x === 'number')) out[k] = [...(v as number[])];
  }
  if (t.eulerOrder) out.eulerOrder = t.eulerOrder;
  const inherit = inheritType ?? t.inheritType;
  if (inherit !== undefined) out.inheritType = inherit;
  return out;
}

/** Vertices whose skin weights are all zero. */
function unweightedVertices(g: Geometry): number {
  const w = g.attribute('aSkinWeight');
  let n = 0;
  if (w) for (let i = 0; i < w.length; i += 4) if (!(w[i]! + w[i + 1]! + w[i + 2]! + w[i + 3]! > 0)) n++;
  return n;
}

/** three.js's `new MeshPhongMaterial()`: white, specular 0x111111, shininess 30. */
function threeDefaultMaterial(): Material {
  const ks = srgbToLinear(17 / 255);
  return new Material({ name: 'default', diffuse: [1, 1, 1], specular: [ks, ks, ks], shininess: 30 });
}

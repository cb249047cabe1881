// The frame's draw list: the submeshes in view (collect), repeated ones folded into one
// draw (group), ordered to change program, material and vertex array as rarely as possible
// (sort), and large meshes' hidden triangles left out on the CPU (cull).
import { mat3, vec3 } from 'gl-matrix';
import type { GPUProgram } from '../gl/program.js';
import type { DataTexture } from '../gl/data-texture.js';
import type { Framebuffer } from '../gl/framebuffer.js';
import type { VertexArray } from '../gl/vertex-array.js';
import { emptyBounds, transformBounds, unionBounds } from '../scene/bounds.js';
import type { Camera } from '../scene/camera.js';
import type { Geometry } from '../scene/geometry.js';
import type { Material } from '../scene/material.js';
import type { Mesh, Submesh } from '../scene/mesh.js';
import type { Node } from '../scene/node.js';
import type { Scene } from '../scene/scene.js';
import { FACING_MIN_TRIANGLES, type FacingCuller, type FacingRange } from './facing.js';
import { MAX_LIGHTS, type SceneLight } from './frame-uniforms.js';
import { boundsInFrustum, frustumFromMatrix } from './frustum.js';
import { INSTANCE_MIN } from './instancing.js';
import type { MergedBatches, MergedDraw, MergeView } from './merging.js';
import type { LightingMode } from './modes.js';
import type { LightCounts, ProgramVariants } from './programs.js';
import type { GpuGeometry, GpuResources } from './resources.js';
import type { ShadowPass, ShadowPlan } from './shadows.js';
import type { MorphDraw, Skinning, SkinningPath } from './skinning.js';

export interface DrawItem {
  node: Node;
  mesh: Mesh;
  /** What is drawn: the mesh's geometry, or for a deformed mesh this frame's (render/skinning.ts). */
  geometry: Geometry;
  /** A skinned mesh's bone matrices, where the vertex shader skins it. */
  bones?: DataTexture;
  /** A blend-shaped mesh's offsets and this frame's weights, where the vertex shader applies them. */
  morphs?: MorphDraw;
  submesh: Submesh;
  material: Material;
  gpu: GpuGeometry;
  program: GPUProgram;
  programId: number;
  depth: number;
  /** Its node's winding is not mirrored: GL keeps counter-clockwise triangles. */
  ccw: boolean;
  instances?: Node[];
  /** The instanced vertex array it was drawn with. */
  vao?: VertexArray;
  /** Its front-facing triangles for this view, where they were culled on the CPU. */
  facing?: FacingRange;
  /** Its instances go in one merged index buffer rather than an instanced draw; `merged` is that draw. */
  merge?: boolean;
  merged?: MergedDraw;
}

/** What instances of one draw share: geometry, index range, material and winding. */
export function instanceKey(d: DrawItem): string {
  return `${d.gpu.id}/${d.submesh.start}/${d.submesh.count}/${d.material.id}/${d.ccw ? 'ccw' : 'cw'}`;
}

/** Opaque draws, with each group of INSTANCE_MIN or more identical ones folded into one instanced draw. */
export function groupInstances(items: DrawItem[]): DrawItem[] {
  const groups = new Map<string, DrawItem[]>();
  const alone: DrawItem[] = [];
  for (const d of items) {
    // A skinned or morphed draw reads its own textures: never one instance of many.
    if (d.bones || d.morphs) {
      alone.push(d);
      continue;
    }
    const k = instanceKey(d);
    const list = groups.get(k);
    if (list) list.push(d);
    else groups.set(k, [d]);
  }
  const out: DrawItem[] = alone;
  for (const list of groups.values()) {
    if (list.length < INSTANCE_MIN) out.push(...list);
    else out.push({ ...list[0]!, instances: list.map((d) => d.node) });
  }
  return out;
}

export interface CollectOptions {
  frustumCulling: boolean;
  mode: LightingMode;
  wireframe: boolean;
  mergeInstances: boolean;
  resources: GpuResources;
  programs: ProgramVariants;
  /** Deformed meshes, and the path skinned ones take. */
  skinning: Skinning;
  skinningPath: SkinningPath;
  /** Programs made for this list, compiled but not yet checked. */
  fresh: GPUProgram[];
  /** Draw the shadows of a casting light, with a map of this many texels a side; null for none. */
  shadows: { size: number; plan: ShadowPass['plan'] } | null;
}

export interface DrawList {
  items: DrawItem[];
  transparent: DrawItem[];
  lights: SceneLight[];
  culled: number;
  /** The frame's shadow map, where a light casts onto something in view. */
  shadow: ShadowPlan | null;
  /** What the shadow pass draws: every casting submesh, in view or not, with its depth program. */
  casters: DrawItem[];
}

/** The frame's draw items, each with its program: meshes in view, submesh by submesh, repeated ones grouped. */
export function collectDraws(scene: Scene, camera: Camera, width: number, height: number, o: CollectOptions): DrawList {
  camera.aspect = width / Math.max(height, 1);
  camera.update();
  scene.updateWorldMatrix();

  const lights: SceneLight[] = [];
  let items: DrawItem[] = [];
  const transparent: DrawItem[] = [];
  const frustum = frustumFromMatrix(camera.viewProjection);
  let culled = 0;
  const shadows = o.shadows !== null;
  let casters: DrawItem[] = [];
  const casterBounds = emptyBounds();
  const receiverBounds = emptyBounds();
  const eye = vec3.create();
  // Scratch: this runs for every mesh every frame.
  const world = emptyBounds();
  scene.traverse((node) => {
    if (!node.visible) return false;
    if (node.light) lights.push({ light: node.light, node });
    const mesh = node.mesh;
    if (!mesh) return;
    // A shadow catcher shows nothing but shadows: without them it is neither uploaded nor counted.
    if (!shadows && mesh.materials.every((m) => m.shadowCatcher)) return;
    // The wireframe overlay and the user's stages draw what the CPU deformed.
    const deformed = mesh.base
      ? o.skinning.prepare(node, mesh, o.wireframe || o.programs.stages ? 'cpu' : o.skinningPath)
      : null;
    const geometry = deformed?.geometry ?? mesh.geometry;
    transformBounds(deformed?.bounds ?? geometry.bounds, node.worldMatrix, world);
    const ccw = !(mat3.determinant(node.normalMatrix) < 0);
    const placed = {
      node,
      mesh,
      geometry,
      ccw,
      ...(deformed?.bones ? { bones: deformed.bones } : {}),
      ...(deformed?.morphs ? { morphs: deformed.morphs } : {}),
    };
    // Uploaded once, and only for a mesh that is drawn, in view or into the shadow map.
    let uploaded: GpuGeometry | undefined;
    const gpuOf = () => (uploaded ??= o.resources.geometry(geometry));
    // Casters outside the view still cast into it.
    if (shadows && node.castShadow) {
      let casts = false;
      for (const submesh of mesh.submeshes) {
        const material = mesh.materials[submesh.materialIndex]!;
        if (material.shadowCatcher) continue;
        casters.push({ ...placed, submesh, material, gpu: gpuOf(), depth: 0 } as DrawItem);
        casts = true;
      }
      if (casts) unionBounds(casterBounds, world);
    }
    if (o.frustumCulling && !boundsInFrustum(frustum, world)) {
      culled += mesh.submeshes.length;
      return;
    }
    if (shadows && node.receiveShadow) unionBounds(receiverBounds, world);
    const gpu = gpuOf();
    vec3.transformMat4(eye, vec3.lerp(eye, world.min, world.max, 0.5), camera.viewMatrix);
    for (const submesh of mesh.submeshes) {
      const material = mesh.materials[submesh.materialIndex]!;
      // A shadow catcher shows nothing but shadows.
      if (material.shadowCatcher && !shadows) continue;
      const item = { ...placed, submesh, material, gpu, depth: eye[2]! };
      (material.transparent ? transparent : items).push(item as DrawItem);
    }
  });
  // The casting light becomes light 0 of its kind, before the programs count the lights.
  const shadow = o.shadows
    ? o.shadows.plan(lights, { receivers: receiverBounds, casters: casterBounds }, o.shadows.size)
    : null;
  if (!shadow) casters = [];
  // One program per light count: the shaders loop over exactly the lights there are.
  const counts: LightCounts = [0, 0, 0];
  for (const { light } of lights) {
    if (light.kind === 'ambient') continue;
    const k = light.kind === 'directional' ? 0 : light.kind === 'point' ? 1 : 2;
    counts[k] = Math.min(counts[k] + 1, MAX_LIGHTS);
  }
  // The wireframe overlay draws expanded, unindexed copies, and the user's stages whole
  // meshes: neither is instanced.
  const stages = o.programs.stages !== null;
  if (!o.wireframe && !stages) items = groupInstances(items);
  // The shadow pass draws repeated casters as instances too (it has no overlay, and no stages).
  casters = groupInstances(casters);
  const settings = {
    mode: o.mode,
    wireframe: o.wireframe,
    mergeInstances: o.mergeInstances,
    lights: counts,
    orthographic: camera.projection === 'orthographic',
  };
  const depthSettings = { ...settings, mergeInstances: false, depth: true };
  const assign = (item: DrawItem, how: Parameters<ProgramVariants['forDraw']>[1]) => {
    const d = {
      geometry: item.geometry,
      material: item.material,
      triangles: item.submesh.count / 3,
      instances: item.instances?.length ?? 0,
      skinned: (item.bones ? (item.mesh.skin?.method === 'dual-quaternion' ? 2 : 1) : 0) as 0 | 1 | 2,
      morphed: !!item.morphs,
    };
    const e = o.programs.forDraw(d, how, o.fresh);
    item.program = e.program;
    item.programId = e.id;
    if (e.instanced === 2) item.merge = true;
  };
  const receiving = { ...settings, shadows: shadow?.kind ?? 0 };
  for (const item of [...items, ...transparent]) assign(item, item.node.receiveShadow ? receiving : settings);
  for (const item of casters) assign(item, depthSettings);
  return { items, transparent, lights, culled, shadow, casters };
}

/** Opaque draws by program, material and vertex array; transparent ones back to front. */
export function sortDraws(list: DrawList): void {
  list.items.sort((a, b) => a.programId - b.programId || a.material.id - b.material.id || a.gpu.id - b.gpu.id);
  // View space looks down -Z: most negative is furthest.
  list.transparent.sort((a, b) => a.depth - b.depth);
}

export interface CullView {
  camera: Camera;
  width: number;
  height: number;
  /** Samples a pixel of the frame's target: 1, or more where it is antialiased. */
  samples: number;
}

/**
 * Each large single-sided mesh drawn plainly gets the triangles that can show in this
 * view (src/render/facing.ts); instanced copies share one index range, and merged copies
 * are culled as they are drawn, by the view returned here.
 */
export function cullOnCPU(
  items: readonly DrawItem[],
  v: CullView,
  facing: FacingCuller,
  merged: MergedBatches,
  enabled: boolean,
): Omit<MergeView, 'frontCCW'> | null {
  facing.beginFrame();
  merged.beginFrame();
  if (!enabled) return null;
  const { viewProjection } = v.camera;
  for (const item of items) {
    const g = item.geometry;
    // What the vertex shader deforms faces as only the GPU knows; a CPU-deformed mesh is
    // culled from its positions this frame.
    if (
      item.instances ||
      item.material.doubleSided ||
      item.bones ||
      item.morphs ||
      g.indices.length < FACING_MIN_TRIANGLES * 3
    )
      continue;
    const range = facing.range(
      item.node,
      g,
      item.gpu.vertices,
      item.mesh.submeshes,
      item.submesh,
      item.node.worldMatrix,
      viewProjection,
      v.width,
      v.height,
      item.ccw,
      v.samples,
    );
    if (range) item.facing = range;
  }
  return { viewProjection, width: v.width, height: v.height, samples: v.samples };
}

// How one draw item reaches the GPU. The material's state is applied in one place
// (setMaterial, as three.js's WebGLState.setMaterial does), then the item takes one of the
// draw paths: a table, one entry per way a submesh can be drawn.
import { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import type { GPUProgram, ProgramDraw } from '../gl/program.js';
import { ATTRIBUTE_LOCATIONS } from '../scene/geometry.js';
import type { Material } from '../scene/material.js';
import type { Node } from '../scene/node.js';
import { instanceKey, type DrawItem } from './draw-list.js';
import { FacingCuller } from './facing.js';
import { InstanceBatches } from './instancing.js';
import { MergedBatches, type MergedDraw, type MergeView } from './merging.js';
import { MAP_SLOTS } from './programs.js';
import type { GpuResources } from './resources.js';

/** What the draw paths draw with: the scene's GPU resources and the caches built on them. */
export interface DrawContext {
  ctx: GLContext;
  resources: GpuResources;
  /** Per-instance matrices for instanced draws (instancing.ts). */
  batches: InstanceBatches;
  /** Copies merged into one index buffer (merging.ts). */
  merged: MergedBatches;
  /** Front-facing triangles kept on the CPU (facing.ts). */
  facing: FacingCuller;
  /** What merged copies are culled for this frame, or null to draw them all. */
  mergeView: Omit<MergeView, 'frontCCW'> | null;
  /** This frame's shadow map (render/shadows.ts), which receiving programs sample as uShadowMap. */
  shadowMap: WebGLTexture | null;
}

/** The draw caches, their buffers counted by `resources`, and freed before a geometry's own buffers go. */
export function createDrawContext(ctx: GLContext, resources: GpuResources): DrawContext {
  const forget = (r: Parameters<GpuResources['forget']>[0]) => resources.forget(r);
  const buffer = (kind: 'vertex' | 'index') => (data: number | Uint16Array | Uint32Array) =>
    resources.track(new Buffer(ctx, { kind, data, usage: 'dynamic' }));
  const c: DrawContext = {
    ctx,
    resources,
    batches: new InstanceBatches(ctx, buffer('vertex'), forget),
    merged: new MergedBatches(ctx, (r) => resources.track(r), forget),
    facing: new FacingCuller(ctx, buffer('index'), forget, ATTRIBUTE_LOCATIONS),
    mergeView: null,
    shadowMap: null,
  };
  resources.onGeometryReleased = (g, gpu) => {
    c.batches.releaseVertices(gpu.vertices);
    c.merged.releaseVertices(gpu.vertices, g);
    c.facing.releaseVertices(gpu.vertices);
  };
  return c;
}

/** Values attributes take when a mesh lacks them: white vertex colour, +Z normal, no edges. */
export function setGenericAttributes(ctx: GLContext): void {
  const gl = ctx.gl;
  gl.vertexAttrib4f(ATTRIBUTE_LOCATIONS.aColor, 1, 1, 1, 1);
  gl.vertexAttrib3f(ATTRIBUTE_LOCATIONS.aNormal, 0, 0, 1);
  gl.vertexAttrib2f(ATTRIBUTE_LOCATIONS.aUv, 0, 0);
  gl.vertexAttrib2f(ATTRIBUTE_LOCATIONS.aUv2, 0, 0);
  gl.vertexAttrib3f(ATTRIBUTE_LOCATIONS.aBarycentric, 1, 1, 1);
}

/** Back faces culled unless the material is double-sided, and which winding is in front. */
function setFaces(c: DrawContext, item: DrawItem): void {
  const gl = c.ctx.gl;
  const state = c.ctx.state;
  state.enable('cullFace', !item.material.doubleSided);
  if (!item.material.doubleSided) state.cullFace(gl.BACK);
  // A mirroring transform flips the winding of every triangle (instances share theirs).
  state.frontFace(item.ccw ? gl.CCW : gl.CW);
}

/** A material's state on the program and the context: faces culled and their winding, colours, maps. */
export function setMaterial(c: DrawContext, item: DrawItem): void {
  const gl = c.ctx.gl;
  const state = c.ctx.state;
  const { program, material: m } = item;
  program.use();
  setFaces(c, item);
  program.setUniform('uAmbientColor', m.ambient);
  program.setUniform('uDiffuseColor', m.diffuse);
  program.setUniform('uSpecularColor', m.specular);
  program.setUniform('uEmissiveColor', m.emissive);
  program.setUniform('uShininess', Math.max(m.shininess, 1e-3));
  program.setUniform('uOpacity', m.opacity);
  program.setUniform('uDoubleSided', m.doubleSided ? 1 : 0);
  for (const [slot, sampler] of MAP_SLOTS) {
    const source = m.maps[slot];
    // Samplers the program compiled out are not bound at all.
    if (source) program.bindTexture(sampler, c.resources.texture(source).handle);
  }
  if (c.shadowMap && program.samplers.has('uShadowMap')) program.bindTexture('uShadowMap', c.shadowMap);
  // User stages may sample a height texture (render/height-map.ts).
  if (program.samplers.has('uHeightMap')) program.bindTexture('uHeightMap', c.resources.heightMap().handle);
}

export type DrawPath = 'stages' | 'wireframe' | 'merged' | 'instanced' | 'culled' | 'single';

/** The path an item takes: the user's stages and the wireframe overlay draw whole meshes, one at a time. */
export function drawPathOf(item: DrawItem, o: { stages: boolean; wireframe: boolean }): DrawPath {
  if (o.stages) return 'stages';
  if (o.wireframe) return 'wireframe';
  if (item.instances) return item.merge ? 'merged' : 'instanced';
  return item.facing ? 'culled' : 'single';
}

const single = (item: DrawItem): ProgramDraw => ({
  vertexArray: item.gpu.vao,
  indexType: item.gpu.indices.indexType,
  start: item.submesh.start,
  count: item.submesh.count,
});

/** An item's instances merged into one index buffer, culled for this view where it is single-sided; made or reused. */
export function mergedCopies(c: DrawContext, item: DrawItem): MergedDraw {
  const view = c.mergeView && !item.material.doubleSided ? { ...c.mergeView, frontCCW: item.ccw } : undefined;
  return c.merged.prepare(instanceKey(item), item.geometry, item.gpu.vertices, item.submesh, item.instances!, view);
}

/** Each path's draw; a path may bind what its program reads besides the material. */
export const DRAW_PATHS: Record<DrawPath, (c: DrawContext, item: DrawItem) => ProgramDraw> = {
  // Emulated stages fetch their patches through the geometry's own indices.
  stages: (_, item) => ({
    ...single(item),
    vertexCount: item.geometry.vertexCount,
    indices: item.geometry.indices,
  }),
  // Expanded, unindexed copies with barycentrics (render/wireframe.ts).
  wireframe: (c, item) => ({
    vertexArray: c.resources.wire(item.geometry, item.gpu).vao,
    start: item.submesh.start,
    count: item.submesh.count,
  }),
  // Every copy in one index buffer; mesh.vert fetches vertices and matrices from float textures.
  merged: (c, item) => {
    const merged = mergedCopies(c, item);
    item.program.bindTexture('uMergedVertices', merged.vertices.handle);
    item.program.bindTexture('uMergedInstances', merged.instances.handle);
    item.program.setUniform('uMergedVertexCount', merged.vertexCount);
    item.merged = merged;
    return { vertexArray: merged.vao, indexType: c.ctx.gl.UNSIGNED_INT, start: 0, count: merged.count };
  },
  instanced: (c, item) => {
    item.vao = c.batches.prepare(instanceKey(item), item.gpu.vao, item.instances!);
    return { ...single(item), vertexArray: item.vao, instances: item.instances!.length };
  },
  // The front-facing triangles the CPU kept for this view (render/facing.ts).
  culled: (_, item) => ({
    ...single(item),
    vertexArray: item.facing!.vao,
    start: item.facing!.start,
    count: item.facing!.count,
  }),
  single: (_, item) => single(item),
};

/** What places an item's vertices: its node's matrices (instances carry their own), bones and blend shapes. */
function setPlacement(item: DrawItem): void {
  if (!item.instances) {
    item.program.setUniform('uModel', item.node.worldMatrix);
    item.program.setUniform('uNormalMatrix', item.node.normalMatrix);
  }
  if (item.bones) item.program.bindTexture('uBones', item.bones.handle);
  if (item.morphs) {
    item.program.bindTexture('uMorphs', item.morphs.texture.handle);
    item.program.setUniform('uMorphWeights', item.morphs.weights);
  }
}

/** Draws one item: its material, its placement, then its path. */
export function drawItem(c: DrawContext, item: DrawItem, path: DrawPath): void {
  setMaterial(c, item);
  setPlacement(item);
  item.program.draw(DRAW_PATHS[path](c, item));
}

/**
 * Draws a caster's depth in the shadow pass (render/shadows.ts): its depth program, placed,
 * the faces the light sees (both of a double-sided material's), as the frame culls them.
 */
export function drawDepth(c: DrawContext, item: DrawItem): void {
  item.program.use();
  setFaces(c, item);
  setPlacement(item);
  item.program.draw(DRAW_PATHS[item.instances ? (item.merge ? 'merged' : 'instanced') : 'single'](c, item));
}

/** One draw of the last frame, as the renderer issued it (for benchmarks and debugging). */
export interface DrawRecord {
  program: GPUProgram;
  vertexArray: WebGLVertexArrayObject | null;
  indexType: number;
  /** First index and index count. */
  start: number;
  count: number;
  node: Node;
  material: Material;
  /** Nodes drawn by this one instanced call (the first is `node`); absent for a plain draw. */
  instances?: readonly Node[];
  /**
   * For instances merged into one index buffer (`mergeInstances`): the float textures
   * mesh.vert fetches vertices and matrices from, and the vertex count it splits
   * gl_VertexID by. The draw is drawElements over `count` UNSIGNED_INT indices.
   */
  merged?: { vertices: WebGLTexture | null; instances: WebGLTexture | null; vertexCount: number };
}

/** The record of an item drawn, for drawList(). */
export function drawRecord(d: DrawItem, UNSIGNED_INT: number): DrawRecord {
  return {
    program: d.program,
    vertexArray: d.merged?.vao.handle ?? d.facing?.vao.handle ?? d.vao?.handle ?? d.gpu.vao.handle,
    indexType: d.merged ? UNSIGNED_INT : d.gpu.indices.indexType,
    start: d.merged ? 0 : (d.facing?.start ?? d.submesh.start),
    count: d.merged?.count ?? d.facing?.count ?? d.submesh.count,
    ...(d.merged
      ? {
          merged: {
            vertices: d.merged.vertices.handle,
            instances: d.merged.instances.handle,
            vertexCount: d.merged.vertexCount,
          },
        }
      : {}),
    node: d.node,
    material: d.material,
    ...(d.instances ? { instances: d.instances } : {}),
  };
}

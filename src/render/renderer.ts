import { mat3, vec3 } from 'gl-matrix';
import { ValoError } from '../errors.js';
import { Buffer } from '../gl/buffer.js';
import { GLContext, type CanvasLike, type ContextOptions } from '../gl/context.js';
import { readPixels, type Framebuffer } from '../gl/framebuffer.js';
import { Program } from '../gl/program.js';
import { createStats, resetStats, type GLStats } from '../gl/stats.js';
import { Texture, canCompress, encodeTexture } from '../gl/texture.js';
import { VertexArray } from '../gl/vertex-array.js';
import { emptyBounds, transformBounds } from '../scene/bounds.js';
import type { Camera } from '../scene/camera.js';
import { ATTRIBUTE_LOCATIONS, type Geometry } from '../scene/geometry.js';
import type { Material, TextureSource } from '../scene/material.js';
import type { Mesh, Submesh } from '../scene/mesh.js';
import { Node } from '../scene/node.js';
import type { Scene } from '../scene/scene.js';
import { boundsInFrustum, frustumFromMatrix } from './frustum.js';
import { INSTANCE_LOCATIONS, INSTANCE_MIN, InstanceBatches } from './instancing.js';
import { FACING_MIN_TRIANGLES, FacingCuller, type FacingRange } from './facing.js';
import { MergedBatches, mergeable, type MergedDraw, type MergeView } from './merging.js';
import { DATA_TEXTURE_WIDTH, type DataTexture } from '../gl/data-texture.js';
import { FRAME_BYTES, FRAME_FLOATS, MAX_LIGHTS, packFrame, type SceneLight } from './frame-uniforms.js';
import { LIGHTING_MODES, MODE_DEFINE, type LightingMode } from './modes.js';
import { SHADER_FILES, shaderFile } from './shader-library.js';
import { heightMapImage } from './height-map.js';
import { GpuResources, type GpuGeometry, type Releasable } from './resources.js';
import type { ShaderFile } from '../gl/shader-source.js';

export interface RendererOptions extends ContextOptions {
  mode?: LightingMode;
  /** Barycentric wireframe drawn over the shaded surface. */
  wireframe?: boolean;
  /** Clear colour, RGBA in 0..1 as shown on screen. */
  background?: [number, number, number, number];
  /** Encode output as sRGB; lighting is computed in linear space either way. Default true. */
  srgbOutput?: boolean;
  /** Skip meshes whose world bounds are outside the view. Default true. */
  frustumCulling?: boolean;
  /**
   * Anisotropic filtering for material maps, up to the device's maximum. Default 1 (off):
   * its sample pattern is left to each implementation, so frames would differ by device.
   */
  anisotropy?: number;
  /**
   * Leave out, on the CPU, the triangles of large meshes that face away or cover no pixel,
   * keeping the picture bit for bit. `auto` (default) does it where the device rasterises in software
   * (SwiftShader, llvmpipe), which pays for every triangle it is handed; a GPU culls them
   * for nothing.
   */
  cpuCulling?: boolean | 'auto';
  /**
   * Draw repeated meshes as one index buffer over all their copies, rather than with
   * drawElementsInstanced (src/render/merging.ts). `auto` (default) does it where the device
   * rasterises in software: SwiftShader runs each instance as a draw of its own.
   */
  mergeInstances?: boolean | 'auto';
  /**
   * Store sRGB colour maps (diffuse, specular, emissive) block-compressed (`Texture`'s
   * `compress`): S3TC where the device has it, BC1 an eighth of RGBA8's memory and BC3
   * (alpha that varies) a quarter; else ETC2 for opaque maps (phones). Lossy, 33-38 dB PSNR
   * on colour maps (README, "Compressed textures"); normal, bump and opacity maps stay
   * exact. Encoded on the CPU: by `prepare()` a slice at a time, else at the first draw
   * (BC1 about 0.1 s a megapixel, ETC2 0.3-0.5 s). Default false.
   */
  compressTextures?: boolean;
}

/** The last frame's real GL calls, plus what the draw list did. */
export interface RenderStats extends GLStats {
  /** Submesh draws that passed culling. */
  objects: number;
  culled: number;
  /** Triangles left out before the draw (`cpuCulling`): facing away, or covering no pixel. */
  cpuCulled: number;
}


/** One draw of the last frame, as the renderer issued it (for benchmarks and debugging). */
export interface DrawRecord {
  program: Program;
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

interface DrawItem {
  node: Node;
  mesh: Mesh;
  submesh: Submesh;
  material: Material;
  gpu: GpuGeometry;
  program: Program;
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
function instanceKey(d: DrawItem): string {
  return `${d.gpu.id}/${d.submesh.start}/${d.submesh.count}/${d.material.id}/${d.ccw ? 'ccw' : 'cw'}`;
}

/** 0: one draw each; 1: drawElementsInstanced; 2: merged into one index buffer (src/render/merging.ts). */
type Instancing = 0 | 1 | 2;

/**
 * What picks a mesh program. Each field is a #define, so a program runs only the code its
 * draws need: a branch on a uniform costs software rasterisers both sides (double-sided
 * normals, orthographic view direction and sRGB output together were 15% of a fragment).
 */
interface ProgramVariant {
  mode: LightingMode;
  wire: boolean;
  lights: LightCounts;
  maps: number;
  instanced: Instancing;
  colors: boolean;
  doubleSided: boolean;
  orthographic: boolean;
  /** The frame's lights go to the fragments flat (LIGHT_VARYINGS; see lightVaryings). */
  flatLights: boolean;
}

/** Opaque draws, with each group of INSTANCE_MIN or more identical ones folded into one instanced draw. */
function groupInstances(items: DrawItem[]): DrawItem[] {
  const groups = new Map<string, DrawItem[]>();
  for (const d of items) {
    const k = instanceKey(d);
    const list = groups.get(k);
    if (list) list.push(d);
    else groups.set(k, [d]);
  }
  const out: DrawItem[] = [];
  for (const list of groups.values()) {
    if (list.length < INSTANCE_MIN) out.push(...list);
    else out.push({ ...list[0]!, instances: list.map((d) => d.node) });
  }
  return out;
}

const MAP_SLOTS = [
  ['diffuse', 'uDiffuseMap', 1],
  ['normal', 'uNormalMap', 2],
  ['specular', 'uSpecularMap', 4],
  ['emissive', 'uEmissiveMap', 8],
  ['opacity', 'uOpacityMap', 16],
  ['bump', 'uBumpMap', 32],
] as const;

const FRAME_BINDING = 0;

/** Which maps a material has, as the MAPS bits the shader is compiled with. */
function mapBits(m: Material): number {
  let bits = 0;
  for (const [slot, , bit] of MAP_SLOTS) if (m.maps[slot]) bits |= bit;
  return bits;
}

/**
 * Whether the mesh program copies the frame's lights flat to the fragments (LIGHT_VARYINGS
 * in shaders/modes.glsl): Phong and Blinn, a few lights, and room among the device's
 * varyings, counting each as a whole row of four, as the packing rules allow at worst.
 * Pixels are the same either way: the copies hold the block's values as they are. Each
 * triangle pays for the copies in its setup, so large meshes, whose triangles are mostly
 * small, read the block instead (the 124k-triangle bench scene was 5% slower with them).
 */
function lightVaryings(v: { mode: LightingMode; wire: boolean; lights: LightCounts; maps: number; colors: boolean }, triangles: number, maxRows: number): boolean {
  const [directional, point, spot] = v.lights;
  if ((v.mode !== 'phong' && v.mode !== 'blinn') || directional > 2 || point > 2 || spot > 1 || triangles > FLAT_LIGHTS_MAX_TRIANGLES) return false;
  // Position, normal, UVs, colour, barycentrics, the material's 4, the lights, eye and ambient.
  const rows = 2 + (v.maps !== 0 ? 1 : 0) + (v.colors ? 1 : 0) + (v.wire ? 1 : 0) + 4 + directional * 2 + point * 3 + spot * 5 + 2;
  return rows <= maxRows;
}

/** A program the context restored that links and checks; false for one that did not come back. */
function restoredWell(p: Program): boolean {
  try {
    p.check();
    return true;
  } catch {
    return false;
  }
}

/** The largest submesh, in triangles, whose program carries the lights flat. */
const FLAT_LIGHTS_MAX_TRIANGLES = 32768;

/** Directional, point and spot lights in a frame. */
export type LightCounts = [number, number, number];

/**
 * Draws a Scene with a Camera, to the canvas or to a Framebuffer. The draw list is sorted
 * to change program, then material, then vertex array as rarely as possible; transparent
 * submeshes follow, back to front. Everything goes through the context's state cache.
 */
export class Renderer {
  readonly ctx: GLContext;
  mode: LightingMode;
  wireframe: boolean;
  background: [number, number, number, number];
  srgbOutput: boolean;
  frustumCulling: boolean;
  /** For textures uploaded from now on. */
  anisotropy: number;
  private readonly compressTextures: boolean;
  wireframeColor: [number, number, number] = [0.05, 0.05, 0.05];
  wireframeWidth = 1.2;
  /** Counters of the last rendered frame. */
  stats: RenderStats = { ...createStats(), objects: 0, culled: 0, cpuCulled: 0 };
  /** Whether back faces of large meshes are left out on the CPU (see RendererOptions). */
  cpuCulling: boolean;
  /** Whether repeated meshes are merged into one index buffer rather than instanced (see RendererOptions). */
  mergeInstances: boolean;

  private programs = new Map<string, { program: Program; id: number }>();
  /** Programs whose compile, link and Frame block have been checked. */
  private verified = new WeakSet<Program>();
  private stageFiles: readonly ShaderFile[] | null = null;
  private stageSet = 0;
  private nextProgramId = 1;
  private heightMap: Texture | null = null;
  private resources: GpuResources;
  /** Colour maps' blocks that prepare() encoded ahead of their first draw (compressTextures). */
  private frameData = new Float32Array(FRAME_FLOATS);
  private frameBuffer: Buffer;
  private warnedLights = false;
  private last: { scene: Scene; camera: Camera; target?: Framebuffer } | null = null;
  private batches: InstanceBatches;
  private facing: FacingCuller;
  private merged: MergedBatches;
  private mergeView: Omit<MergeView, 'frontCCW'> | null = null;
  private canvasMultisampled: boolean;
  private records: DrawRecord[] = [];
  /** caps.maxVaryingVectors when the cached programs were made. */
  private varyingsAtLink: number;
  /**
   * Material and lights go to the fragments as flat varyings (MATERIAL_VARYINGS,
   * LIGHT_VARYINGS) on software rasterisers, where reading uniforms per fragment is dear.
   * Elsewhere uniforms are cheap, and ANGLE on D3D11 adds a geometry shader to programs
   * with flat varyings (GL's provoking vertex); the pixels are the same either way.
   */
  private flatVaryings: boolean;

  constructor(canvasOrContext: CanvasLike | GLContext, options: RendererOptions = {}) {
    this.ctx = canvasOrContext instanceof GLContext ? canvasOrContext : new GLContext(canvasOrContext, options);
    this.mode = options.mode ?? 'phong';
    this.wireframe = options.wireframe ?? false;
    this.background = options.background ?? [0.08, 0.09, 0.11, 1];
    this.srgbOutput = options.srgbOutput ?? true;
    this.varyingsAtLink = this.ctx.caps.maxVaryingVectors;
    this.flatVaryings = this.ctx.caps.softwareRasterizer;
    this.frustumCulling = options.frustumCulling ?? true;
    this.anisotropy = options.anisotropy ?? 1;
    this.compressTextures = options.compressTextures ?? false;
    this.resources = new GpuResources(this.ctx, { anisotropy: this.anisotropy, compressTextures: this.compressTextures }, (g, gpu) => {
      // The caches built on a geometry's buffers go before the buffers do.
      this.batches.releaseVertices(gpu.vertices);
      this.merged.releaseVertices(gpu.vertices, g);
      this.facing.releaseVertices(gpu.vertices);
    });
    this.frameBuffer = this.track(new Buffer(this.ctx, { kind: 'uniform', data: FRAME_BYTES, usage: 'dynamic' }));
    this.batches = new InstanceBatches(
      this.ctx,
      (bytes) => this.track(new Buffer(this.ctx, { kind: 'vertex', data: bytes, usage: 'dynamic' })),
      (b) => this.resources.forget(b),
    );
    // Unknown while the context is lost: taken as multisampled, which only culls less.
    this.canvasMultisampled = this.ctx.gl.getContextAttributes()?.antialias ?? true;
    const culling = options.cpuCulling ?? 'auto';
    this.cpuCulling = culling === 'auto' ? this.ctx.caps.softwareRasterizer : culling;
    const merge = options.mergeInstances ?? 'auto';
    this.mergeInstances = merge === 'auto' ? this.ctx.caps.softwareRasterizer : merge;
    this.merged = new MergedBatches(
      this.ctx,
      (r) => this.track(r),
      (r) => this.resources.forget(r),
    );
    this.facing = new FacingCuller(
      this.ctx,
      (data) => this.track(new Buffer(this.ctx, { kind: 'index', data, usage: 'dynamic' })),
      (b) => this.resources.forget(b),
      ATTRIBUTE_LOCATIONS,
    );
    this.setGenericAttributes();
    this.ctx.on('restored', () => {
      this.canvasMultisampled = this.ctx.gl.getContextAttributes()?.antialias ?? true;
      // The programs were chosen for the device before (flat lights by its varyings): where
      // it now has fewer, they are made again for it at the next frame, as is any program
      // that did not come back.
      const fewer = this.ctx.caps.maxVaryingVectors < this.varyingsAtLink;
      for (const [key, { program }] of this.programs) {
        if (!fewer && restoredWell(program)) continue;
        program.dispose();
        this.programs.delete(key);
      }
      this.varyingsAtLink = this.ctx.caps.maxVaryingVectors;
      this.flatVaryings = this.ctx.caps.softwareRasterizer;
      this.setGenericAttributes();
      // The resources are back; draw what was on screen before the loss.
      if (this.last) this.render(this.last.scene, this.last.camera, this.last.target);
    });
  }

  get canvas(): CanvasLike {
    return this.ctx.canvas;
  }

  private track<T extends Buffer | Texture | DataTexture>(r: T): T {
    return this.resources.track(r);
  }

  /** Values attributes take when a mesh lacks them: white vertex colour, +Z normal, no edges. */
  private setGenericAttributes(): void {
    const gl = this.ctx.gl;
    gl.vertexAttrib4f(ATTRIBUTE_LOCATIONS.aColor, 1, 1, 1, 1);
    gl.vertexAttrib3f(ATTRIBUTE_LOCATIONS.aNormal, 0, 0, 1);
    gl.vertexAttrib2f(ATTRIBUTE_LOCATIONS.aUv, 0, 0);
    gl.vertexAttrib2f(ATTRIBUTE_LOCATIONS.aUv2, 0, 0);
    gl.vertexAttrib3f(ATTRIBUTE_LOCATIONS.aBarycentric, 1, 1, 1);
  }

  /** Resizes the canvas drawing buffer, in device pixels. */
  setSize(width: number, height: number): void {
    this.canvas.width = Math.max(1, Math.floor(width));
    this.canvas.height = Math.max(1, Math.floor(height));
  }

  /** The user's stage files linked in place of the mode's mesh.vert and mesh.frag, or null for those. */
  get stages(): readonly ShaderFile[] | null {
    return this.stageFiles;
  }

  /**
   * Draws with the user's own stage files (.vert, .tesc, .tese, .geom, .frag; the extension
   * picks the stage) instead of the render mode's shaders; null goes back. They get the
   * mesh program's defines, includes, attributes and uniforms, and `uHeightMap`. Where the
   * context has no tessellation or geometry stage (WebGL2), those run by emulation, as
   * `program().info.emulation` says. Compile and link errors are thrown here, as ShaderError.
   */
  setStages(files: readonly ShaderFile[] | null): void {
    const next = files && files.length ? files.map((f) => ({ name: f.name, source: f.source })) : null;
    const previous = { files: this.stageFiles, set: this.stageSet };
    this.stageFiles = next;
    this.stageSet++;
    let linked: Program | null = null;
    try {
      // Link now, with no lights or maps, so errors reach the caller rather than a frame;
      // until the new files link, the old ones stay in use.
      if (next) {
        linked = new Program(this.ctx, next, this.programOptions(this.variant(this.mode, false, [0, 0, 0], 0)));
        linked.compile();
        linked.check();
        this.checkFrameBlock(linked);
      }
    } catch (e) {
      linked?.dispose();
      this.stageFiles = previous.files;
      this.stageSet = previous.set;
      throw e;
    }
    for (const [key, e] of this.programs) {
      if (!key.startsWith('stages')) continue;
      e.program.dispose();
      this.programs.delete(key);
    }
    if (linked) {
      this.verified.add(linked);
      this.programs.set(this.programKey(this.variant(this.mode, false, [0, 0, 0], 0)), { program: linked, id: this.nextProgramId++ });
    }
  }

  private programKey(v: ProgramVariant): string {
    const { mode, wire, lights, maps, instanced, colors } = v;
    const flags = `${this.anisotropy > 1 ? '+aniso' : ''}${v.doubleSided ? '+2sided' : ''}${v.orthographic ? '+ortho' : ''}${this.srgbOutput ? '' : '+linear'}${this.flatVaryings ? '+flat' : ''}${v.flatLights ? '+flatlights' : ''}`;
    if (this.stageFiles) return `stages${this.stageSet}:${mode}/${lights.join(',')}/maps${maps}${flags}`;
    return `${mode}${wire ? '+wire' : ''}/${lights.join(',')}/maps${maps}${flags}${instanced === 1 ? '+inst' : instanced === 2 ? '+merged' : ''}${colors ? '' : '+nocol'}`;
  }

  /** The variant a small, single-sided mesh with colours gets for the given mode, overlay, lights and maps. */
  private variant(mode: LightingMode, wire: boolean, lights: LightCounts, maps: number): ProgramVariant {
    const v: ProgramVariant = { mode, wire, lights, maps, instanced: 0, colors: true, doubleSided: false, orthographic: false, flatLights: false };
    v.flatLights = this.lightsFlat(v, 0);
    return v;
  }

  /** Whether a draw of `triangles` with this variant carries the lights flat (see lightVaryings). */
  private lightsFlat(v: ProgramVariant, triangles: number): boolean {
    return !this.stageFiles && this.flatVaryings && lightVaryings(v, triangles, this.ctx.caps.maxVaryingVectors);
  }

  /** Links (or returns) the program for a mode, overlay and number of lights of each kind. */
  program(mode: LightingMode = this.mode, wire = this.wireframe, lights: LightCounts = [0, 0, 0], maps = 0): Program {
    return this.programEntry(this.variant(mode, wire, lights, maps)).program;
  }

  /**
   * With `unchecked`, a program made here is compiled but not yet checked, and added to the
   * list: a frame that needs several new programs hands them all to the driver before it
   * waits on the first (KHR_parallel_shader_compile compiles them side by side).
   */
  private programEntry(v: ProgramVariant, unchecked?: Program[]): { program: Program; id: number } {
    // User stages may read aColor whatever the mesh has.
    if (this.stageFiles) v = { ...v, wire: false, instanced: 0, colors: true };
    const key = this.programKey(v);
    let entry = this.programs.get(key);
    if (!entry) {
      const files = this.stageFiles ?? [shaderFile('mesh.vert'), shaderFile('mesh.frag')];
      const p = new Program(this.ctx, files, this.programOptions(v));
      p.compile();
      entry = { program: p, id: this.nextProgramId++ };
      this.programs.set(key, entry);
      if (unchecked) unchecked.push(p);
      else this.finish(p);
    } else if (!this.verified.has(entry.program)) {
      // Made for a frame or prepare() that has not checked it yet.
      this.finish(entry.program);
    }
    return entry;
  }

  /**
   * Reads a program's compile and link results and its Frame block. A program that fails
   * leaves the cache, so the next frame makes it again and reports the same error at its
   * file and line, rather than a bare link failure.
   */
  private finish(p: Program): void {
    try {
      p.check();
      this.checkFrameBlock(p);
      this.verified.add(p);
    } catch (e) {
      for (const [k, entry] of this.programs) if (entry.program === p) this.programs.delete(k);
      p.dispose();
      throw e;
    }
  }

  private programOptions(v: ProgramVariant) {
    const { lights } = v;
    return {
      defines: {
        MODE: MODE_DEFINE[v.mode], WIREFRAME: v.wire, NUM_DIRECTIONAL: lights[0], NUM_POINT: lights[1], NUM_SPOT: lights[2], MAPS: v.maps, HARDWARE_LOD: this.anisotropy > 1,
        INSTANCED: v.instanced, VERTEX_COLORS: v.colors, DOUBLE_SIDED: v.doubleSided, ORTHOGRAPHIC: v.orthographic, SRGB_OUTPUT: this.srgbOutput,
        // The normal and UV views use no material; other stages need not write the varyings.
        MATERIAL_VARYINGS: !this.stageFiles && this.flatVaryings && v.mode !== 'normals' && v.mode !== 'uv',
        LIGHT_VARYINGS: !this.stageFiles && v.flatLights,
      },
      includes: SHADER_FILES,
      attributeLocations: { ...ATTRIBUTE_LOCATIONS, ...INSTANCE_LOCATIONS },
      blockBindings: { Frame: FRAME_BINDING },
      label: `${this.stageFiles ? 'stages' : 'mesh'} (${this.programKey(v)})`,
    };
  }

  private checkFrameBlock(p: Program): Program {
    const block = p.uniformBlocks.get('Frame');
    if (block && block.size !== FRAME_BYTES) {
      throw new ValoError('FRAME_LAYOUT', `shaders/frame.glsl's Frame block is ${block.size} bytes but the renderer packs ${FRAME_BYTES}; keep them in step.`);
    }
    return p;
  }

  /**
   * Compiles the programs for the given modes side by side (KHR_parallel_shader_compile
   * where the driver has it) without blocking the page.
   */
  async compile(modes: readonly LightingMode[] = LIGHTING_MODES, o: { wireframe?: boolean; lights?: LightCounts; maps?: number } = {}): Promise<void> {
    const wire = o.wireframe ?? this.wireframe;
    const lights = o.lights ?? [0, 0, 0];
    const maps = o.maps ?? 0;
    const pending: Program[] = [];
    for (const mode of modes) {
      const v = this.variant(mode, wire && !this.stageFiles, lights, maps);
      const key = this.programKey(v);
      if (this.programs.has(key)) continue;
      const p = new Program(this.ctx, this.stageFiles ?? [shaderFile('mesh.vert'), shaderFile('mesh.frag')], this.programOptions(v));
      p.compile();
      pending.push(p);
      this.programs.set(key, { program: p, id: this.nextProgramId++ });
    }
    await Promise.all(pending.map((p) => p.ready()));
    for (const p of pending) this.finish(p);
  }

  private gpuGeometry(g: Geometry): GpuGeometry {
    return this.resources.geometry(g);
  }

  private texture(source: TextureSource): Texture {
    return this.resources.texture(source);
  }

  /** The height texture user stages sample as uHeightMap (render/height-map.ts). */
  private heightMapTexture(): Texture {
    this.heightMap ??= this.track(new Texture(this.ctx, { source: heightMapImage(), colorSpace: 'linear', mipmaps: false, minFilter: 'linear', magFilter: 'linear', wrapS: 'repeat', wrapT: 'repeat', name: 'height map' }));
    return this.heightMap;
  }

  /** Bytes of the buffers and textures this renderer holds now: what it allocated less what it freed. */
  gpuBytes(): number {
    return this.resources.bytes();
  }

  /**
   * Gives back the GPU memory of a scene, node, mesh, geometry or texture that is no longer
   * drawn: for a node, every mesh below it (hidden ones too), their geometries and their
   * materials' textures. Returns the bytes freed. Anything released that is drawn again is
   * simply uploaded again. Resources are not freed on a timer, since a scene out of view may
   * come back and a re-upload would stall that frame; what the page lets go of without
   * release() is freed once the garbage collector has taken it.
   */
  release(target: Releasable): number {
    if (this.last && target instanceof Node && target === this.last.scene) this.last = null;
    return this.resources.release(target);
  }

  /**
   * The frame's draw items, each with its program: meshes in view, submesh by submesh,
   * repeated ones grouped. Programs made here are compiled and added to `fresh` unchecked.
   */
  private collect(scene: Scene, camera: Camera, width: number, height: number, fresh: Program[]): { items: DrawItem[]; transparent: DrawItem[]; lights: SceneLight[]; culled: number } {
    camera.aspect = width / Math.max(height, 1);
    camera.update();
    scene.updateWorldMatrix();

    const lights: SceneLight[] = [];
    const items: DrawItem[] = [];
    const transparent: DrawItem[] = [];
    const frustum = frustumFromMatrix(camera.viewProjection);
    let culled = 0;
    const eye = vec3.create();
    // Scratch: this runs for every mesh every frame.
    const world = emptyBounds();
    scene.traverse((node) => {
      if (!node.visible) return false;
      if (node.light) lights.push({ light: node.light, node });
      const mesh = node.mesh;
      if (!mesh) return;
      transformBounds(mesh.geometry.bounds, node.worldMatrix, world);
      if (this.frustumCulling && !boundsInFrustum(frustum, world)) {
        culled += mesh.submeshes.length;
        return;
      }
      const gpu = this.gpuGeometry(mesh.geometry);
      vec3.transformMat4(eye, vec3.lerp(eye, world.min, world.max, 0.5), camera.viewMatrix);
      const ccw = !(mat3.determinant(node.normalMatrix) < 0);
      for (const submesh of mesh.submeshes) {
        const material = mesh.materials[submesh.materialIndex]!;
        const item = { node, mesh, submesh, material, gpu, depth: eye[2]!, ccw };
        (material.transparent ? transparent : items).push(item as DrawItem);
      }
    });
    // One program per light count: the shaders loop over exactly the lights there are.
    const counts: LightCounts = [0, 0, 0];
    for (const { light } of lights) {
      if (light.kind === 'ambient') continue;
      const k = light.kind === 'directional' ? 0 : light.kind === 'point' ? 1 : 2;
      counts[k] = Math.min(counts[k] + 1, MAX_LIGHTS);
    }
    // The wireframe overlay draws expanded, unindexed copies; it is never instanced, and
    // neither are the user's stages.
    if (!this.wireframe && !this.stageFiles) {
      const grouped = groupInstances(items);
      items.length = 0;
      for (const d of grouped) items.push(d);
    }
    for (const item of [...items, ...transparent]) {
      // Meshes without vertex colours get programs that do not carry the (white) colour
      // from vertex to fragment: every varying costs each small triangle's setup.
      const instancing: Instancing = !item.instances ? 0 : this.mergeInstances && mergeable(item.mesh.geometry, item.instances.length, this.ctx.caps.maxTextureSize * DATA_TEXTURE_WIDTH) ? 2 : 1;
      const v: ProgramVariant = {
        mode: this.mode, wire: this.wireframe && !this.stageFiles, lights: counts, maps: mapBits(item.material), instanced: instancing,
        colors: item.mesh.geometry.hasAttribute('aColor'), doubleSided: item.material.doubleSided, orthographic: camera.projection === 'orthographic', flatLights: false,
      };
      v.flatLights = this.lightsFlat(v, item.submesh.count / 3);
      const e = this.programEntry(
        v,
        fresh,
      );
      if (instancing === 2) item.merge = true;
      item.program = e.program;
      item.programId = e.id;
    }
    return { items, transparent, lights, culled };
  }

  /**
   * Makes what the next render of `scene` from `camera` needs, its programs above all,
   * without holding the page: the programs compile side by side (KHR_parallel_shader_compile)
   * while this waits between tasks, where render() would wait for each in turn.
   */
  async prepare(scene: Scene, camera: Camera, target?: Framebuffer): Promise<void> {
    if (this.ctx.isLost) return;
    const width = target ? target.width : this.canvas.width;
    const height = target ? target.height : this.canvas.height;
    const fresh: Program[] = [];
    const { items, transparent } = this.collect(scene, camera, width, height, fresh);
    // The page gets a turn between each step, so none of them adds to another's task.
    const turn = () => new Promise((r) => setTimeout(r, 0));
    await turn();
    if (this.ctx.isLost) return;
    // What the first render of this view would make: culled index lists (here, while the
    // driver compiles: checking a program waits for it, 3-16 ms on the 124k-triangle
    // scene, and culling that scene took 8-10 ms), then merged copies.
    this.cullOnCPU([...items, ...transparent], camera, width, height, target);
    await turn();
    // Colour maps to compress, a slice at a time, rather than all at once in the first render.
    await this.encodeMaps(scene);
    if (this.ctx.isLost) return;
    await Promise.all(fresh.map((p) => p.ready()));
    // A program lost while it compiled is checked by the first render after the restore.
    if (this.ctx.isLost) return;
    for (const p of fresh) this.finish(p);
    await turn();
    if (this.ctx.isLost) return;
    for (const item of items) {
      if (item.instances && item.merge) this.merged.prepare(instanceKey(item), item.mesh.geometry, item.gpu.vertices, item.submesh, item.instances, this.mergeViewOf(item));
    }
  }

  /** Encodes the blocks of the scene's colour maps that are not on the GPU yet (compressTextures). */
  private async encodeMaps(scene: Scene): Promise<void> {
    if (!this.compressTextures) return;
    const pending = new Set<TextureSource>();
    scene.traverse((n) => {
      for (const m of n.mesh?.materials ?? [])
        for (const source of Object.values(m.maps)) {
          if (source && source.colorSpace === 'srgb' && !this.resources.hasTexture(source) && !this.resources.encoded.has(source) && canCompress(this.ctx.caps, source.image, 'srgb')) pending.add(source);
        }
    });
    for (const source of pending) {
      // A render() meanwhile may have made the texture itself; a lost context waits for its restore.
      if (this.ctx.isLost) return;
      if (this.resources.hasTexture(source)) continue;
      const blocks = await encodeTexture(this.ctx.caps, source.image, { colorSpace: 'srgb', ...(source.mipLevels ? { mipLevels: source.mipLevels } : {}) });
      if (blocks && !this.resources.hasTexture(source)) this.resources.encoded.set(source, blocks);
    }
  }

  /** What merged copies of this item are culled for, or undefined to draw them all. */
  private mergeViewOf(item: DrawItem): MergeView | undefined {
    return this.mergeView && !item.material.doubleSided ? { ...this.mergeView, frontCCW: item.ccw } : undefined;
  }

  render(scene: Scene, camera: Camera, target?: Framebuffer): void {
    this.resources.sweep();
    this.last = { scene, camera, target };
    const ctx = this.ctx;
    if (ctx.isLost) return;
    const gl = ctx.gl;
    const state = ctx.state;
    resetStats(ctx.stats);

    const width = target ? target.width : this.canvas.width;
    const height = target ? target.height : this.canvas.height;
    const fresh: Program[] = [];
    const { items, transparent, lights, culled } = this.collect(scene, camera, width, height, fresh);
    for (const p of fresh) this.finish(p);
    items.sort((a, b) => a.programId - b.programId || a.material.id - b.material.id || a.gpu.id - b.gpu.id);
    // View space looks down -Z: most negative is furthest.
    transparent.sort((a, b) => a.depth - b.depth);
    this.cullOnCPU([...items, ...transparent], camera, width, height, target);

    const { dropped } = packFrame(this.frameData, camera, lights, {
      srgbOutput: this.srgbOutput,
      wireframeColor: this.wireframeColor,
      wireframeWidth: this.wireframeWidth,
      viewport: [width, height],
    });
    if (dropped && !this.warnedLights) {
      this.warnedLights = true;
      ctx.warn(`the scene has more lights of one kind than the ${MAX_LIGHTS} the shaders take; ${dropped} were left out.`);
    }
    this.frameBuffer.updateIfChanged(this.frameData);
    state.bindBufferBase(gl.UNIFORM_BUFFER, FRAME_BINDING, this.frameBuffer.handle);

    if (target) target.bind();
    else {
      state.bindFramebuffer(gl.FRAMEBUFFER, null);
      state.viewport(0, 0, width, height);
    }
    state.enable('scissorTest', false);
    state.enable('stencilTest', false);
    state.colorMask(true, true, true, true);
    state.depthMask(true);
    state.stencilMask(0xff);
    state.clearColor(...this.background);
    state.clearDepth(1);
    state.clearStencil(0);
    state.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    state.enable('depthTest', true);
    state.depthFunc(gl.LEQUAL);

    state.enable('blend', false);
    for (const item of items) this.draw(item);
    if (transparent.length) {
      state.enable('blend', true);
      state.blendEquation(gl.FUNC_ADD);
      state.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
      state.depthMask(false);
      for (const item of transparent) this.draw(item);
      state.depthMask(true);
    }

    const drawn = [...items, ...transparent];
    this.stats = { ...ctx.stats, objects: drawn.reduce((n, d) => n + (d.instances?.length ?? 1), 0), culled, cpuCulled: this.facing.dropped + this.merged.dropped };
    this.records = drawn.map((d) => ({
      program: d.program,
      vertexArray: d.merged?.vao.handle ?? d.facing?.vao.handle ?? d.vao?.handle ?? d.gpu.vao.handle,
      indexType: d.merged ? gl.UNSIGNED_INT : d.gpu.indices.indexType,
      start: d.merged ? 0 : (d.facing?.start ?? d.submesh.start),
      count: d.merged?.count ?? d.facing?.count ?? d.submesh.count,
      ...(d.merged ? { merged: { vertices: d.merged.vertices.handle, instances: d.merged.instances.handle, vertexCount: d.merged.vertexCount } } : {}),
      node: d.node,
      material: d.material,
      ...(d.instances ? { instances: d.instances } : {}),
    }));
  }

  /**
   * Each large single-sided mesh drawn plainly gets the triangles that can show in this
   * view (src/render/facing.ts); the user's stages and the wireframe overlay draw whole
   * meshes, and instanced copies share one index range.
   */
  private cullOnCPU(items: DrawItem[], camera: Camera, width: number, height: number, target: Framebuffer | undefined): void {
    this.facing.beginFrame();
    this.merged.beginFrame();
    this.mergeView = null;
    if (!this.cpuCulling || this.wireframe || this.stageFiles) return;
    // valo's framebuffers have one sample a pixel; the canvas may be multisampled.
    const singleSample = target !== undefined || !this.canvasMultisampled;
    // Merged copies are culled as they are drawn (src/render/merging.ts).
    this.mergeView = { viewProjection: camera.viewProjection, width, height, centres: singleSample };
    for (const item of items) {
      const g = item.mesh.geometry;
      if (item.instances || item.material.doubleSided || g.indices.length < FACING_MIN_TRIANGLES * 3) continue;
      const range = this.facing.range(item.node, g, item.gpu.vertices, item.mesh.submeshes, item.submesh, item.node.worldMatrix, camera.viewProjection, width, height, item.ccw, singleSample);
      if (range) item.facing = range;
    }
  }

  /** The draws of the last frame, in the order they were issued. */
  drawList(): readonly DrawRecord[] {
    return this.records;
  }

  private draw(item: DrawItem): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const { program, material: m, node, submesh } = item;
    program.use();
    state.enable('cullFace', !m.doubleSided);
    if (!m.doubleSided) state.cullFace(gl.BACK);
    // A mirroring transform flips the winding of every triangle (instances share theirs).
    state.frontFace(item.ccw ? gl.CCW : gl.CW);
    if (!item.instances) {
      program.setUniform('uModel', node.worldMatrix);
      program.setUniform('uNormalMatrix', node.normalMatrix);
    }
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
      if (source) program.bindTexture(sampler, this.texture(source).handle);
    }
    if (program.emulation) {
      if (program.samplers.has('uHeightMap')) program.bindTexture('uHeightMap', this.heightMapTexture().handle);
      const g = item.mesh.geometry;
      program.emulation.draw({ vertexArray: item.gpu.vao.handle, vertexCount: g.vertexCount, indices: g.indices, start: submesh.start, count: submesh.count });
    } else if (this.stageFiles) {
      if (program.samplers.has('uHeightMap')) program.bindTexture('uHeightMap', this.heightMapTexture().handle);
      item.gpu.vao.bind();
      const bytes = item.gpu.indices.indexType === gl.UNSIGNED_INT ? 4 : 2;
      state.drawElements(gl.TRIANGLES, submesh.count, item.gpu.indices.indexType, submesh.start * bytes);
    } else if (this.wireframe) {
      const wire = this.resources.wire(item.mesh.geometry, item.gpu);
      wire.vao.bind();
      state.drawArrays(gl.TRIANGLES, submesh.start, submesh.count);
    } else if (item.instances && item.merge) {
      const merged = this.merged.prepare(instanceKey(item), item.mesh.geometry, item.gpu.vertices, submesh, item.instances, this.mergeViewOf(item));
      program.bindTexture('uMergedVertices', merged.vertices.handle);
      program.bindTexture('uMergedInstances', merged.instances.handle);
      program.setUniform('uMergedVertexCount', merged.vertexCount);
      merged.vao.bind();
      state.drawElements(gl.TRIANGLES, merged.count, gl.UNSIGNED_INT, 0);
      item.merged = merged;
    } else if (item.instances) {
      item.vao = this.batches.prepare(instanceKey(item), item.gpu.vao, item.instances);
      item.vao.bind();
      const bytes = item.gpu.indices.indexType === gl.UNSIGNED_INT ? 4 : 2;
      state.drawElementsInstanced(gl.TRIANGLES, submesh.count, item.gpu.indices.indexType, submesh.start * bytes, item.instances.length);
    } else if (item.facing) {
      item.facing.vao.bind();
      const bytes = item.gpu.indices.indexType === gl.UNSIGNED_INT ? 4 : 2;
      state.drawElements(gl.TRIANGLES, item.facing.count, item.gpu.indices.indexType, item.facing.start * bytes);
    } else {
      item.gpu.vao.bind();
      const bytes = item.gpu.indices.indexType === gl.UNSIGNED_INT ? 4 : 2;
      state.drawElements(gl.TRIANGLES, submesh.count, item.gpu.indices.indexType, submesh.start * bytes);
    }
  }

  /** Reads the last frame as RGBA8, top row first, from `target` or the canvas. Call right after render(). */
  readPixels(target?: Framebuffer): Uint8Array {
    if (target) return target.readPixels();
    this.ctx.state.bindFramebuffer(this.ctx.gl.READ_FRAMEBUFFER, null);
    return readPixels(this.ctx, 0, 0, this.canvas.width, this.canvas.height);
  }

  dispose(): void {
    this.batches.clear();
    this.merged.clear();
    this.facing.clear();
    this.ctx.dispose();
    this.programs.clear();
    this.resources.clear();
  }
}

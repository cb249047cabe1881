import { Buffer } from '../gl/buffer.js';
import { GLContext, type CanvasLike } from '../gl/context.js';
import { Framebuffer, readPixels } from '../gl/framebuffer.js';
import { plainProgram, type GPUProgram } from '../gl/program.js';
import type { ShaderFile } from '../gl/shader-source.js';
import { createStats, resetStats } from '../gl/stats.js';
import type { Camera } from '../scene/camera.js';
import { Node } from '../scene/node.js';
import type { Scene } from '../scene/scene.js';
import { collectDraws, cullOnCPU, sortDraws, type DrawItem } from './draw-list.js';
import {
  createDrawContext,
  drawDepth,
  drawItem,
  drawPathOf,
  drawRecord,
  mergedCopies,
  setGenericAttributes,
  type DrawContext,
  type DrawRecord,
} from './draw-paths.js';
import { beginFrame, FRAME_BYTES, FRAME_FLOATS, MAX_LIGHTS, packFrame, transparentDraws } from './frame-uniforms.js';
import { LIGHTING_MODES, type LightingMode } from './modes.js';
import { SHADOW_MAP_SIZE, type ShadowPass } from './shadows.js';
import type { RendererOptions, RenderStats } from './options.js';
import { FRAME_BINDING, ProgramVariants, perFragment, type LightCounts } from './programs.js';
import { GpuResources, type Releasable } from './resources.js';
import { Skinning, type SkinningPath } from './skinning.js';

export type { DrawRecord } from './draw-paths.js';

/** Samples a pixel of an antialiased frame: 4, the count WebGL2 and GL 4.5 devices all have. */
export const MSAA_SAMPLES = 4;
export type { LightCounts } from './programs.js';
export type { RendererOptions, RenderStats } from './options.js';

/**
 * Draws a Scene with a Camera, to the canvas or to a Framebuffer. It orchestrates: the
 * draw list (draw-list.ts) picks and orders the draws, the program variants (programs.ts)
 * compile what they need, the GPU resources (resources.ts) hold their buffers and
 * textures, and the draw paths (draw-paths.ts) issue them, all through the state cache.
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
  wireframeColor: [number, number, number] = [0.05, 0.05, 0.05];
  wireframeWidth = 1.2;
  /** Counters of the last rendered frame. */
  stats: RenderStats = { ...createStats(), objects: 0, culled: 0, cpuCulled: 0 };
  /** Whether back faces of large meshes are left out on the CPU (see RendererOptions). */
  cpuCulling: boolean;
  /** Whether repeated meshes are merged into one index buffer rather than instanced (see RendererOptions). */
  mergeInstances: boolean;
  /** Where skinned meshes are deformed (see RendererOptions). */
  skinning: SkinningPath;
  /** Multisample antialiasing (MSAA_SAMPLES a pixel) (see RendererOptions). */
  antialias: boolean;
  /** Shadow maps for the first casting light (see RendererOptions). */
  shadows: boolean;
  /** Texels a side of the shadow map. */
  shadowMapSize: number;

  private readonly programs: ProgramVariants;
  private readonly resources: GpuResources;
  private readonly draws: DrawContext;
  private readonly frameData = new Float32Array(FRAME_FLOATS);
  private readonly frameBuffer: Buffer;
  private warnedLights = false;
  private last: { scene: Scene; camera: Camera; target?: Framebuffer } | null = null;
  private canvasMultisampled: boolean;
  /** Where antialiased frames are drawn before their resolve, made on first use. */
  private msaa: Framebuffer | null = null;
  /** The shadow map, and the Frame block of the light's view it is drawn with. */
  private shadowTarget: Framebuffer | null = null;
  private readonly shadowData = new Float32Array(FRAME_FLOATS);
  private readonly shadowBlock: Buffer;
  private readonly shadowMaps: ShadowPass | null;
  private warnedShadows = false;
  private records: DrawRecord[] = [];
  private readonly deformed: Skinning;

  constructor(canvasOrContext: CanvasLike | GLContext, options: RendererOptions = {}) {
    // The canvas is never multisampled by the renderer itself: antialiased frames are drawn
    // into a multisampled target and resolved, the same way on every device and engine, and
    // the switch can change between frames.
    const ctx = (this.ctx =
      canvasOrContext instanceof GLContext
        ? canvasOrContext
        : new GLContext(canvasOrContext, { ...options, antialias: false }));
    this.antialias = options.antialias ?? false;
    this.shadows = options.shadows ?? false;
    this.shadowMapSize = options.shadowMapSize ?? SHADOW_MAP_SIZE;
    // The one ShadowMaps there is, with its parts.
    this.shadowMaps = (options.shadowMaps as ShadowPass | undefined) ?? null;
    this.mode = options.mode ?? 'phong';
    this.wireframe = options.wireframe ?? false;
    this.background = options.background ?? [0.08, 0.09, 0.11, 1];
    this.srgbOutput = options.srgbOutput ?? true;
    this.frustumCulling = options.frustumCulling ?? true;
    this.anisotropy = options.anisotropy ?? 1;
    const auto = (o: boolean | 'auto' | undefined) =>
      (o ?? 'auto') === 'auto' ? ctx.caps.softwareRasterizer : o === true;
    this.cpuCulling = auto(options.cpuCulling);
    this.mergeInstances = auto(options.mergeInstances);
    this.skinning =
      (options.skinning ?? 'auto') === 'auto'
        ? ctx.caps.softwareRasterizer
          ? 'cpu'
          : 'gpu'
        : (options.skinning as SkinningPath);
    this.programs = new ProgramVariants(
      ctx,
      () => ({ anisotropy: this.anisotropy, srgbOutput: this.srgbOutput }),
      options.createProgram ?? plainProgram,
    );
    const compressTextures = options.compressTextures ?? false;
    this.resources = new GpuResources(ctx, { anisotropy: this.anisotropy, compressTextures });
    this.draws = createDrawContext(ctx, this.resources);
    this.deformed = new Skinning(this.resources);
    this.frameBuffer = this.resources.track(new Buffer(ctx, { kind: 'uniform', data: FRAME_BYTES, usage: 'dynamic' }));
    this.shadowBlock = this.resources.track(new Buffer(ctx, { kind: 'uniform', data: FRAME_BYTES, usage: 'dynamic' }));
    // Unknown while the context is lost: taken as multisampled, which only culls less.
    this.canvasMultisampled = ctx.gl.getContextAttributes()?.antialias ?? true;
    setGenericAttributes(ctx);
    ctx.on('restored', () => {
      this.canvasMultisampled = ctx.gl.getContextAttributes()?.antialias ?? true;
      this.programs.restored();
      setGenericAttributes(ctx);
      // The resources are back; draw what was on screen before the loss.
      if (this.last) this.render(this.last.scene, this.last.camera, this.last.target);
    });
  }

  get canvas(): CanvasLike {
    return this.ctx.canvas;
  }

  /** Resizes the canvas drawing buffer, in device pixels. */
  setSize(width: number, height: number): void {
    this.canvas.width = Math.max(1, Math.floor(width));
    this.canvas.height = Math.max(1, Math.floor(height));
  }

  /** The user's stage files linked in place of the mode's mesh.vert and mesh.frag, or null for those. */
  get stages(): readonly ShaderFile[] | null {
    return this.programs.stages;
  }

  /**
   * Draws with the user's own stage files (.vert, .tesc, .tese, .geom, .frag; the extension
   * picks the stage) instead of the render mode's shaders; null goes back. They get the
   * mesh program's defines, includes, attributes and uniforms, and `uHeightMap`. Where the
   * context has no tessellation or geometry stage (WebGL2), those run by emulation, as
   * `program().info.emulation` says. Compile and link errors are thrown here, as ShaderError.
   */
  setStages(files: readonly ShaderFile[] | null): void {
    this.programs.setStages(files, this.mode);
  }

  /** Links (or returns) the program for a mode, overlay and number of lights of each kind. */
  program(
    mode: LightingMode = this.mode,
    wire = this.wireframe,
    lights: LightCounts = [0, 0, 0],
    maps = 0,
  ): GPUProgram {
    return this.programs.get(this.programs.variant(mode, wire, lights, maps)).program;
  }

  /** Compiles the programs for the given modes side by side (KHR_parallel_shader_compile) without blocking the page. */
  async compile(
    modes: readonly LightingMode[] = LIGHTING_MODES,
    o: { wireframe?: boolean; lights?: LightCounts; maps?: number } = {},
  ): Promise<void> {
    await this.programs.compile(modes, { ...o, wireframe: o.wireframe ?? this.wireframe });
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
    if (this.last && target instanceof Node && target === this.last.scene) {
      this.last = null;
      // The shadow map goes with the scene it was drawn for; the next one makes its own.
      this.shadowTarget?.dispose();
      this.shadowTarget = null;
    }
    return this.resources.release(target);
  }

  /** The frame's draw list, each item with its program; programs made here go to `fresh` unchecked. */
  private collect(scene: Scene, camera: Camera, width: number, height: number, fresh: GPUProgram[]) {
    const { frustumCulling, mode, wireframe, mergeInstances, resources, programs } = this;
    const skinning = { skinning: this.deformed, skinningPath: this.skinning };
    // Shadows darken the per-fragment modes' lights, drawn with the mode's own shaders.
    if (this.shadows && !this.shadowMaps && !this.warnedShadows) {
      this.warnedShadows = true;
      this.ctx.warn("shadows need the shadowMaps option (import { shadowMaps } from 'valo'); drawn without them.");
    }
    const shadows =
      this.shadows && this.shadowMaps && perFragment(mode) && programs.stages === null
        ? { size: this.shadowMapSize, plan: this.shadowMaps.plan }
        : null;
    const o = { frustumCulling, mode, wireframe, mergeInstances, resources, programs, fresh, shadows, ...skinning };
    return collectDraws(scene, camera, width, height, o);
  }

  private cull(items: readonly DrawItem[], camera: Camera, w: number, h: number, target?: Framebuffer): void {
    const enabled = this.cpuCulling && !this.wireframe && this.programs.stages === null;
    // Samples a pixel of where the frame is drawn; 0 for a multisampled canvas, whose count is the browser's.
    const own = target ? target.samples : this.canvasMultisampled ? 0 : 1;
    // WebGL2 devices all have MSAA_SAMPLES (MAX_SAMPLES is at least 4).
    const samples = this.antialias && own === 1 ? MSAA_SAMPLES : own;
    const view = { camera, width: w, height: h, samples };
    this.draws.mergeView = cullOnCPU(items, view, this.draws.facing, this.draws.merged, enabled);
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
    const fresh: GPUProgram[] = [];
    const { items, transparent } = this.collect(scene, camera, width, height, fresh);
    // The page gets a turn between each step, so none of them adds to another's task.
    const turn = () => new Promise((r) => setTimeout(r, 0));
    const lost = () => this.ctx.isLost;
    await turn();
    if (lost()) return;
    // Culled index lists are made while the driver compiles, then colour maps to compress.
    this.cull([...items, ...transparent], camera, width, height, target);
    await turn();
    await this.resources.encodeMaps(scene);
    if (lost()) return;
    await Promise.all(fresh.map((p) => p.ready()));
    // A program lost while it compiled is checked by the first render after the restore.
    if (lost()) return;
    for (const p of fresh) this.programs.finish(p);
    await turn();
    if (lost()) return;
    // Merged copies, as the first render would make them.
    for (const item of items) if (item.instances && item.merge) mergedCopies(this.draws, item);
  }

  render(scene: Scene, camera: Camera, target?: Framebuffer): void {
    this.resources.sweep();
    this.last = { scene, camera, target };
    const ctx = this.ctx;
    if (ctx.isLost) return;
    resetStats(ctx.stats);
    const width = target ? target.width : this.canvas.width;
    const height = target ? target.height : this.canvas.height;
    const fresh: GPUProgram[] = [];
    const list = this.collect(scene, camera, width, height, fresh);
    for (const p of fresh) this.programs.finish(p);
    sortDraws(list);
    const { items, transparent } = list;
    const drawn = [...items, ...transparent];
    this.cull(drawn, camera, width, height, target);

    const shadow = list.shadow;
    if (shadow && this.shadowMaps) {
      const map = (this.shadowTarget = this.shadowMaps.map(ctx, this.shadowTarget, this.shadowMapSize));
      this.shadowMaps.draw(ctx, {
        map,
        block: this.shadowBlock,
        data: this.shadowData,
        binding: FRAME_BINDING,
        plan: shadow,
        casters: list.casters,
        draw: (item) => drawDepth(this.draws, item),
      });
    }
    this.draws.shadowMap = shadow ? this.shadowTarget!.depthMap : null;
    const { dropped } = packFrame(this.frameData, camera, list.lights, {
      srgbOutput: this.srgbOutput,
      wireframeColor: this.wireframeColor,
      wireframeWidth: this.wireframeWidth,
      viewport: [width, height],
      ...(shadow ? { shadow: { matrix: shadow.matrix, params: shadow.params } } : {}),
    });
    if (dropped && !this.warnedLights) {
      this.warnedLights = true;
      ctx.warn(
        `the scene has more lights of one kind than the ${MAX_LIGHTS} the shaders take; ${dropped} were left out.`,
      );
    }
    this.frameBuffer.updateIfChanged(this.frameData);
    const drawTarget = this.drawTarget(target, width, height);
    beginFrame(ctx, this.frameBuffer, FRAME_BINDING, {
      target: drawTarget,
      width,
      height,
      background: this.background,
    });
    const paths = { stages: this.programs.stages !== null, wireframe: this.wireframe };
    for (const item of items) drawItem(this.draws, item, drawPathOf(item, paths));
    const clip = shadow && this.shadowMaps?.clip;
    if (transparent.length)
      transparentDraws(ctx, () =>
        transparent.forEach((item) => {
          // A flat shadow catcher is drawn only within its shadow's footprint (shadows.ts).
          if (clip) clip(ctx, shadow, camera.viewProjection, item, width, height);
          drawItem(this.draws, item, drawPathOf(item, paths));
        }),
      );
    ctx.state.enable('scissorTest', false);
    if (drawTarget !== target) drawTarget!.resolve(target ?? null);
    this.stats = {
      ...ctx.stats,
      objects: drawn.reduce((n, d) => n + (d.instances?.length ?? 1), 0),
      culled: list.culled,
      cpuCulled: this.draws.facing.dropped + this.draws.merged.dropped,
    };
    this.records = drawn.map((d) => drawRecord(d, ctx.gl.UNSIGNED_INT));
  }

  /** Where the frame is drawn: a multisampled target to resolve into `target` when antialiasing, else `target`. */
  private drawTarget(target: Framebuffer | undefined, width: number, height: number): Framebuffer | undefined {
    if (!this.antialias || (target ? target.samples > 1 : this.canvasMultisampled)) return target;
    if (!this.msaa) this.msaa = new Framebuffer(this.ctx, { width, height, samples: MSAA_SAMPLES });
    else this.msaa.resize(width, height);
    // A device without multisampling (MAX_SAMPLES 1) draws the frame plainly.
    return this.msaa.samples > 1 ? this.msaa : target;
  }

  /** The draws of the last frame, in the order they were issued. */
  drawList(): readonly DrawRecord[] {
    return this.records;
  }

  /** Reads the last frame as RGBA8, top row first, from `target` or the canvas. Call right after render(). */
  readPixels(target?: Framebuffer): Uint8Array {
    if (target) return target.readPixels();
    this.ctx.state.bindFramebuffer(this.ctx.gl.READ_FRAMEBUFFER, null);
    return readPixels(this.ctx, 0, 0, this.canvas.width, this.canvas.height);
  }

  dispose(): void {
    this.msaa?.dispose();
    this.msaa = null;
    this.shadowTarget?.dispose();
    this.shadowTarget = null;
    this.draws.batches.clear();
    this.draws.merged.clear();
    this.draws.facing.clear();
    this.ctx.dispose();
    this.programs.clear();
    this.resources.clear();
  }
}

// The gl engine: the same renders as the viewer page's (web/main.ts, renderJob), drawn in this
// Node process on headless-gl (valo/node). Files load through the FBX bridge in-process and
// textures through the Node decoders; the scene gets the viewer's lights, framing and grid
// (src/scene/staging.ts), so a frame matches the Chromium engine's.
import { readFile } from 'node:fs/promises';
import { basename, join } from 'node:path';
import { ShaderError, ValoError } from '../errors.js';
import { FBXLoadError, type LoadResult } from '../fbx/index.js';
import type { ShaderFile } from '../gl/shader-source.js';
import { DEFAULT_VIEW_MODE, LIGHTING_MODES, type LightingMode } from '../render/modes.js';
import { AnimationPlayer } from '../scene/animation-player.js';
import { Camera } from '../scene/camera.js';
import type { Node } from '../scene/node.js';
import type { Scene } from '../scene/scene.js';
import {
  applyFixedView,
  createHelpers,
  createShadowCatcher,
  frameHome,
  parseFixedView,
  withViewerLights,
} from '../scene/staging.js';
import { createProgram } from '../stages/create-program.js';
import { createNodeRenderer, encodePNG, loadFile, type NodeRenderer } from '../node/index.js';
import { viewerRoot } from './page-server.js';
import { RenderError, type RenderEngine, type SessionJob, type SessionOptions } from './session.js';

interface Shown {
  key: string;
  result: LoadResult;
  world: Scene;
  /** The grid and axes, shown where the job asks for them. */
  helpers: Node;
  player: AnimationPlayer | null;
  camera: Camera;
}

/** The viewer page's default scene, from the package's built page. */
const defaultScene = () => join(viewerRoot(), 'default', 'valo-default.fbx');

export class GLSession implements RenderEngine {
  readonly engine = 'gl';
  private shown: Shown | null = null;
  private readonly background: [number, number, number, number];
  private readonly skinning: 'gpu' | 'cpu';

  private constructor(
    private readonly node: NodeRenderer,
    private readonly timeoutMs: number,
  ) {
    this.background = [...node.renderer.background];
    this.skinning = node.renderer.skinning;
  }

  static async start(o: SessionOptions = {}): Promise<GLSession> {
    if (o.core === 'wasm')
      throw new ValoError(
        'ENGINE_OPTION',
        'the gl engine draws with the TS core; the wasm core runs in the chromium engine',
      );
    const node = createNodeRenderer({
      width: 800,
      height: 600,
      compressTextures: o.compressTextures ?? false,
      // As the viewer page: tessellation and geometry stages by emulation, where the context can.
      createProgram,
    });
    return new GLSession(node, o.timeoutMs ?? 120_000);
  }

  /** Renders one job; returns the PNG. Throws RenderError where the model cannot be shown. */
  async render(job: SessionJob): Promise<Buffer> {
    const { renderer } = this.node;
    this.node.setSize(job.width, job.height);
    const mode =
      job.mode === 'wireframe' || LIGHTING_MODES.includes(job.mode as LightingMode) ? job.mode : DEFAULT_VIEW_MODE;
    renderer.mode = mode === 'wireframe' ? DEFAULT_VIEW_MODE : (mode as LightingMode);
    renderer.wireframe = mode === 'wireframe';
    renderer.background = /^#[0-9a-f]{6}$/i.test(job.background ?? '')
      ? hexColor(job.background!)
      : [...this.background];
    renderer.skinning = job.skinning ?? this.skinning;
    renderer.antialias = job.antialias ?? true;
    renderer.shadows = job.shadows ?? false;
    if (job.shaders?.length) {
      const files: ShaderFile[] = await Promise.all(
        job.shaders.map(async (p) => ({ name: basename(p), source: await readFile(p, 'utf8') })),
      );
      try {
        renderer.setStages(files);
      } catch (e) {
        if (e instanceof ShaderError) throw new RenderError(e.message);
        throw e;
      }
    } else if (renderer.stages) renderer.setStages(null);

    const shown = await this.show(job);
    shown.helpers.visible = job.grid ?? false;
    const fixed = parseFixedView(job.camera);
    if (fixed) applyFixedView(shown.camera, fixed, shown.result.scene.bounds());
    // A clip and a time pose the scene through the player; without them it shows the pose the file stores.
    const p = shown.player;
    if (job.clip !== undefined || job.time !== undefined) {
      if (!p) throw new RenderError('the scene has no animation clips to pose');
      const c = job.clip === undefined ? p.clip : p.find(job.clip);
      if (!c)
        throw new RenderError(
          `no clip named "${job.clip}"; the scene has ${p.clips.map((x) => `"${x.name}"`).join(', ')}`,
        );
      p.play(c).pause();
      p.time = job.time ?? 0;
      p.apply();
    } else p?.stop();
    const png = encodePNG(this.node.render(shown.world, shown.camera), this.node.width, this.node.height);
    return Buffer.from(png.buffer, png.byteOffset, png.byteLength);
  }

  /** The job's scene: the one on show where it is the same, else loaded, staged and framed. */
  private async show(job: SessionJob): Promise<Shown> {
    const paths = job.paths?.length ? job.paths : job.bytes?.length ? [] : [defaultScene()];
    const key = JSON.stringify([
      paths,
      job.bytes?.map((b) => [b.name, b.data.byteLength, hashBytes(b.data)]) ?? null,
      job.limits ?? null,
    ]);
    if (this.shown?.key === key) return this.shown;
    let result: LoadResult;
    try {
      result = await loadFile(paths, {
        files: job.bytes ?? [],
        timeoutMs: this.timeoutMs,
        ...(job.limits ? { limits: job.limits } : {}),
      });
    } catch (e) {
      if (e instanceof FBXLoadError)
        throw new RenderError(
          e.message,
          e.diagnostics.map((d) => ({
            level: d.level,
            code: d.code,
            ...(d.file ? { file: d.file } : {}),
            message: d.message,
          })),
        );
      if (e instanceof ValoError) throw new RenderError(e.message);
      throw e;
    }
    // What the page's Viewer does with a loaded scene (web/viewer.ts, setContent).
    if (this.shown) this.node.renderer.release(this.shown.world);
    const world = withViewerLights(result.scene);
    const player = result.scene.clips.length ? new AnimationPlayer(result.scene, result.scene.clips) : null;
    const active = result.files.map((f) => f.info.activeClip).find(Boolean);
    if (player && active) player.clip = player.find(active) ?? player.clip;
    const helpers = createHelpers(result.scene.bounds());
    helpers.visible = false;
    world.add(helpers);
    world.add(createShadowCatcher(result.scene.bounds()));
    const camera = new Camera({ fov: 45 });
    world.updateWorldMatrix();
    frameHome(camera, result.scene.worldBounds(), job.width / Math.max(job.height, 1));
    this.shown = { key, result, world, helpers, player, camera };
    return this.shown;
  }

  async close(): Promise<void> {
    this.shown = null;
    this.node.dispose();
  }
}

function hexColor(hex: string): [number, number, number, number] {
  const v = Number.parseInt(hex.slice(1), 16);
  return [((v >> 16) & 255) / 255, ((v >> 8) & 255) / 255, (v & 255) / 255, 1];
}

/** FNV-1a, so that two jobs with the same bytes share one load. */
function hashBytes(b: Uint8Array): string {
  let h = 2166136261;
  for (let i = 0; i < b.length; i++) h = Math.imul(h ^ b[i]!, 16777619);
  return (h >>> 0).toString(16);
}

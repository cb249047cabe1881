import { vec3 } from 'gl-matrix';
import {
  AnimationPlayer,
  AmbientLight,
  Camera,
  FlyControls,
  Node,
  OrbitControls,
  Renderer,
  Scene,
  boundsCenter,
  boundsRadius,
  isEmptyBounds,
  pick,
  aimKeyLight,
  applyFixedView,
  createHelpers,
  createShadowCatcher,
  shadowMaps,
  DEFAULT_VIEW_MODE,
  frameBounds,
  frameHome,
  viewerLights,
  VIEWER_LIGHTS,
  type FixedView,
  type LightingMode,
  type Light,
  type ShaderFile,
} from 'valo';
import { type LoadResult } from 'valo/fbx';
import { createProgram } from 'valo/stages';
import { createBoneLines, type BoneLines } from './helpers';
import type { WasmCore } from './wasm-core';

export type ViewMode = LightingMode | 'wireframe';
export const VIEW_MODES: readonly ViewMode[] = [
  'three',
  'phong',
  'gouraud',
  'blinn',
  'unlit',
  'normals',
  'uv',
  'wireframe',
];

export type { FixedView };

/**
 * The viewer's model of the page: one renderer, one camera with orbit and fly controls,
 * the loaded content, viewer lights, and the grid. The page wires DOM to it.
 */
export class Viewer {
  readonly renderer: Renderer;
  readonly camera = new Camera({ fov: 45 });
  readonly orbit: OrbitControls;
  readonly fly: FlyControls;
  readonly world = new Scene('viewer');
  result: LoadResult | null = null;
  /** Plays the scene's clips, where it has any; the page's timeline drives it. */
  player: AnimationPlayer | null = null;
  private content: Scene | null = null;
  private helpers: Node | null = null;
  private readonly ambient: Node;
  private readonly key: Node;
  private fileLights = new Map<Node, Light>();
  private mode: ViewMode = DEFAULT_VIEW_MODE;
  private overlay = false;
  fixed: FixedView | null = null;

  /** The C++ twin, when the page runs ?core=wasm: it draws `canvas`; the TS renderer then draws nothing. */
  private wasm: WasmCore | null = null;
  private keyAngles: [number, number] = [VIEWER_LIGHTS.azimuth, VIEWER_LIGHTS.elevation];
  private ambientLevel: number = VIEWER_LIGHTS.ambient;
  private fileLightsOn = true;

  constructor(
    readonly canvas: HTMLCanvasElement,
    o: { wasm?: WasmCore; renderCanvas?: HTMLCanvasElement; compressTextures?: boolean } = {},
  ) {
    this.wasm = o.wasm ?? null;
    this.renderer = new Renderer(o.renderCanvas ?? canvas, {
      preserveDrawingBuffer: true,
      // Multisampled (MSAA_SAMPLES), resolved into the canvas; ?antialias=0 and a job's antialias: false turn it off.
      antialias: true,
      mode: DEFAULT_VIEW_MODE,
      shadowMaps,
      compressTextures: o.compressTextures ?? false,
      // The shader lab runs tessellation and geometry stages by emulation.
      createProgram,
    });
    this.orbit = new OrbitControls(this.camera, canvas, { keyTarget: window });
    this.fly = new FlyControls(this.camera, canvas, { keyTarget: window });
    this.fly.enabled = false;
    ({ ambient: this.ambient, key: this.key } = viewerLights());
    this.world.add(this.ambient);
    this.world.add(this.key);
  }

  /** Shows a loaded scene in place of the current one, and frames it. */
  setContent(result: LoadResult): void {
    // The scene this one replaces gives its GPU memory back. A failed load never gets here,
    // so the scene on screen stays as it was.
    if (this.content) {
      this.world.remove(this.content);
      this.renderer.release(this.content);
    }
    if (this.helpers) {
      this.world.remove(this.helpers);
      this.renderer.release(this.helpers);
    }
    this.result = result;
    this.content = result.scene;
    // The clip the file names active (else the first), ready at its start and not yet playing.
    this.player = result.scene.clips.length ? new AnimationPlayer(result.scene, result.scene.clips) : null;
    const active = result.files.map((f) => f.info.activeClip).find(Boolean);
    if (this.player && active) this.player.clip = this.player.find(active) ?? this.player.clip;
    this.world.add(result.scene);
    if (this.wasm) {
      this.wasm.load(
        result.scene,
        result.files.map((f) => f.file).join(', ') || 'scene',
        this.canvas.width,
        this.canvas.height,
      );
    }
    this.fileLights.clear();
    result.scene.traverse((n) => {
      if (n.light) this.fileLights.set(n, n.light);
    });
    // A new scene keeps the page's choice of lights.
    this.setFileLights(this.fileLightsOn);
    const helpersOn = this.helpersWanted;
    this.helpers = createHelpers(result.scene.bounds());
    this.helpers.visible = helpersOn;
    this.world.add(this.helpers);
    // The ground for the key light's shadows, drawn while the renderer draws shadows.
    if (this.catcher) {
      this.world.remove(this.catcher);
      this.renderer.release(this.catcher);
    }
    this.catcher = createShadowCatcher(result.scene.bounds());
    this.world.add(this.catcher);
    // The bones of the scene this one replaced go with it; the new scene's show if wanted.
    this.setBonesVisible(this.bonesWanted);
    this.home();
  }

  private helpersWanted = true;
  private catcher: Node | null = null;
  private bones: BoneLines | null = null;
  private bonesWanted = false;

  /** Bones as lines (and the skinned meshes faded to show them), or not. */
  setBonesVisible(on: boolean): void {
    this.bonesWanted = on;
    if (this.bones) {
      this.world.remove(this.bones.node);
      this.renderer.release(this.bones.node);
      this.bones.dispose();
      this.bones = null;
    }
    if (on && this.content) {
      this.bones = createBoneLines(this.content);
      this.world.add(this.bones.node);
    }
  }

  get bonesVisible(): boolean {
    return this.bonesWanted;
  }

  setHelpersVisible(on: boolean): void {
    this.helpersWanted = on;
    if (this.helpers) this.helpers.visible = on;
  }

  /** The fixed view if one was given, else a fit of the whole scene. */
  home(): void {
    if (this.fixed) return applyFixedView(this.camera, this.fixed, this.content ? this.content.bounds() : null);
    this.world.updateWorldMatrix();
    const b = this.content ? this.content.worldBounds() : null;
    // The fit depends on the aspect; take it from the canvas, not from the last frame drawn.
    frameHome(this.camera, b, this.aspect);
    if (b && !isEmptyBounds(b)) this.fly.speed = Math.max(boundsRadius(b), 1e-3);
  }

  private get aspect(): number {
    return this.canvas.width / Math.max(this.canvas.height, 1);
  }

  /** Fits the camera to a node's world bounds. */
  frameNode(node: Node | null): void {
    if (!node) return;
    this.world.updateWorldMatrix();
    const b = node.worldBounds();
    if (isEmptyBounds(b)) return;
    frameBounds(this.camera, b, this.aspect);
    this.fly.speed = Math.max(boundsRadius(b), 1e-3);
  }

  setMode(mode: ViewMode): void {
    this.mode = mode;
    this.renderer.mode = mode === 'wireframe' ? DEFAULT_VIEW_MODE : mode;
    this.renderer.wireframe = mode === 'wireframe' || this.overlay;
  }

  /** The user's (or an example's) stage files in place of the mode's shaders; null goes back. Throws ShaderError. */
  setStages(files: readonly ShaderFile[] | null): void {
    this.renderer.setStages(files);
  }

  getMode(): ViewMode {
    return this.mode;
  }

  setOverlay(on: boolean): void {
    this.overlay = on;
    this.renderer.wireframe = this.mode === 'wireframe' || on;
  }

  setAmbient(level: number): void {
    this.ambientLevel = level;
    (this.ambient.light as AmbientLight).intensity = level;
  }

  /** Key light from an azimuth and elevation in degrees, in view of the camera's target. */
  setKeyLight(azimuth: number, elevation: number): void {
    this.keyAngles = [azimuth, elevation];
    aimKeyLight(this.key, azimuth, elevation);
  }

  /** Which core draws: `ts`, or `wasm` (the C++ twin). */
  get core(): 'ts' | 'wasm' {
    return this.wasm ? 'wasm' : 'ts';
  }

  /** Draw calls, triangles and GPU bytes of the last frame, from whichever core drew it. */
  frameStats(): { drawCalls: number; triangles: number; gpuBytes: number } {
    if (this.wasm) return this.wasm.stats();
    // The meshes' triangles in view, as the wasm core counts them: those culled on the CPU
    // for a software rasteriser would not have shown anyway.
    const s = this.renderer.stats;
    return { drawCalls: s.drawCalls, triangles: s.triangles + s.cpuCulled, gpuBytes: this.renderer.gpuBytes() };
  }

  setFileLights(on: boolean): void {
    this.fileLightsOn = on;
    for (const [node, light] of this.fileLights) node.light = on ? light : undefined;
  }

  setFly(on: boolean): void {
    this.fly.enabled = on;
    this.orbit.enabled = !on;
  }

  /** Cameras the file brought, for the camera menu. */
  fileCameras(): Node[] {
    const out: Node[] = [];
    this.content?.traverse((n) => void (n.camera && out.push(n)));
    return out;
  }

  /** Looks through a file camera: its world position, looking down its local -Z. */
  useFileCamera(node: Node): void {
    this.world.updateWorldMatrix();
    const w = node.worldMatrix;
    const eye = vec3.fromValues(w[12]!, w[13]!, w[14]!);
    const forward = vec3.normalize(vec3.create(), vec3.fromValues(-w[8]!, -w[9]!, -w[10]!));
    const up = vec3.normalize(vec3.create(), vec3.fromValues(w[4]!, w[5]!, w[6]!));
    const b = this.content?.bounds();
    const dist = b && !isEmptyBounds(b) ? Math.max(vec3.distance(eye, boundsCenter(b)), 1e-3) : 1;
    this.camera.fov = node.camera!.fov;
    this.camera.lookAt(eye, vec3.scaleAndAdd(vec3.create(), eye, forward, dist), up);
    const r = b && !isEmptyBounds(b) ? boundsRadius(b) : 10;
    this.camera.near = Math.max(r * 1e-3, 1e-4);
    this.camera.far = dist + r * 4;
    this.camera.update();
  }

  /** Double-click: move the orbit target to the surface point under the cursor. */
  focusAt(clientX: number, clientY: number): boolean {
    if (!this.content) return false;
    const rect = this.canvas.getBoundingClientRect();
    const ray = this.camera.screenRay(clientX - rect.left, clientY - rect.top, rect.width, rect.height);
    const hit = pick(this.content, ray);
    if (!hit) return false;
    const offset = vec3.subtract(vec3.create(), this.camera.position, this.camera.target);
    vec3.scale(offset, offset, 0.6);
    this.camera.lookAt(vec3.add(vec3.create(), hit.point, offset), hit.point);
    return true;
  }

  /** Advances controls and the playing clip, and draws; returns CPU milliseconds spent on the frame. */
  frame(dt: number): number {
    if (this.fly.enabled) this.fly.update(dt);
    else this.orbit.update();
    const t0 = performance.now();
    if (this.player?.playing) this.player.update(dt);
    this.bones?.update();
    if (this.wasm) {
      // The twin makes its own matrices from these, with the same maths as the TS core.
      this.camera.aspect = this.canvas.width / Math.max(this.canvas.height, 1);
      this.camera.update();
      this.wasm.render(
        {
          camera: this.camera,
          mode: this.mode,
          overlay: this.overlay,
          background: this.renderer.background,
          ambient: this.ambientLevel,
          keyAzimuth: this.keyAngles[0],
          keyElevation: this.keyAngles[1],
          fileLights: this.fileLightsOn,
          antialias: this.renderer.antialias,
          shadows: this.renderer.shadows,
          pose:
            this.player?.posed && this.player.clip
              ? { clip: this.player.clips.indexOf(this.player.clip), time: this.player.time }
              : null,
        },
        this.canvas.width,
        this.canvas.height,
      );
    } else {
      this.renderer.render(this.world, this.camera);
    }
    return performance.now() - t0;
  }
}

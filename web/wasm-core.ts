// ?core=wasm: the C++ twin, compiled by emscripten (npm run build:wasm), draws the page's
// canvas instead of the TS core. The page keeps its controls and its TS bridge: each loaded
// scene reaches the twin as the .valo bytes the bridge writes in memory, and each frame
// the twin gets the camera the controls left.
import { ValoError, type Camera, type Scene } from 'valo';
import { writeValo } from 'valo/format';

interface ValoNativeModule {
  HEAPU8: Uint8Array;
  _malloc(n: number): number;
  _free(p: number): void;
  ccall(
    name: string,
    ret: 'number' | 'string' | null,
    types: ('number' | 'string')[],
    args: (number | string)[],
  ): number | string;
}

export interface WasmFrame {
  camera: Camera;
  mode: string;
  overlay: boolean;
  background: readonly number[];
  ambient: number;
  keyAzimuth: number;
  keyElevation: number;
  fileLights: boolean;
  /** Multisample antialiasing (MSAA_SAMPLES a pixel), as the TS renderer's `antialias`. */
  antialias: boolean;
  /** The key light's shadows, as the TS renderer's `shadows`. */
  shadows: boolean;
  /** The clip pose the page's scene shows (an index into its clips, seconds from its start), or null for the stored pose. */
  pose: { clip: number; time: number } | null;
}

export class WasmCore {
  private constructor(private readonly m: ValoNativeModule) {}

  /** Loads the module and makes its WebGL2 context on `canvas` (which must have an id). */
  static async create(canvas: HTMLCanvasElement, o: { compressTextures?: boolean } = {}): Promise<WasmCore> {
    const url = new URL('/wasm/valo-native.js', location.href).href;
    let factory: (o?: object) => Promise<ValoNativeModule>;
    try {
      factory = ((await import(/* @vite-ignore */ url)) as { default: typeof factory }).default;
    } catch (e) {
      throw new ValoError(
        'WASM_MISSING',
        `the wasm core is not built (${url} did not load). Run \`npm run build:wasm\`, then reload.`,
        { cause: e },
      );
    }
    const m = await factory();
    const core = new WasmCore(m);
    if (m.ccall('valo_create', 'number', ['string', 'number'], [`#${canvas.id}`, o.compressTextures ? 1 : 0]) !== 0)
      throw core.error('WASM_CONTEXT');
    return core;
  }

  private error(code: string): ValoError {
    return new ValoError(code, `wasm core: ${String(this.m.ccall('valo_error', 'string', [], []))}`);
  }

  /** Hands the twin the scene, as .valo bytes; it frames it for the given size as the viewer does. */
  load(scene: Scene, name: string, width: number, height: number): void {
    const bytes = new Uint8Array(writeValo(scene, { source: name }));
    const p = this.m._malloc(bytes.byteLength);
    try {
      this.m.HEAPU8.set(bytes, p);
      if (
        this.m.ccall(
          'valo_load',
          'number',
          ['number', 'number', 'string', 'number', 'number'],
          [p, bytes.byteLength, name, width, height],
        ) !== 0
      ) {
        throw this.error('WASM_LOAD');
      }
    } finally {
      this.m._free(p);
    }
  }

  render(f: WasmFrame, width: number, height: number): void {
    // The twin poses its own copy of the scene; it skips this when nothing changed.
    if (this.m.ccall('valo_pose', 'number', ['number', 'number'], [f.pose?.clip ?? -1, f.pose?.time ?? 0]) !== 0)
      throw this.error('WASM_POSE');
    const c = f.camera;
    this.m.ccall('valo_set_camera', null, Array(14).fill('number') as 'number'[], [
      ...c.position,
      ...c.target,
      ...c.up,
      c.fov,
      c.near,
      c.far,
      c.projection === 'orthographic' ? 1 : 0,
      c.orthoHeight,
    ]);
    const [r, g, b] = f.background;
    const types: ('string' | 'number')[] = [
      'string',
      'number',
      'number',
      'number',
      'number',
      'number',
      'number',
      'number',
      'number',
      'number',
      'number',
    ];
    if (
      this.m.ccall('valo_set_view', 'number', types, [
        f.mode,
        f.overlay ? 1 : 0,
        r!,
        g!,
        b!,
        f.ambient,
        f.keyAzimuth,
        f.keyElevation,
        f.fileLights ? 1 : 0,
        f.antialias ? 1 : 0,
        f.shadows ? 1 : 0,
      ]) !== 0
    ) {
      throw this.error('WASM_VIEW');
    }
    if (this.m.ccall('valo_render', 'number', ['number', 'number'], [width, height]) !== 0)
      throw this.error('WASM_RENDER');
  }

  /** Draw calls, triangles and GPU bytes of the last frame. */
  stats(): { drawCalls: number; triangles: number; gpuBytes: number } {
    const s = (i: number) => Number(this.m.ccall('valo_stat', 'number', ['number'], [i]));
    return { drawCalls: s(0), triangles: s(1), gpuBytes: s(2) };
  }
}

// createScreenshotter: screenshots for people's own tests, one engine (a browser, or headless-gl) per test file.
import { writeValo } from '../format/index.js';
import type { Node } from '../scene/node.js';
import { isValoFile } from '../format/index.js';
import { startEngine } from './engines.js';
import type { SessionOptions } from './session.js';

export interface ScreenshotterOptions extends SessionOptions {
  /** The default size of each screenshot, `[width, height]` or `WIDTHxHEIGHT`. Default 640×480. */
  size?: [number, number] | string;
  /** The default background, `#rrggbb`. */
  background?: string;
}

export interface ShotOptions {
  /** `px,py,pz,tx,ty,tz,fov`, or the same as an object; framed as the viewer frames it without one. */
  camera?: string | { position: [number, number, number]; target: [number, number, number]; fov?: number };
  /** Default `three` (three.js's MeshPhongMaterial look); `wireframe` overlays edges on it. */
  mode?: 'three' | 'phong' | 'gouraud' | 'blinn' | 'unlit' | 'normals' | 'uv' | 'wireframe';
  /** The animation clip to pose, by name or part of one; the file's active clip where only `time` is given. */
  clip?: string;
  /** Seconds from the clip's start: the pose the animation player gives then. Without `clip` or `time`, the pose the file stores. */
  time?: number;
  size?: [number, number] | string;
  background?: string;
  grid?: boolean;
  /** Stage files on disk in place of the mode's shaders. */
  shaders?: string[];
  /** Where skinned meshes deform: the vertex shader, or valo's CPU reference path; the renderer's choice for the device without it. */
  skinning?: 'gpu' | 'cpu';
  /** Multisample antialiasing (MSAA_SAMPLES a pixel); default true. */
  antialias?: boolean;
  /** The key light's shadows, on the model and the ground under it; default false. */
  shadows?: boolean;
}

/** An FBX or .valo file's path, its bytes, or a scene built in code. */
export type ShotInput = string | Uint8Array | ArrayBuffer | Node;

export interface Screenshotter {
  /** Renders the input and resolves with the PNG. Throws RenderError where it cannot be shown. */
  render(input: ShotInput, options?: ShotOptions): Promise<Buffer>;
  close(): Promise<void>;
}

function parseSize(size: [number, number] | string | undefined, fallback: [number, number]): [number, number] {
  if (size === undefined) return fallback;
  const [w, h] = typeof size === 'string' ? size.split('x').map(Number) : size;
  if (!Number.isInteger(w) || !Number.isInteger(h) || w! < 1 || h! < 1 || w! > 8192 || h! > 8192)
    throw new RangeError(`size ${String(size)}: width and height are whole numbers from 1 to 8192`);
  return [w!, h!];
}

function cameraString(c: ShotOptions['camera']): string | undefined {
  if (c === undefined || typeof c === 'string') return c;
  return [...c.position, ...c.target, c.fov ?? 45].join(',');
}

/** Starts the engine (Chromium with the viewer page, or headless-gl with `engine: 'gl'`); close() ends it. */
export async function createScreenshotter(options: ScreenshotterOptions = {}): Promise<Screenshotter> {
  const session = await startEngine(options);
  const size = parseSize(options.size, [640, 480]);
  return {
    async render(input, o = {}) {
      const [width, height] = parseSize(o.size, size);
      const background = o.background ?? options.background;
      const camera = cameraString(o.camera);
      const common = {
        width,
        height,
        ...(o.mode ? { mode: o.mode } : {}),
        ...(camera ? { camera } : {}),
        ...(background ? { background } : {}),
        ...(o.grid ? { grid: true } : {}),
        ...(o.clip !== undefined ? { clip: o.clip } : {}),
        ...(o.time !== undefined ? { time: o.time } : {}),
        ...(o.shaders?.length ? { shaders: o.shaders } : {}),
        ...(o.skinning ? { skinning: o.skinning } : {}),
        ...(o.antialias !== undefined ? { antialias: o.antialias } : {}),
        ...(o.shadows ? { shadows: true } : {}),
      };
      if (typeof input === 'string') return session.render({ ...common, paths: [input] });
      if (input instanceof Uint8Array || input instanceof ArrayBuffer) {
        const data = input instanceof Uint8Array ? input : new Uint8Array(input);
        return session.render({ ...common, bytes: [{ name: isValoFile(data) ? 'scene.valo' : 'model.fbx', data }] });
      }
      // A scene built in code crosses to the page as a .valo file.
      const data = new Uint8Array(writeValo(input, { source: 'valo/testing' }));
      return session.render({ ...common, bytes: [{ name: 'scene.valo', data }] });
    },
    close: () => session.close(),
  };
}

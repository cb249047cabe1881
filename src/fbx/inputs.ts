// What a load takes and gives: the inputs (files, buffers, a zip) read into named bytes,
// the options, and the loaded files composed into one scene. The in-process load and the
// worker's client both build on it.
import { ValoError } from '../errors.js';
import { DEFAULT_LIMITS, resolveLimits, type Limits } from '../limits.js';
import type { ImageSource } from '../gl/image-source.js';
import {
  boundsRadius,
  emptyBounds,
  transformBounds,
  unionBounds,
  isEmptyBounds,
  type Bounds,
} from '../scene/bounds.js';
import { Node } from '../scene/node.js';
import { Scene } from '../scene/scene.js';
import type { Clip } from '../scene/clip.js';
import type { AnimationPoseOptions } from './animation.js';
import type { UpAxisOption } from './axes.js';
import { FBXLoadError, type Diagnostics } from './diagnostics.js';
import type { FileInfo } from './preflight.js';
import type { TextureReport } from './textures.js';
import { isZip, readZip } from './zip.js';

/** How long a load may take (LoadOptions.timeoutMs) before it is stopped. */
export const DEFAULT_TIMEOUT_MS = 120_000;

/** A file by name: what a drop, a picker, a zip or a caller in Node provides. */
export interface NamedFile {
  name: string;
  data: ArrayBuffer | Uint8Array | Blob;
}

export type LoadInput = ArrayBuffer | Uint8Array | Blob | NamedFile | readonly (Blob | NamedFile)[];

export interface LoadProgress {
  stage: 'read' | 'preflight' | 'parse' | 'convert' | 'textures' | 'done';
  /** 0..1 over the whole load. */
  fraction: number;
  file?: string;
}

export interface LoadOptions {
  onProgress?: (p: LoadProgress) => void;
  signal?: AbortSignal;
  /** Refuse inputs larger than this, in bytes (default 1 GiB): limits.inputBytes, by its older name. */
  maxBytes?: number;
  /** Budgets on the work the files may ask for (src/limits.ts); each passed one fails with `FBX_LIMIT`. */
  limits?: Partial<Limits>;
  /** Give up after this long (default 120 s). In a worker the parse is stopped outright. */
  timeoutMs?: number;
  /** `auto` (default) converts from the file's own axis system to Y-up. */
  upAxis?: UpAxisOption;
  /** Multiplies the scene on load; default 1 keeps the file's units (reported in the diagnostics). */
  unitScale?: number;
  /** Several files side by side along +X, or overlaid at their own origins (default). */
  arrange?: 'overlay' | 'side-by-side';
  /** Fetch textures by relative URL from here, on this origin only. Default: the page's address. */
  baseUrl?: string;
  /** Node: find a texture on disk. */
  resolveFile?: (path: string) => Promise<Uint8Array | null>;
  /** Decode texture images (default: where createImageBitmap exists). */
  decodeImages?: boolean;
  /** Decodes texture images where the environment has no decoder of its own (Node). */
  imageDecoder?: (bytes: Uint8Array, name: string, limits?: Limits) => Promise<ImageSource>;
  /** Browser: parse in a Web Worker (default true). */
  worker?: boolean;
  /**
   * Pose the scene as an animation stack has it at one time (stack: default the file's
   * active one; time: seconds, default the stack's start). Without it, nodes keep the
   * transforms the file stores, as three.js shows a file it does not play.
   */
  animation?: AnimationPoseOptions;
}

export interface LoadedFile {
  file: string;
  info: FileInfo;
  /** The file's root under the scene; its matrix is the axis and unit conversion. */
  root: Node;
  /** The file's animation stacks, as clips on its nodes (an AnimationPlayer plays them). */
  clips: Clip[];
  meshes: number;
  triangles: number;
  vertices: number;
  textures: TextureReport[];
  repaired: boolean;
}

export interface LoadResult {
  scene: Scene;
  diagnostics: Diagnostics;
  files: LoadedFile[];
}

export function abortError(): ValoError {
  return new ValoError('ABORTED', 'Loading was cancelled.');
}

/** A load stopped by its time-out: ValoError `FBX_TIMEOUT`, naming the files and how to allow more. */
export function timeoutError(ms: number, names: readonly string[]): ValoError {
  const seconds = ms < 10_000 ? String(Math.round(ms / 100) / 10) : String(Math.round(ms / 1000));
  return new ValoError(
    'FBX_TIMEOUT',
    `${names.join(', ') || 'input'}: loading took longer than ${seconds} s and was stopped. If the file is trusted and only large, allow it longer: timeoutMs in the API, --timeout on the command line.`,
  );
}

/** The load's limits: the defaults, `maxBytes` as inputBytes, then `limits` over them. */
export function loadLimits(options: LoadOptions): Limits {
  return resolveLimits({
    ...(options.maxBytes !== undefined ? { inputBytes: options.maxBytes } : {}),
    ...options.limits,
  });
}

/**
 * Reads every input into named byte arrays, as given: zips stay packed, for the parser to
 * open (unpackZips) where the load's time-out and cancel reach it, off the page's thread.
 */
export async function readInputs(
  input: LoadInput,
  limits: Limits = DEFAULT_LIMITS,
): Promise<{ name: string; bytes: Uint8Array }[]> {
  const list: (Blob | NamedFile | ArrayBuffer | Uint8Array)[] = Array.isArray(input)
    ? [...input]
    : [input as Blob | NamedFile];
  const out: { name: string; bytes: Uint8Array }[] = [];
  let total = 0;
  for (const item of list) {
    let name = 'model.fbx';
    let data: ArrayBuffer | Uint8Array | Blob;
    if (item instanceof ArrayBuffer || item instanceof Uint8Array) data = item;
    else if (typeof Blob !== 'undefined' && item instanceof Blob) {
      data = item;
      name = (item as File).name || name;
    } else {
      name = (item as NamedFile).name;
      data = (item as NamedFile).data;
    }
    const size = data instanceof Blob ? data.size : data.byteLength;
    total += size;
    if (total > limits.inputBytes)
      throw new FBXLoadError(
        'FBX_TOO_LARGE',
        name,
        `the input is larger than the ${Math.round(limits.inputBytes / 1048576)} MiB limit (inputBytes). Raise limits.inputBytes (or maxBytes) to load it.`,
      );
    const bytes =
      data instanceof Blob
        ? new Uint8Array(await data.arrayBuffer())
        : data instanceof Uint8Array
          ? data
          : new Uint8Array(data);
    out.push({ name, bytes });
  }
  return out;
}

/** Each zip among the inputs replaced by its files (src/fbx/zip.ts), held to the limits. */
export function unpackZips(
  inputs: { name: string; bytes: Uint8Array }[],
  limits: Limits,
): { name: string; bytes: Uint8Array }[] {
  const out: { name: string; bytes: Uint8Array }[] = [];
  for (const f of inputs) {
    if (/\.zip$/i.test(f.name) || isZip(f.bytes)) out.push(...readZip(f.bytes, f.name, limits));
    else out.push(f);
  }
  return out;
}

/** Composes loaded files into one scene, overlaid or side by side. */
export function compose(files: LoadedFile[], arrange: LoadOptions['arrange'] = 'overlay'): Scene {
  const scene = new Scene(files.length === 1 ? files[0]!.file : 'scene');
  let cursor = 0;
  for (const f of files) {
    if (arrange === 'side-by-side' && files.length > 1) {
      const b = fileBounds(f.root);
      if (!isEmptyBounds(b)) {
        const width = b.max[0]! - b.min[0]!;
        const gap = Math.max(boundsRadius(b) * 0.2, 1e-3);
        const shift = cursor - b.min[0]!;
        const holder = new Node({ name: `${f.file} (placed)`, position: [shift, 0, 0] });
        holder.add(f.root);
        scene.add(holder);
        cursor += width + gap;
        continue;
      }
    }
    scene.add(f.root);
  }
  scene.clips = files.flatMap((f) => f.clips);
  return scene;
}

function fileBounds(root: Node): Bounds {
  root.updateWorldMatrix();
  const b = emptyBounds();
  root.traverse((n) => {
    if (n.mesh) unionBounds(b, transformBounds(n.mesh.geometry.bounds, n.worldMatrix));
  });
  return b;
}

// What a load takes and gives: the inputs (files, buffers, a zip) read into named bytes,
// the options, and the loaded files composed into one scene. The in-process load and the
// worker's client both build on it.
import { unzipSync } from 'fflate';
import { ValoError } from '../errors.js';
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
  /** Refuse inputs larger than this, in bytes (default 1 GiB). */
  maxBytes?: number;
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
  imageDecoder?: (bytes: Uint8Array, name: string) => Promise<ImageSource>;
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

const DEFAULT_MAX_BYTES = 1 << 30;
export function abortError(): ValoError {
  return new ValoError('ABORTED', 'Loading was cancelled.');
}

/** Reads every input into named byte arrays, unpacking zips. */
export async function readInputs(
  input: LoadInput,
  maxBytes = DEFAULT_MAX_BYTES,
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
    if (total > maxBytes)
      throw new FBXLoadError(
        'FBX_TOO_LARGE',
        name,
        `the input is larger than the ${Math.round(maxBytes / 1048576)} MiB limit. Raise maxBytes to load it.`,
      );
    const bytes =
      data instanceof Blob
        ? new Uint8Array(await data.arrayBuffer())
        : data instanceof Uint8Array
          ? data
          : new Uint8Array(data);
    if (/\.zip$/i.test(name) || (bytes[0] === 0x50 && bytes[1] === 0x4b && bytes[2] === 0x03 && bytes[3] === 0x04)) {
      let entries: Record<string, Uint8Array>;
      try {
        entries = unzipSync(bytes, {
          filter: (f) => !f.name.endsWith('/') && !f.name.startsWith('__MACOSX/') && f.originalSize <= maxBytes,
        });
      } catch (e) {
        throw new FBXLoadError(
          'ZIP_DAMAGED',
          name,
          `the zip archive could not be read (${(e as Error).message}).`,
          [],
          { cause: e },
        );
      }
      for (const [entry, content] of Object.entries(entries)) {
        total += content.byteLength;
        if (total > maxBytes)
          throw new FBXLoadError(
            'FBX_TOO_LARGE',
            name,
            `the zip unpacks to more than the ${Math.round(maxBytes / 1048576)} MiB limit.`,
          );
        out.push({ name: entry, bytes: content });
      }
    } else out.push({ name, bytes });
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

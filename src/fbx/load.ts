import { unzipSync } from 'fflate';
import { ValoError } from '../errors.js';
import type { ImageSource } from '../gl/image.js';
import { boundsRadius, emptyBounds, transformBounds, unionBounds, isEmptyBounds, type Bounds } from '../scene/bounds.js';
import { Node } from '../scene/node.js';
import { Scene } from '../scene/scene.js';
import { axisConversion, describeAxes, effectiveAxes, Y_UP, type UpAxisOption } from './axes.js';
import { convertObject3D } from './convert.js';
import { Diagnostics, FBXLoadError, type Diagnostic } from './diagnostics.js';
import { writeFBXBinary } from './fbx-writer.js';
import { runFBXLoader, type FBXLoaderRun } from './fbxloader.js';
import { loaderBytes } from './loader-bytes.js';
import { baseName, checkArrays, preflight, type FileInfo, type PreflightResult } from './preflight.js';
import { animationPose, type AnimationPoseOptions } from './animation.js';
import { skinDeformers } from './skin.js';
import { resolveTextures, type TextureReport } from './textures.js';
import { blendShapeWeights, geometryLookup, modelTransformInfo } from './transform.js';
import { isValoFile, readValo } from '../format/valo-file.js';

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
const DEFAULT_TIMEOUT = 120_000;

export function abortError(): ValoError {
  return new ValoError('ABORTED', 'Loading was cancelled.');
}

/** Reads every input into named byte arrays, unpacking zips. */
export async function readInputs(input: LoadInput, maxBytes = DEFAULT_MAX_BYTES): Promise<{ name: string; bytes: Uint8Array }[]> {
  const list: (Blob | NamedFile | ArrayBuffer | Uint8Array)[] = Array.isArray(input) ? [...input] : [input as Blob | NamedFile];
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
    if (total > maxBytes) throw new FBXLoadError('FBX_TOO_LARGE', name, `the input is larger than the ${Math.round(maxBytes / 1048576)} MiB limit. Raise maxBytes to load it.`);
    const bytes = data instanceof Blob ? new Uint8Array(await data.arrayBuffer()) : data instanceof Uint8Array ? data : new Uint8Array(data);
    if (/\.zip$/i.test(name) || (bytes[0] === 0x50 && bytes[1] === 0x4b && bytes[2] === 0x03 && bytes[3] === 0x04)) {
      let entries: Record<string, Uint8Array>;
      try {
        entries = unzipSync(bytes, { filter: (f) => !f.name.endsWith('/') && !f.name.startsWith('__MACOSX/') && f.originalSize <= maxBytes });
      } catch (e) {
        throw new FBXLoadError('ZIP_DAMAGED', name, `the zip archive could not be read (${(e as Error).message}).`, [], { cause: e });
      }
      for (const [entry, content] of Object.entries(entries)) {
        total += content.byteLength;
        if (total > maxBytes) throw new FBXLoadError('FBX_TOO_LARGE', name, `the zip unpacks to more than the ${Math.round(maxBytes / 1048576)} MiB limit.`);
        out.push({ name: entry, bytes: content });
      }
    } else out.push({ name, bytes });
  }
  return out;
}

export interface ParseContext {
  /** Images given with the model, by lower-case base name. */
  files: Map<string, Uint8Array>;
  options: LoadOptions;
  diagnostics: Diagnostics;
  /** Throws if the load was cancelled or ran out of time. */
  check: () => void;
}

/** One FBX file: preflight, FBXLoader, conversion and textures. Runs in the worker or in Node. */
export async function parseFBXFile(bytes: Uint8Array, file: string, ctx: ParseContext): Promise<LoadedFile> {
  const d = new Diagnostics();
  const pre = preflight(bytes, file);
  d.merge(pre.diagnostics);
  ctx.check();
  const info = pre.info;
  let run: FBXLoaderRun;
  try {
    run = runFBXLoader(await forLoader(pre));
  } catch (first) {
    checkArrays(pre, file);
    if (pre.repaired || pre.info.format === 'ascii') throw loaderError(file, first, d.entries);
    // FBXLoader misreads some valid binary layouts that our reader handles; hand it our rewrite.
    try {
      const rewritten = writeFBXBinary(pre.tree.nodes, 7400, { compress: false });
      run = runFBXLoader(rewritten.buffer as ArrayBuffer);
      d.info('FBX_REWRITTEN', file, `FBXLoader could not read the file as stored (${(first as Error).message}); it read valo's rewrite of it.`);
    } catch (second) {
      throw loaderError(file, second, d.entries);
    }
  }
  ctx.check();
  try {
    reportLoaderWarnings(run.warnings, file, d);
    const pose = ctx.options.animation ? animationPose(pre.tree, ctx.options.animation) : null;
    if (ctx.options.animation) {
      if (pose) d.info('FBX_ANIMATION_POSE', file, `posed at ${pose.time.toFixed(4)} s of animation stack "${pose.stack}" (${pose.models.size} animated model(s)).`);
      else d.warn('FBX_ANIMATION_POSE', file, `no animation stack${ctx.options.animation.stack !== undefined ? ` named "${ctx.options.animation.stack}"` : ''}; the stored pose is shown.`);
    }
    const { root, textures, stats } = convertObject3D(run.group, { file, diagnostics: d, geometries: pre.geometries, models: modelTransformInfo(pre.tree), skins: skinDeformers(pre.tree), morphWeights: blendShapeWeights(pre.tree),
      geometryNode: geometryLookup(pre.tree),
      exporter: info.exporter,
      ...(pose ? { animated: pose.models } : {}),
    });
    // The arrays valo reads for itself are read: the rest of the prepared file can go.
    pre.tree.inflated.clear();
    ctx.check();
    const axes = effectiveAxes(info.axes, ctx.options.upAxis ?? 'auto');
    root.name = file;
    root.matrix = axisConversion(axes, ctx.options.unitScale ?? 1);
    d.info(
      'FBX_AXES',
      file,
      `axes ${describeAxes(info.axes)}${info.axes.defaulted ? ' (not stated; FBX default)' : ''}${ctx.options.upAxis && ctx.options.upAxis !== 'auto' ? `; treated as ${ctx.options.upAxis.toUpperCase()}-up by option` : ''}; shown Y-up.`,
    );
    d.info('FBX_UNITS', file, `1 file unit = ${info.unitScale} cm${ctx.options.unitScale && ctx.options.unitScale !== 1 ? `; scaled by ${ctx.options.unitScale}` : ''}.`);
    const reports = await resolveTextures(
      textures,
      {
        files: ctx.files,
        embedded: pre.embedded,
        blobs: run.blobs,
        ...(ctx.options.baseUrl ? { baseUrl: ctx.options.baseUrl } : {}),
        ...(ctx.options.resolveFile ? { resolveFile: ctx.options.resolveFile } : {}),
        decode: ctx.options.decodeImages ?? (typeof createImageBitmap === 'function' || !!ctx.options.imageDecoder),
        ...(ctx.options.imageDecoder ? { decoder: ctx.options.imageDecoder } : {}),
      },
      file,
      d,
    );
    ctx.diagnostics.merge(d);
    return { file, info, root, ...stats, textures: reports, repaired: pre.repaired };
  } catch (e) {
    // A damaged array valo read for itself (skins, curves) is reported as the damage it is.
    if (!(e instanceof FBXLoadError)) checkArrays(pre, file);
    throw e;
  } finally {
    run.release();
  }
}

/** The bytes FBXLoader parses (src/fbx/loader-bytes.ts); the arrays inflated for it go to the preflight tree too, where its offsets are theirs. */
async function forLoader(pre: PreflightResult): Promise<ArrayBuffer> {
  const prepared = await loaderBytes(pre.bytes);
  if (!prepared) return pre.bytes;
  if (pre.layoutAsRead) for (const [at, raw] of prepared.arrays) pre.tree.inflated.set(at, raw);
  return prepared.bytes;
}

function loaderError(file: string, e: unknown, diagnostics: Diagnostic[]): FBXLoadError {
  const message = e instanceof Error ? e.message : String(e);
  return new FBXLoadError(
    'FBX_PARSE',
    file,
    `FBXLoader could not read this file (${message.replace(/^THREE\.FBXLoader: /, '')}). It may be damaged or use a feature FBXLoader lacks; re-export it as binary FBX 7.x.`,
    diagnostics,
    { cause: e },
  );
}

function reportLoaderWarnings(warnings: string[], file: string, d: Diagnostics): void {
  const seen = new Map<string, number>();
  for (const w of warnings) seen.set(w, (seen.get(w) ?? 0) + 1);
  for (const [w, n] of seen) {
    const times = n > 1 ? ` (${n} times)` : '';
    if (/more than 4 skinning weights/.test(w)) d.warn('FBX_SKIN_INFLUENCES', file, `some vertices have more than 4 bone influences; the smallest were dropped${times}.`);
    else if (/Z-UP/.test(w)) continue;
    else d.info('FBX_LOADER_WARNING', file, `${w.replace(/^THREE\.FBXLoader: /, '').replace(/^FBXLoader: /, '')}${times}`);
  }
}

/** A .valo file: already converted, so no preflight, parser or texture search. */
function loadValoFile(bytes: Uint8Array, file: string, d: Diagnostics): LoadedFile {
  let scene: Scene;
  try {
    scene = readValo(bytes, file).scene;
  } catch (e) {
    throw new FBXLoadError((e as ValoError).code ?? 'VALO_DAMAGED', file, (e as Error).message.replace(`${file}: `, ''), d.entries, { cause: e });
  }
  const root = new Node({ name: file });
  root.matrix = scene.matrix;
  for (const c of [...scene.children]) root.add(c);
  if (scene.mesh) root.mesh = scene.mesh;
  let meshes = 0, triangles = 0, vertices = 0;
  root.traverse((n) => {
    if (!n.mesh) return;
    meshes++;
    triangles += n.mesh.geometry.triangleCount;
    vertices += n.mesh.geometry.vertexCount;
  });
  d.info('VALO_FILE', file, `.valo scene: ${meshes} meshes, ${triangles} triangles.`);
  const info: FileInfo = { file, format: 'valo', version: 1, exporter: 'valo', axes: Y_UP, unitScale: 1 };
  return { file, info, root, meshes, triangles, vertices, textures: [], repaired: false };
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

/** Loads in this thread: Node, or a browser caller that asked for no worker. */
export async function loadInProcess(input: LoadInput, options: LoadOptions = {}): Promise<LoadResult> {
  const started = Date.now();
  const timeout = options.timeoutMs ?? DEFAULT_TIMEOUT;
  const diagnostics = new Diagnostics();
  const check = () => {
    if (options.signal?.aborted) throw abortError();
    if (Date.now() - started > timeout) throw new ValoError('FBX_TIMEOUT', `Loading took longer than ${Math.round(timeout / 1000)} s and was stopped.`);
  };
  const progress = (p: LoadProgress) => options.onProgress?.(p);
  check();
  progress({ stage: 'read', fraction: 0 });
  const inputs = await readInputs(input, options.maxBytes);
  const valo = inputs.filter((f) => isValoFile(f.bytes));
  if (valo.length) {
    const loaded = valo.map((f) => loadValoFile(f.bytes, f.name, diagnostics));
    progress({ stage: 'done', fraction: 1 });
    return { scene: compose(loaded, options.arrange), diagnostics, files: loaded };
  }
  const models = inputs.filter((f) => /\.fbx$/i.test(f.name));
  if (!models.length && inputs.length === 1) models.push(inputs[0]!); // a lone buffer or odd name: try it
  if (!models.length) throw new FBXLoadError('FBX_NONE', inputs.map((f) => f.name).join(', ') || 'input', 'no .fbx file among the given files.');
  const files = new Map<string, Uint8Array>();
  for (const f of inputs) if (!models.includes(f)) files.set(baseName(f.name).toLowerCase(), f.bytes);
  const loaded: LoadedFile[] = [];
  for (const [i, m] of models.entries()) {
    progress({ stage: 'parse', fraction: (i + 0.1) / models.length, file: m.name });
    loaded.push(await parseFBXFile(m.bytes, m.name, { files, options, diagnostics, check }));
    check();
  }
  progress({ stage: 'done', fraction: 1 });
  return { scene: compose(loaded, options.arrange), diagnostics, files: loaded };
}

/**
 * Loads FBX files into a valo Scene, with a Diagnostics report. In a browser the parse runs
 * in a Web Worker (the page never freezes; cancelling or a time-out stops it at once); in
 * Node it runs in-process. Accepts an ArrayBuffer, a File, several files (textures beside
 * the model), or a .zip. Throws FBXLoadError (or ValoError `ABORTED`, `FBX_TIMEOUT`).
 */
export async function loadFBX(input: LoadInput, options: LoadOptions = {}): Promise<LoadResult> {
  const browser = typeof window !== 'undefined' && typeof Worker !== 'undefined';
  // .valo needs no parsing beyond its JSON: read it here and skip the worker round trip.
  if (browser && options.worker !== false && !(await isValoInput(input))) {
    const { loadInWorker } = await import('./worker-client.js');
    return loadInWorker(input, options);
  }
  return loadInProcess(input, options);
}

async function isValoInput(input: LoadInput): Promise<boolean> {
  const list = Array.isArray(input) ? input : [input];
  for (const item of list as (Blob | NamedFile | ArrayBuffer | Uint8Array)[]) {
    const data = item instanceof ArrayBuffer || item instanceof Uint8Array || item instanceof Blob ? item : item.data;
    const head = data instanceof Blob ? new Uint8Array(await data.slice(0, 8).arrayBuffer()) : data instanceof Uint8Array ? data : new Uint8Array(data, 0, Math.min(8, data.byteLength));
    if (isValoFile(head)) return true;
  }
  return false;
}

// The parse in this thread: each FBX file through preflight, FBXLoader and conversion, or a
// .valo file read as it is. The worker runs it (worker.ts); Node and tests may call it directly.
import { axisConversion, describeAxes, effectiveAxes } from './axes.js';
import { convertObject3D } from './convert.js';
import { Diagnostics, FBXLoadError, type Diagnostic } from './diagnostics.js';
import { runFBXLoader, type FBXLoaderRun } from './fbxloader.js';
import { loaderBytes } from './loader-bytes.js';
import { FBXFormatError, inflateAll } from './fbx-tree.js';
import { loaderTree } from './loader-tree.js';
import type { FBXTree } from './third_party/FBXLoader.js';
import { baseName, checkArrays, limitError, preflight, type FileInfo, type PreflightResult } from './preflight.js';
import { DEFAULT_LIMITS, LimitError, type Limits } from '../limits.js';
import { buildClips, findClip } from './clips.js';
import { applyPoseValues, poseScene, sampleClip } from '../scene/clip.js';
import { deformAll } from '../scene/deform.js';
import { Node } from '../scene/node.js';
import {
  abortError,
  DEFAULT_TIMEOUT_MS,
  timeoutError,
  compose,
  loadLimits,
  readInputs,
  unpackZips,
  type LoadedFile,
  type LoadInput,
  type LoadOptions,
  type LoadProgress,
  type LoadResult,
  type NamedFile,
} from './inputs.js';
import { skinDeformers } from './skin.js';
import { resolveTextures } from './textures.js';
import { blendShapeWeights, geometryLookup, modelTransformInfo } from './transform.js';
import { isValoFile } from '../format/valo-file.js';
import { loadValoFile } from './valo-input.js';

export interface ParseContext {
  /** Images given with the model, by lower-case base name. */
  files: Map<string, Uint8Array>;
  options: LoadOptions;
  /** The load's budgets, resolved (src/limits.ts). */
  limits: Limits;
  diagnostics: Diagnostics;
  /** Throws if the load was cancelled or ran out of time. */
  check: () => void;
}

/** One FBX file: preflight, FBXLoader, conversion and textures. Runs in the worker or in Node. */
export async function parseFBXFile(bytes: Uint8Array, file: string, ctx: ParseContext): Promise<LoadedFile> {
  const d = new Diagnostics();
  const pre = preflight(bytes, file, ctx.limits);
  d.merge(pre.diagnostics);
  ctx.check();
  const info = pre.info;
  let run: FBXLoaderRun;
  try {
    run = runFBXLoader(await forLoader(pre, ctx.limits));
  } catch (first) {
    if (first instanceof LimitError) throw limitError(file, first);
    checkArrays(pre, file);
    // A file the preflight rewrote was already handed as our tree: a second try would be the same.
    if (pre.rewrite) throw loaderError(file, first, d.entries);
    // FBXLoader misreads some valid binary layouts that our reader handles; hand it our tree.
    try {
      run = runFBXLoader(handedTree(pre));
      d.info(
        'FBX_REWRITTEN',
        file,
        `FBXLoader could not read the file as stored (${(first as Error).message}); it read the tree valo read instead.`,
      );
    } catch (second) {
      throw loaderError(file, second, d.entries);
    }
  }
  ctx.check();
  try {
    reportLoaderWarnings(run.warnings, file, d);
    const converted = convertObject3D(run.group, {
      file,
      diagnostics: d,
      geometries: pre.geometries,
      models: modelTransformInfo(pre.tree),
      skins: skinDeformers(pre.tree),
      morphWeights: blendShapeWeights(pre.tree),
      geometryNode: geometryLookup(pre.tree),
      exporter: info.exporter,
      animatedMorphs: info.clips.length > 0,
      limits: ctx.limits,
    });
    const { textures, stats, targets } = converted;
    // FBXLoader hands back a file's only top-level model as its scene: that model keeps its
    // own transform (which clips may animate) under a file root that takes the axis conversion.
    let root = converted.root;
    if ([...targets.rigs.values()].some((r) => r.node === root)) root = new Node({ children: [root] });
    const clips = buildClips(pre.tree, targets);
    const want = ctx.options.animation;
    if (want) {
      // The load-time pose is the playback path's, at one time of one clip.
      const clip = findClip(clips, want.stack, info.activeClip);
      if (clip) {
        const pose = sampleClip(clip, (want.time ?? clip.start) - clip.start);
        poseScene(root, pose);
        applyPoseValues(pose);
        root.updateWorldMatrix();
        deformAll(root);
        d.info(
          'FBX_ANIMATION_POSE',
          file,
          `posed at ${(clip.start + pose.time).toFixed(4)} s of animation stack "${clip.name}" (${clip.transforms.length} animated model(s)).`,
        );
      } else
        d.warn(
          'FBX_ANIMATION_POSE',
          file,
          `no animation stack${want.stack !== undefined ? ` named "${want.stack}"` : ''}; the stored pose is shown.`,
        );
    }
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
    d.info(
      'FBX_UNITS',
      file,
      `1 file unit = ${info.unitScale} cm${ctx.options.unitScale && ctx.options.unitScale !== 1 ? `; scaled by ${ctx.options.unitScale}` : ''}.`,
    );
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
        limits: ctx.limits,
      },
      file,
      d,
    );
    ctx.diagnostics.merge(d);
    return { file, info, root, clips, ...stats, textures: reports, repaired: pre.repaired };
  } catch (e) {
    // A damaged array valo read for itself (skins, curves) is reported as the damage it is.
    if (!(e instanceof FBXLoadError)) checkArrays(pre, file);
    throw e;
  } finally {
    run.release();
  }
}

/**
 * What FBXLoader parses: the tree valo read, for a file the preflight rewrote
 * (src/fbx/loader-tree.ts); else the file's bytes, prepared (src/fbx/loader-bytes.ts), with
 * the arrays inflated for it handed to the preflight's tree too, whose offsets are theirs.
 */
export async function forLoader(pre: PreflightResult, limits: Limits = DEFAULT_LIMITS): Promise<ArrayBuffer | FBXTree> {
  if (pre.rewrite) return handedTree(pre);
  const prepared = await loaderBytes(pre.bytes, undefined, limits);
  if (!prepared) {
    // FBXLoader inflates the file's arrays itself, without a size: each is first held to its
    // stated size here (inflateAll throws FBXFormatError), so none can run on without limit.
    inflateAll(pre.tree.nodes);
    return pre.bytes;
  }
  for (const [at, raw] of prepared.arrays) pre.tree.inflated.set(at, raw);
  return prepared.bytes;
}

/**
 * valo's tree for FBXLoader (src/fbx/loader-tree.ts). What stops the shaping stops
 * FBXLoader's own parse of the same bytes: it is reported as that stage, since the stack
 * names valo's functions, not FBXLoader's.
 */
function handedTree(pre: PreflightResult): FBXTree {
  try {
    return loaderTree(pre.tree.nodes);
  } catch (e) {
    if (e instanceof FBXFormatError) throw e;
    throw Object.assign(new Error((e as Error).message, { cause: e }), { loaderStage: 'reading the file itself' });
  }
}

/** What FBXLoader was doing, by the innermost of its functions on the stack. */
const LOADER_STAGES: [RegExp, string][] = [
  [
    /\bbuildSkeleton\b|\bbindSkeleton\b|\bparseSkeleton\b|\bparsePoseNodes\b/,
    'building the skeleton of a skinned mesh',
  ],
  [/\bparseDeformers\b|\bparseMorphTargets\b|\bgenMorphGeometry\b/, 'reading the skins and blend shapes'],
  [
    /\bparseMeshGeometry\b|\bgenGeometry\b|\bgenBuffers\b|\bgenFace\b|\bparseNormals\b|\bparseUVs\b|\bparseVertexColors\b|\bparseMaterialIndices\b/,
    "reading a mesh's geometry",
  ],
  [/\bparseNurbsGeometry\b|\bcreateCurve\b/, 'reading a NURBS curve'],
  [/\bparseGeometry\b|\bparseGeoNode\b/, 'reading the geometries'],
  [/\bparseMaterials?\b|\bparseTextures?\b|\bparseImages?\b/, 'reading the materials and textures'],
  [
    /\bcreateMesh\b|\bcreateLight\b|\bcreateCamera\b|\bparseModels\b|\bparseScene\b/,
    'building the scene from its models',
  ],
  [/\bparseClips\b|\bparseAnim\w*|\bgenerate\w*Track\b/, 'reading the animation'],
  [/\bparseConnections\b/, 'reading the connections'],
  [/\bparseNode\w*|\bparseSubNode\b|\bparseProperty\b|\bparseParameters\b/, 'reading the file itself'],
];

function loaderStage(e: unknown): string {
  const given = (e as { loaderStage?: unknown } | null)?.loaderStage;
  if (typeof given === 'string') return given;
  const stack = e instanceof Error ? (e.stack ?? '') : '';
  // The first stack line that names one of FBXLoader's stages: the innermost.
  for (const line of stack.split('\n').slice(1))
    for (const [re, stage] of LOADER_STAGES) if (re.test(line)) return stage;
  return 'reading it';
}

/**
 * FBXLoader threw: the message says what it was doing, not its own exception (which stays
 * the error's cause, and an info diagnostic, for a bug report).
 */
function loaderError(file: string, e: unknown, diagnostics: Diagnostic[]): FBXLoadError {
  const raw = e instanceof Error ? e.message : String(e);
  const detail: Diagnostic = {
    level: 'info',
    code: 'FBX_LOADER_EXCEPTION',
    file,
    message: `FBXLoader's exception: ${raw.replace(/^THREE\.FBXLoader: /, '')}`,
  };
  return new FBXLoadError(
    'FBX_PARSE',
    file,
    `FBXLoader could not read this file: it stopped while ${loaderStage(e)}. The file may be damaged or use a feature FBXLoader lacks; re-export it as binary FBX 7.x.`,
    [...diagnostics, detail],
    { cause: e },
  );
}

function reportLoaderWarnings(warnings: string[], file: string, d: Diagnostics): void {
  const seen = new Map<string, number>();
  for (const w of warnings) seen.set(w, (seen.get(w) ?? 0) + 1);
  for (const [w, n] of seen) {
    const times = n > 1 ? ` (${n} times)` : '';
    if (/more than 4 skinning weights/.test(w))
      d.warn(
        'FBX_SKIN_INFLUENCES',
        file,
        `some vertices have more than 4 bone influences; the smallest were dropped${times}.`,
      );
    else if (/Z-UP/.test(w)) continue;
    else
      d.info('FBX_LOADER_WARNING', file, `${w.replace(/^THREE\.FBXLoader: /, '').replace(/^FBXLoader: /, '')}${times}`);
  }
}

/**
 * The parse itself, in this thread, with FBXLoader imported statically: what the parser
 * (worker.ts) runs. The public loadInProcess (load.ts) reaches it through the parser file.
 */
export async function loadInProcess(input: LoadInput, options: LoadOptions = {}): Promise<LoadResult> {
  const started = Date.now();
  const timeout = options.timeoutMs ?? DEFAULT_TIMEOUT_MS;
  const diagnostics = new Diagnostics();
  let names: string[] = [];
  const check = () => {
    if (options.signal?.aborted) throw abortError();
    if (Date.now() - started > timeout) throw timeoutError(timeout, names);
  };
  const progress = (p: LoadProgress) => options.onProgress?.(p);
  check();
  progress({ stage: 'read', fraction: 0 });
  const limits = loadLimits(options);
  const inputs = unpackZips(await readInputs(input, limits), limits);
  names = inputs.filter((f) => /\.(fbx|valo)$/i.test(f.name)).map((f) => f.name);
  const valo = inputs.filter((f) => isValoFile(f.bytes));
  if (valo.length) {
    const loaded = valo.map((f) => loadValoFile(f.bytes, f.name, diagnostics));
    progress({ stage: 'done', fraction: 1 });
    return { scene: compose(loaded, options.arrange), diagnostics, files: loaded };
  }
  const models = inputs.filter((f) => /\.fbx$/i.test(f.name));
  if (!models.length && inputs.length === 1) models.push(inputs[0]!); // a lone buffer or odd name: try it
  if (!models.length)
    throw new FBXLoadError(
      'FBX_NONE',
      inputs.map((f) => f.name).join(', ') || 'input',
      'no .fbx file among the given files.',
    );
  const files = new Map<string, Uint8Array>();
  for (const f of inputs) if (!models.includes(f)) files.set(baseName(f.name).toLowerCase(), f.bytes);
  const loaded: LoadedFile[] = [];
  for (const [i, m] of models.entries()) {
    progress({ stage: 'parse', fraction: (i + 0.1) / models.length, file: m.name });
    try {
      loaded.push(await parseFBXFile(m.bytes, m.name, { files, options, limits, diagnostics, check }));
    } catch (e) {
      // A limit passed past the preflight (subdivision, NURBS) is named with the file too.
      throw e instanceof LimitError ? limitError(m.name, e) : e;
    }
    check();
  }
  progress({ stage: 'done', fraction: 1 });
  return { scene: compose(loaded, options.arrange), diagnostics, files: loaded };
}

// loadFBX: where a load runs. A .valo file is read here (no parser); FBX files go to the parser
// (worker.ts), in a Web Worker on a page, else in this thread, imported only when first needed.
import { Diagnostics } from './diagnostics.js';
import {
  abortError,
  compose,
  loadLimits,
  readInputs,
  type LoadInput,
  type LoadOptions,
  type LoadResult,
} from './inputs.js';
import { loadParser } from './parser.js';
import { isValoInput, loadValoFile } from './valo-input.js';
import { fromError, fromPacked, loadInWorker } from './worker-client.js';
import { isValoFile } from '../format/valo-file.js';

/**
 * Loads FBX files into a valo Scene, with a Diagnostics report. In a browser the parse runs
 * in a Web Worker (the page never freezes; cancelling or a time-out stops it at once); in
 * Node, or with `worker: false`, it runs in this thread. Accepts an ArrayBuffer, a File,
 * several files (textures beside the model), or a .zip. Throws FBXLoadError (or ValoError
 * `ABORTED`, `FBX_TIMEOUT`).
 */
export async function loadFBX(input: LoadInput, options: LoadOptions = {}): Promise<LoadResult> {
  const browser = typeof window !== 'undefined' && typeof Worker !== 'undefined';
  // .valo needs no parsing beyond its JSON: read it here and skip the worker round trip.
  if (browser && options.worker !== false && !(await isValoInput(input))) return loadInWorker(input, options);
  return loadInProcess(input, options);
}

/**
 * Loads in this thread, with the parser imported when first needed: what loadFBX does in
 * Node or with `worker: false`. The parser is the package's one self-contained file, so
 * three.js need not be installed beside valo.
 */
export async function loadInProcess(input: LoadInput, options: LoadOptions = {}): Promise<LoadResult> {
  if (options.signal?.aborted) throw abortError();
  const inputs = await readInputs(input, loadLimits(options));
  if (inputs.some((f) => isValoFile(f.bytes))) return valoResult(inputs, options);
  const parser = await loadParser();
  let done: Awaited<ReturnType<typeof parser.loadPacked>>['message'];
  try {
    done = (
      await parser.loadPacked(
        inputs.map((i) => ({ name: i.name, bytes: whole(i.bytes) })),
        options,
      )
    ).message;
  } catch (e) {
    // The parser may be another copy of valo (the package's self-contained fbx-parser.js):
    // its errors come back as this copy's classes.
    throw fromError(parser.errorInfo(e));
  }
  return fromPacked(done, options);
}

/** .valo inputs, read here: they need no parser. */
function valoResult(inputs: { name: string; bytes: Uint8Array }[], options: LoadOptions): LoadResult {
  const diagnostics = new Diagnostics();
  const loaded = inputs.filter((f) => isValoFile(f.bytes)).map((f) => loadValoFile(f.bytes, f.name, diagnostics));
  options.onProgress?.({ stage: 'done', fraction: 1 });
  return { scene: compose(loaded, options.arrange), diagnostics, files: loaded };
}

/** The bytes as an ArrayBuffer of their own, copied only where they are a view of a larger one. */
function whole(bytes: Uint8Array): ArrayBuffer {
  return bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength
    ? (bytes.buffer as ArrayBuffer)
    : (bytes.slice().buffer as ArrayBuffer);
}

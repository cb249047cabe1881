import { ValoError } from '../errors.js';
import { Diagnostics, FBXLoadError } from './diagnostics.js';
import {
  abortError,
  DEFAULT_TIMEOUT_MS,
  timeoutError,
  compose,
  loadLimits,
  readInputs,
  type LoadedFile,
  type LoadInput,
  type LoadOptions,
  type LoadResult,
} from './inputs.js';
import { unpackScene } from './scene-transfer.js';
import { startWorker } from './parser.js';
import type { WorkerDone, WorkerError, WorkerOptions, WorkerRequest, WorkerResponse } from './worker-protocol.js';

/**
 * A worker that finished a load well waits for the next one: its compiled code (FBXLoader's
 * parser above all) stays warm, where a fresh worker runs the first parse of every load in
 * the interpreter, about twice as slowly (docs/benchmarks.md, "Against the targets").
 * A load that fails, is cancelled or times out takes its worker with it, so a hostile file
 * cannot affect the next load; loads at the same time get workers of their own.
 */
let idle: Worker | null = null;
let idleTimer: ReturnType<typeof setTimeout> | undefined;
/** An idle worker is let go after this long, and its memory with it. */
const IDLE_MS = 60_000;

function takeWorker(): Worker {
  clearTimeout(idleTimer);
  const w = idle ?? startWorker();
  idle = null;
  return w;
}

function returnWorker(w: Worker): void {
  if (idle) return w.terminate();
  idle = w;
  idleTimer = setTimeout(() => {
    idle?.terminate();
    idle = null;
  }, IDLE_MS);
}

/** Runs the load in a Web Worker and rebuilds the scene on this thread from what it transfers. */
export async function loadInWorker(input: LoadInput, options: LoadOptions): Promise<LoadResult> {
  if (options.signal?.aborted) throw abortError();
  // Zips go to the worker packed: it opens them, where the time-out and cancel reach it.
  const inputs = await readInputs(input, loadLimits(options));
  const worker: Worker = takeWorker();
  const timeout = options.timeoutMs ?? DEFAULT_TIMEOUT_MS;
  return new Promise<LoadResult>((resolve, reject) => {
    let timer: ReturnType<typeof setTimeout> | undefined;
    const finish = (ok = false) => {
      clearTimeout(timer);
      options.signal?.removeEventListener('abort', onAbort);
      worker.onmessage = worker.onerror = null;
      if (ok) returnWorker(worker);
      else worker.terminate();
    };
    const onAbort = () => {
      finish();
      reject(abortError());
    };
    options.signal?.addEventListener('abort', onAbort, { once: true });
    timer = setTimeout(() => {
      finish();
      reject(
        timeoutError(
          timeout,
          inputs.map((i) => i.name),
        ),
      );
    }, timeout);
    worker.onerror = (e) => {
      finish();
      reject(new ValoError('FBX_INTERNAL', `valo's loader stopped unexpectedly: ${e.message}`));
    };
    worker.onmessage = (e: MessageEvent<WorkerResponse>) => {
      const m = e.data;
      if (m.type === 'progress') return options.onProgress?.(m.progress);
      finish(m.type === 'done');
      if (m.type === 'error') {
        reject(fromError(m.error));
        return;
      }
      const result = fromPacked(m, options);
      // Resolve in a task of its own: receiving and rebuilding a big scene is one task, and
      // whatever the caller does next (uploading, drawing) is another, not added to it.
      setTimeout(() => resolve(result), 0);
    };
    const request: WorkerRequest = {
      type: 'load',
      inputs: inputs.map((i) => ({ name: i.name, bytes: i.bytes.slice().buffer as ArrayBuffer })),
      options: {
        ...workerOptions(options, timeout),
        // The worker's own address is a blob: URL; relative textures resolve against the page.
        baseUrl: options.baseUrl ?? location.href,
      },
    };
    worker.postMessage(
      request,
      request.inputs.map((i) => i.bytes),
    );
  });
}

/** The options that cross into a worker or a thread: no callbacks, no signal, the time-out settled. */
export function workerOptions(options: LoadOptions, timeoutMs: number): WorkerOptions {
  return {
    ...(options.maxBytes !== undefined ? { maxBytes: options.maxBytes } : {}),
    ...(options.limits ? { limits: options.limits } : {}),
    timeoutMs,
    ...(options.upAxis ? { upAxis: options.upAxis } : {}),
    ...(options.unitScale !== undefined ? { unitScale: options.unitScale } : {}),
    ...(options.decodeImages !== undefined ? { decodeImages: options.decodeImages } : {}),
    ...(options.animation ? { animation: options.animation } : {}),
  };
}

/** The worker's error, thrown again as this copy of valo's class. */
export function fromError(err: WorkerError['error']): Error {
  return err.file !== undefined
    ? new FBXLoadError(err.code, err.file, err.message.replace(`${err.file}: `, ''), err.diagnostics ?? [])
    : new ValoError(err.code, err.message);
}

/** The scene the parser packed, rebuilt with this copy of valo's classes. */
export function fromPacked(m: WorkerDone, options: LoadOptions): LoadResult {
  const { roots, clips } = unpackScene(m.packed);
  const files: LoadedFile[] = m.files.map((f, i) => ({ ...f, root: roots[i]!, clips: clips[i] ?? [] }));
  const diagnostics = new Diagnostics();
  diagnostics.entries.push(...m.diagnostics);
  return { scene: compose(files, options.arrange), diagnostics, files };
}

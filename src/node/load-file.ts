// Models on disk, loaded in Node: FBX files through the bridge, with the textures beside them
// decoded by valo/node's decoders, or .valo scenes. The load runs in a worker thread
// (load-thread.ts), so a time-out or a cancel stops it wherever it is, as a page's loads run
// in a Web Worker; the command line, the gl engine and `inspect` all load through here.
//
//   const { scene, diagnostics } = await loadFile('hero.fbx', { timeoutMs: 30_000 });
import { openAsBlob, statSync } from 'node:fs';
import { basename } from 'node:path';
import type { Worker } from 'node:worker_threads';
import { ValoError } from '../errors.js';
import {
  abortError,
  DEFAULT_TIMEOUT_MS,
  FBXLoadError,
  fromError,
  fromPacked,
  loadInProcess,
  loadLimits,
  readInputs,
  type LoadOptions,
  type LoadResult,
  type NamedFile,
  timeoutError,
  workerOptions,
} from '../fbx/index.js';
// Types only, erased in the build: the protocol is the page worker's (src/fbx/worker-protocol.ts).
import type { WorkerResponse } from '../fbx/worker-protocol.js';
import { diskResolvers } from './files.js';
import { decodeImageNode } from './images.js';
import type { ThreadRequest } from './load-thread.js';
import { startLoadThread } from './thread.js';

export interface FileLoadOptions extends LoadOptions {
  /** Files given as bytes, loaded with the paths' files: a model read elsewhere, or its textures. */
  files?: readonly NamedFile[];
}

/**
 * Loads .fbx or .valo files from disk (several make one scene), with the textures beside
 * them; throws FBXLoadError (or ValoError `FBX_TIMEOUT`, `ABORTED`) naming the file and the
 * problem. The load runs in a worker thread, stopped outright by `timeoutMs` or `signal`;
 * with `worker: false`, or a `resolveFile` or `imageDecoder` of the caller's (functions
 * cannot cross into a thread), it runs in this one, where only its checkpoints can stop it.
 */
export async function loadFile(path: string | readonly string[], options: FileLoadOptions = {}): Promise<LoadResult> {
  const paths = typeof path === 'string' ? [path] : [...path];
  const { files = [], ...rest } = options;
  const inputs = [...(await Promise.all(paths.map((p) => openFile(p)))), ...files];
  if (options.worker === false || options.resolveFile || options.imageDecoder) {
    return loadInProcess(inputs, {
      resolveFile: diskResolvers(paths),
      imageDecoder: decodeImageNode,
      ...rest,
    });
  }
  return loadInThread(inputs, paths, rest);
}

/** A model named by path, as a lazy Blob: its size is held to the limit before it is read. */
async function openFile(path: string): Promise<NamedFile> {
  const name = basename(path);
  let isFile: boolean;
  try {
    isFile = statSync(path).isFile();
  } catch (e) {
    throw new FBXLoadError(
      'FBX_READ',
      name,
      `could not be read (${(e as NodeJS.ErrnoException).code}); check the path.`,
    );
  }
  if (!isFile)
    throw new FBXLoadError('FBX_READ', name, 'is not a regular file (a folder, pipe or device); name the model file.');
  return { name, data: await openAsBlob(path) };
}

/**
 * A thread that finished a load well waits for the next one, its compiled parser warm, and
 * does not keep the process alive while it waits; one that failed, was stopped or timed out
 * is ended, so a hostile file cannot affect the next load.
 */
let idle: Worker | null = null;
let idleTimer: ReturnType<typeof setTimeout> | undefined;
/** An idle thread is let go after this long, and its memory with it. */
const IDLE_MS = 60_000;

function takeThread(): Worker {
  clearTimeout(idleTimer);
  const t = idle ?? startThread();
  idle = null;
  t.ref();
  return t;
}

function startThread(): Worker {
  const t = startLoadThread({ execArgv: threadArgs() });
  // An idle thread that fails has no load to fail: it is only let go.
  const drop = () => {
    if (idle === t) idle = null;
  };
  return t.on('error', drop).on('exit', drop);
}

/**
 * The process's Node flags, as a thread takes them by default, less the script given as text
 * and its kind: `node --input-type=module -e …` would otherwise fail to start the thread.
 */
function threadArgs(): string[] {
  const out: string[] = [];
  for (let i = 0; i < process.execArgv.length; i++) {
    const a = process.execArgv[i]!;
    if (['--input-type', '-e', '--eval', '-p', '--print'].includes(a)) i++;
    else if (!/^--(input-type|eval|print)=/.test(a)) out.push(a);
  }
  return out;
}

function returnThread(t: Worker): void {
  if (idle) {
    void t.terminate();
    return;
  }
  idle = t;
  t.unref();
  idleTimer = setTimeout(() => {
    void idle?.terminate();
    idle = null;
  }, IDLE_MS);
  idleTimer.unref();
}

async function loadInThread(inputs: NamedFile[], paths: string[], options: LoadOptions): Promise<LoadResult> {
  if (options.signal?.aborted) throw abortError();
  // Read here, each size held to the limit first (readInputs); the bytes then move to the thread,
  // a file's read for it as they are, a caller's copied (a transfer would empty the caller's).
  const read: ThreadRequest['inputs'] = (await readInputs(inputs, loadLimits(options))).map((f, k) => ({
    name: f.name,
    bytes: (inputs[k]!.data instanceof Blob ? f.bytes.buffer : f.bytes.slice().buffer) as ArrayBuffer,
  }));
  const timeout = options.timeoutMs ?? DEFAULT_TIMEOUT_MS;
  const thread = takeThread();
  return new Promise<LoadResult>((resolve, reject) => {
    const finish = (ok = false) => {
      clearTimeout(timer);
      options.signal?.removeEventListener('abort', onAbort);
      thread.off('message', onMessage).off('error', onError).off('exit', onExit);
      if (ok) returnThread(thread);
      else void thread.terminate();
    };
    const onAbort = () => {
      finish();
      reject(abortError());
    };
    const onError = (e: Error) => {
      finish();
      reject(new ValoError('FBX_INTERNAL', `valo's load thread stopped unexpectedly: ${e.message}`));
    };
    const onExit = (code: number) => onError(new Error(`it exited with code ${code}`));
    const onMessage = (m: WorkerResponse) => {
      if (m.type === 'progress') return options.onProgress?.(m.progress);
      finish(m.type === 'done');
      if (m.type === 'error') reject(fromError(m.error));
      else resolve(fromPacked(m, options));
    };
    const timer = setTimeout(() => {
      finish();
      reject(
        timeoutError(
          timeout,
          inputs.map((i) => i.name),
        ),
      );
    }, timeout);
    options.signal?.addEventListener('abort', onAbort, { once: true });
    thread.on('message', onMessage).on('error', onError).on('exit', onExit);
    const request: ThreadRequest = {
      inputs: read,
      paths,
      options: workerOptions(options, timeout),
    };
    thread.postMessage(
      request,
      read.map((i) => i.bytes),
    );
  });
}

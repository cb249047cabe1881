/// <reference lib="webworker" />
// The FBX parser, which holds FBXLoader, as one module for both places it runs. Started as a
// worker, it answers the page's loads off its main thread (worker-client.ts): one at a time
// and, after a load that went well, the next; a failed, cancelled or timed-out load
// terminates it, so a hostile file cannot affect the next load. Imported, it parses in the
// importer's thread (worker: false, Node) and hands back the same message a worker would, so
// the importer rebuilds the scene with its own classes: the package ships this file
// self-contained (vite.lib.config.ts), and a page and its worker share it.
import { ValoError } from '../errors.js';
import { FBXLoadError } from './diagnostics.js';
import type { LoadOptions } from './inputs.js';
import { loadInProcess } from './parse.js';
import { packScene } from './scene-transfer.js';
import type { WorkerDone, WorkerError, WorkerRequest, WorkerResponse } from './worker-protocol.js';

/** Parses the inputs and packs the scene for another thread, or another copy of valo's classes. */
export async function loadPacked(
  inputs: WorkerRequest['inputs'],
  options: LoadOptions,
): Promise<{ message: WorkerDone; transfer: Transferable[] }> {
  const result = await loadInProcess(
    inputs.map((i) => ({ name: i.name, data: i.bytes })),
    { ...options, arrange: 'overlay' },
  );
  const { packed, transfer, rootIndices } = packScene(
    result.files.map((f) => f.root),
    result.files.map((f) => f.clips),
  );
  const message: WorkerDone = {
    type: 'done',
    packed,
    files: result.files.map((f, i) => ({
      file: f.file,
      info: f.info,
      root: rootIndices[i]!,
      meshes: f.meshes,
      triangles: f.triangles,
      vertices: f.vertices,
      textures: f.textures,
      repaired: f.repaired,
    })),
    diagnostics: result.diagnostics.entries,
    arrange: options.arrange,
  };
  return { message, transfer };
}

/** An error as plain data, for the client to throw again as its own class. */
export function errorInfo(err: unknown): WorkerError['error'] {
  return err instanceof FBXLoadError
    ? { name: err.name, code: err.code, message: err.message, file: err.file, diagnostics: err.diagnostics }
    : err instanceof ValoError
      ? { name: err.name, code: err.code, message: err.message }
      : {
          name: 'Error',
          code: 'FBX_INTERNAL',
          message: `valo could not load the file: ${(err as Error)?.message ?? String(err)}`,
        };
}

declare const WorkerGlobalScope: { new (): unknown } | undefined;
if (typeof WorkerGlobalScope !== 'undefined' && self instanceof WorkerGlobalScope) {
  const scope = self as unknown as DedicatedWorkerGlobalScope;
  const post = (m: WorkerResponse, transfer: Transferable[] = []) => scope.postMessage(m, transfer);
  scope.onmessage = async (e: MessageEvent<WorkerRequest>) => {
    const { inputs, options } = e.data;
    try {
      const { message, transfer } = await loadPacked(inputs, {
        ...options,
        onProgress: (progress) => post({ type: 'progress', progress }),
      });
      post(message, transfer);
    } catch (err) {
      post({ type: 'error', error: errorInfo(err) });
    }
  };
}

/// <reference lib="webworker" />
// The FBX parse, off the page's main thread. A worker takes one load at a time and, after a
// load that went well, the next (worker-client.ts); a failed, cancelled or timed-out load
// terminates it, so a hostile file cannot affect the next load.
import { ValoError } from '../errors.js';
import { FBXLoadError } from './diagnostics.js';
import { loadInProcess } from './load.js';
import { packScene } from './scene-transfer.js';
import type { WorkerRequest, WorkerResponse } from './worker-protocol.js';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const post = (m: WorkerResponse, transfer: Transferable[] = []) => scope.postMessage(m, transfer);

scope.onmessage = async (e: MessageEvent<WorkerRequest>) => {
  const { inputs, options } = e.data;
  try {
    const result = await loadInProcess(
      inputs.map((i) => ({ name: i.name, data: i.bytes })),
      { ...options, arrange: 'overlay', onProgress: (progress) => post({ type: 'progress', progress }) },
    );
    const { packed, transfer, rootIndices } = packScene(result.files.map((f) => f.root));
    post(
      {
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
      },
      transfer,
    );
  } catch (err) {
    const error =
      err instanceof FBXLoadError
        ? { name: err.name, code: err.code, message: err.message, file: err.file, diagnostics: err.diagnostics }
        : err instanceof ValoError
          ? { name: err.name, code: err.code, message: err.message }
          : {
              name: 'Error',
              code: 'FBX_INTERNAL',
              message: `valo could not load the file: ${(err as Error)?.message ?? String(err)}`,
            };
    post({ type: 'error', error });
  }
};

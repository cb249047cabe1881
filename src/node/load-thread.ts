// The load thread: valo/node's loads run here, in a worker thread, where a time-out or a
// cancel stops the parse outright (Worker.terminate), as a page's loads run in a Web Worker
// (src/fbx/worker.ts). Textures are found beside the models on disk, by the file rule
// (files.ts), and decoded here; the scene goes back packed, for load-file.ts to rebuild.
import { parentPort } from 'node:worker_threads';
import type { TransferListItem } from 'node:worker_threads';
import type { WorkerOptions, WorkerResponse } from '../fbx/worker-protocol.js';
import { errorInfo, loadPacked } from '../fbx/worker.js';
import { diskResolvers } from './files.js';
import { decodeImageNode } from './images.js';

export interface ThreadRequest {
  inputs: { name: string; bytes: ArrayBuffer }[];
  /** The models' paths on disk: a texture is looked for beside each, in turn. */
  paths: string[];
  options: WorkerOptions;
}

const port = parentPort;
if (port) {
  const post = (m: WorkerResponse, transfer: TransferListItem[] = []) => port.postMessage(m, transfer);
  port.on('message', async ({ inputs, paths, options }: ThreadRequest) => {
    try {
      const { message, transfer } = await loadPacked(inputs, {
        ...options,
        imageDecoder: decodeImageNode,
        resolveFile: diskResolvers(paths),
        onProgress: (progress) => post({ type: 'progress', progress }),
      });
      post(message, transfer as TransferListItem[]);
    } catch (err) {
      post({ type: 'error', error: errorInfo(err) });
    }
  });
}

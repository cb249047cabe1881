import type { Diagnostic } from './diagnostics.js';
import type { LoadOptions, LoadProgress } from './inputs.js';
import type { FileInfo } from './preflight.js';
import type { PackedScene } from './scene-transfer.js';
import type { TextureReport } from './textures.js';

/** The options that can cross into a worker (no callbacks, no signals). */
export type WorkerOptions = Pick<
  LoadOptions,
  'maxBytes' | 'limits' | 'timeoutMs' | 'upAxis' | 'unitScale' | 'arrange' | 'baseUrl' | 'decodeImages' | 'animation'
>;

export interface WorkerRequest {
  type: 'load';
  inputs: { name: string; bytes: ArrayBuffer }[];
  options: WorkerOptions;
}

export interface WorkerFile {
  file: string;
  info: FileInfo;
  root: number;
  meshes: number;
  triangles: number;
  vertices: number;
  textures: TextureReport[];
  repaired: boolean;
}

export interface WorkerDone {
  type: 'done';
  packed: PackedScene;
  files: WorkerFile[];
  diagnostics: Diagnostic[];
  arrange: LoadOptions['arrange'];
}

export interface WorkerError {
  type: 'error';
  error: { name: string; code: string; message: string; file?: string; diagnostics?: Diagnostic[] };
}

export type WorkerResponse = { type: 'progress'; progress: LoadProgress } | WorkerDone | WorkerError;

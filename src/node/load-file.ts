// A model on disk, loaded in Node: an FBX through the bridge, with the textures beside it
// decoded by valo/node's decoders, or a .valo scene.
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { loadInProcess, type LoadOptions, type LoadResult } from '../fbx/index.js';
import { diskResolver } from './files.js';
import { decodeImageNode } from './images.js';

/** Loads an .fbx or .valo file from disk; throws FBXLoadError (or ValoError) naming the file and the problem. */
export async function loadFile(path: string, options: LoadOptions = {}): Promise<LoadResult> {
  const data = new Uint8Array(await readFile(path));
  return loadInProcess([{ name: basename(path), data }], {
    resolveFile: diskResolver(path),
    imageDecoder: decodeImageNode,
    ...options,
  });
}

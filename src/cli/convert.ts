// `valo convert in.fbx -o out.valo`: the FBX bridge in Node, written as a .valo scene that
// both cores read without parsing (native/FORMAT.md).
import { readFile } from 'node:fs/promises';
import { writeFileAtomic } from '../node/write-file.js';
import { basename } from 'node:path';
import { loadInProcess } from '../fbx/index.js';
import type { LoadResult } from '../fbx/index.js';
import { writeValo } from '../format/index.js';
import type { Limits } from '../limits.js';
import { diskResolver } from '../node/files.js';
import { decodeImageNode } from '../node/images.js';

export async function convertFile(
  input: string,
  output: string,
  limits?: Partial<Limits>,
): Promise<{ result: LoadResult; bytes: number }> {
  const data = await readFile(input);
  const result = await loadInProcess([{ name: basename(input), data }], {
    resolveFile: diskResolver(input),
    imageDecoder: decodeImageNode,
    ...(limits ? { limits } : {}),
  });
  const out = writeValo(result.scene, { source: basename(input) });
  await writeFileAtomic(output, new Uint8Array(out));
  return { result, bytes: out.byteLength };
}

// `valo convert in.fbx -o out.valo`: the FBX bridge in Node, written as a .valo scene that
// both cores read without parsing (native/FORMAT.md).
import { writeFileAtomic } from '../node/write-file.js';
import { basename } from 'node:path';
import type { LoadOptions, LoadResult } from '../fbx/index.js';
import { writeValo } from '../format/index.js';
import { loadFile } from '../node/load-file.js';

export async function convertFile(
  input: string,
  output: string,
  load: Pick<LoadOptions, 'limits' | 'timeoutMs'> = {},
): Promise<{ result: LoadResult; bytes: number }> {
  const result = await loadFile(input, load);
  const out = writeValo(result.scene, { source: basename(input) });
  await writeFileAtomic(output, new Uint8Array(out));
  return { result, bytes: out.byteLength };
}

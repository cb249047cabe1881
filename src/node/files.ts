// Files beside a model on disk, for the FBX bridge's resolveFile in Node.
import { existsSync } from 'node:fs';
import { readFile, readdir } from 'node:fs/promises';
import { basename, dirname, join, resolve, sep } from 'node:path';

/** Textures next to the model, looked up by path and then by name case-insensitively. */
export function diskResolver(modelPath: string) {
  // Absolute, so a model named without a folder (`hero.fbx`) finds what lies beside it.
  const dir = resolve(dirname(modelPath));
  return async (p: string): Promise<Uint8Array | null> => {
    const direct = join(dir, p);
    if (!direct.startsWith(dir + sep)) return null;
    if (existsSync(direct)) return new Uint8Array(await readFile(direct));
    const want = basename(p).toLowerCase();
    const hit = (await readdir(dir)).find((f) => f.toLowerCase() === want);
    return hit ? new Uint8Array(await readFile(join(dir, hit))) : null;
  };
}

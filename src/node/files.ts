// Files beside a model on disk, under one rule for every reader in Node (the FBX bridge's
// resolveFile, the screenshot server): a texture resolves only to a regular file inside the
// model's folder once links are resolved. The twin holds the same rule
// (native/src/fbx/textures.cpp, TEXTURE_FOLDER_RULE).
//
//   const found = fileInside('/models/hero', 'textures/skin.png'); // a path, or a refusal, or null
import { existsSync, readdirSync, realpathSync, statSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { basename, dirname, isAbsolute, resolve, sep } from 'node:path';
import { ValoError } from '../errors.js';

export const TEXTURE_FOLDER_RULE =
  "a texture must be a regular file inside the model's folder (no `..`, absolute path or link out of it)";

/** Where a relative path leads inside `dir`: the real path of a regular file, a refusal (why), or null where nothing is there. */
export function fileInside(dir: string, relative: string): { path: string } | { refused: string } | null {
  if (relative.includes('\0')) return { refused: TEXTURE_FOLDER_RULE };
  if (isAbsolute(relative) || /^[a-z]:/i.test(relative)) return { refused: TEXTURE_FOLDER_RULE };
  const root = resolve(dir);
  const lexical = resolve(root, relative);
  if (!within(root, lexical)) return { refused: TEXTURE_FOLDER_RULE };
  if (!existsSync(lexical)) return null;
  let real: string;
  let realRoot: string;
  try {
    real = realpathSync(lexical);
    realRoot = realpathSync(root);
  } catch {
    return null;
  }
  if (!within(realRoot, real)) return { refused: TEXTURE_FOLDER_RULE };
  // Folders (a texture named `textures` beside a textures/ folder), devices and pipes are skipped.
  return statSync(real).isFile() ? { path: real } : null;
}

function within(root: string, path: string): boolean {
  return path.startsWith(root.endsWith(sep) ? root : root + sep);
}

/**
 * Textures next to the model, looked up by path and then by name case-insensitively, under
 * TEXTURE_FOLDER_RULE. A path the rule refuses throws ValoError `FBX_TEXTURE_REFUSED`, which
 * the bridge reports with the path and the rule, and shows a checker for.
 */
export function diskResolver(modelPath: string) {
  // Absolute, so a model named without a folder (`hero.fbx`) finds what lies beside it.
  const dir = resolve(dirname(modelPath));
  return async (p: string): Promise<Uint8Array | null> => {
    const found = fileInside(dir, p);
    if (found && 'refused' in found) throw new ValoError('FBX_TEXTURE_REFUSED', `${p} was not read: ${found.refused}.`);
    if (found) return new Uint8Array(await readFile(found.path));
    const want = basename(p).toLowerCase();
    for (const f of readdirSync(dir)) {
      if (f.toLowerCase() !== want) continue;
      const hit = fileInside(dir, f);
      if (hit && 'path' in hit) return new Uint8Array(await readFile(hit.path));
    }
    return null;
  };
}

/** diskResolver over several models (one scene): the file from the first folder that has it. */
export function diskResolvers(modelPaths: readonly string[]): (p: string) => Promise<Uint8Array | null> {
  const each = modelPaths.map(diskResolver);
  return async (p) => {
    for (const r of each) {
      const found = await r(p);
      if (found) return found;
    }
    return null;
  };
}

// Every file valo writes goes to a temporary name beside its target and is renamed over it
// once it is complete: a crash, a full disk or a size limit leaves the old file (or none),
// never a partial one. The rename is atomic within one filesystem, which "beside" ensures.
//
//   await writeFileAtomic('shots/hero.png', png);
import { closeSync, fsyncSync, openSync, realpathSync, renameSync, rmSync, statSync, writeSync } from 'node:fs';
import { open, rename, rm } from 'node:fs/promises';
import { basename, dirname, join, resolve } from 'node:path';
import { randomBytes } from 'node:crypto';
import { ValoError } from '../errors.js';

/** A failed write as the user sees it: the file, what went wrong, and that nothing was replaced. */
function writeFailed(path: string, e: unknown): ValoError {
  const why = (e as NodeJS.ErrnoException).code ?? (e as Error).message;
  return new ValoError(
    'OUTPUT_WRITE',
    `${path}: could not be written (${why}); the file there, if any, is unchanged. Check that its folder exists and is writable and that the disk has room.`,
    { cause: e },
  );
}

function tempBeside(path: string): string {
  return join(dirname(resolve(path)), `.${basename(path)}.${process.pid}.${randomBytes(6).toString('hex')}.tmp`);
}

/** Writes `data` to `path` through a temporary file beside it. On failure the temporary file is removed, `path` is as it was, and the ValoError `OUTPUT_WRITE` says so. */
export async function writeFileAtomic(path: string, data: Uint8Array | string): Promise<void> {
  const temp = tempBeside(path);
  try {
    const file = await open(temp, 'wx', 0o644);
    try {
      await file.writeFile(data);
      await file.sync();
    } finally {
      await file.close();
    }
    await rename(temp, path);
  } catch (e) {
    await rm(temp, { force: true }).catch(() => {});
    throw writeFailed(path, e);
  }
}

/** writeFileAtomic, synchronously. */
export function writeFileAtomicSync(path: string, data: Uint8Array | string): void {
  const temp = tempBeside(path);
  try {
    const fd = openSync(temp, 'wx', 0o644);
    try {
      const bytes = typeof data === 'string' ? Buffer.from(data) : data;
      for (let at = 0; at < bytes.length; ) at += writeSync(fd, bytes, at, bytes.length - at);
      fsyncSync(fd);
    } finally {
      closeSync(fd);
    }
    renameSync(temp, path);
  } catch (e) {
    rmSync(temp, { force: true });
    throw writeFailed(path, e);
  }
}

/** Whether `out` names the same file as one of `inputs` (after links), so writing it would destroy an input. */
export function isOneOf(out: string, inputs: readonly string[]): boolean {
  const id = (p: string): string | null => {
    try {
      const s = statSync(p);
      return `${s.dev}:${s.ino}`;
    } catch {
      return null;
    }
  };
  const target = id(out);
  if (target) return inputs.some((i) => id(i) === target);
  // Not there yet: it is an input only if its resolved path is one (an input that vanished).
  let where: string;
  try {
    where = join(realpathSync(dirname(resolve(out))), basename(out));
  } catch {
    return false;
  }
  return inputs.some((i) => resolve(i) === where);
}

// Screenshots against PNG goldens with pixelmatch. A mismatch leaves NAME.actual.png and
// NAME.diff.png beside the golden and throws a message naming them; VALO_UPDATE_GOLDENS=1
// writes the golden instead.
import { existsSync, mkdirSync, rmSync, readFileSync } from 'node:fs';
import { writeFileAtomicSync } from '../node/write-file.js';
import { dirname, resolve } from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { ValoError } from '../errors.js';

export interface GoldenOptions {
  /** pixelmatch's per-pixel colour threshold, 0 to 1: how far a pixel may move and still match. Default 0.1. */
  threshold?: number;
  /** How many pixels may differ beyond the threshold. Default 0. */
  maxDiffPixels?: number;
}

export interface GoldenComparison {
  golden: string;
  differing: number;
  total: number;
  /** Whether the golden was written (VALO_UPDATE_GOLDENS=1, or none there yet). */
  written: boolean;
}

/** A screenshot that does not match its golden; `actual` and `diff` are the files written beside it. */
export class GoldenMismatchError extends ValoError {
  constructor(
    message: string,
    readonly comparison: GoldenComparison,
    readonly actual: string,
    readonly diff: string | null,
  ) {
    super('GOLDEN_MISMATCH', message);
    this.name = 'GoldenMismatchError';
  }
}

const siblings = (golden: string) => {
  const base = golden.replace(/\.png$/i, '');
  return { actual: `${base}.actual.png`, diff: `${base}.diff.png` };
};

/**
 * Compares PNG bytes with a golden PNG (a path, relative to the working directory). Resolves
 * with the comparison where they match; throws GoldenMismatchError where they do not. A
 * missing golden is written and the call throws, so a new golden is looked at before it counts.
 */
export async function expectToMatchGolden(
  png: Uint8Array,
  golden: string,
  options: GoldenOptions = {},
): Promise<GoldenComparison> {
  const path = resolve(golden);
  const { actual, diff } = siblings(path);
  const bytes = Buffer.from(png.buffer, png.byteOffset, png.byteLength);
  const image = PNG.sync.read(bytes);
  const total = image.width * image.height;
  if (process.env.VALO_UPDATE_GOLDENS === '1' || !existsSync(path)) {
    const fresh = !existsSync(path);
    mkdirSync(dirname(path), { recursive: true });
    writeFileAtomicSync(path, bytes);
    rmSync(actual, { force: true });
    rmSync(diff, { force: true });
    const comparison = { golden: path, differing: 0, total, written: true };
    if (fresh && process.env.VALO_UPDATE_GOLDENS !== '1')
      throw new GoldenMismatchError(
        `${golden}: there was no golden; this screenshot was written there. Look at it, and run again.`,
        comparison,
        path,
        null,
      );
    return comparison;
  }
  const expected = PNG.sync.read(readFileSync(path));
  if (expected.width !== image.width || expected.height !== image.height) {
    writeFileAtomicSync(actual, bytes);
    rmSync(diff, { force: true });
    throw new GoldenMismatchError(
      `${golden}: the screenshot is ${image.width}×${image.height}, the golden ${expected.width}×${expected.height}; wrote ${actual}. Run with VALO_UPDATE_GOLDENS=1 to take it as the golden.`,
      { golden: path, differing: total, total, written: false },
      actual,
      null,
    );
  }
  const out = new PNG({ width: image.width, height: image.height });
  const differing = pixelmatch(image.data, expected.data, out.data, image.width, image.height, {
    threshold: options.threshold ?? 0.1,
  });
  const comparison = { golden: path, differing, total, written: false };
  if (differing > (options.maxDiffPixels ?? 0)) {
    writeFileAtomicSync(actual, bytes);
    writeFileAtomicSync(diff, PNG.sync.write(out));
    throw new GoldenMismatchError(
      `${golden}: ${differing} of ${total} pixels differ (${((differing / total) * 100).toFixed(3)}%, ${options.maxDiffPixels ?? 0} allowed); wrote ${actual} and ${diff}. Run with VALO_UPDATE_GOLDENS=1 to take the screenshot as the golden.`,
      comparison,
      actual,
      diff,
    );
  }
  rmSync(actual, { force: true });
  rmSync(diff, { force: true });
  return comparison;
}

/**
 * The same check as a matcher for vitest or jest: `expect.extend({ toMatchGolden })`, then
 * `await expect(png).toMatchGolden('goldens/box.png', { maxDiffPixels: 10 })`.
 */
export async function toMatchGolden(
  this: { isNot?: boolean } | void,
  received: unknown,
  golden: string,
  options?: GoldenOptions,
): Promise<{ pass: boolean; message: () => string }> {
  if (!(received instanceof Uint8Array))
    return { pass: false, message: () => `toMatchGolden expects PNG bytes (a Uint8Array or Buffer)` };
  try {
    const c = await expectToMatchGolden(received, golden, options);
    return { pass: true, message: () => `${golden}: matches (${c.differing} of ${c.total} pixels differ)` };
  } catch (e) {
    if (e instanceof GoldenMismatchError) return { pass: false, message: () => e.message };
    throw e;
  }
}

/** For `declare module 'vitest' { interface Assertion<T> extends GoldenMatchers<T> {} }`. */
export interface GoldenMatchers<R = unknown> {
  toMatchGolden(golden: string, options?: GoldenOptions): Promise<R>;
}

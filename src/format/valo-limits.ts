// The limits of native/FORMAT.md, "What a reader checks", held by both sides: the readers
// refuse a file past them, and the writer refuses to write one, so valo never makes a .valo
// file that valo cannot open.
import { ValoError } from '../errors.js';

export const VALO_LIMITS = {
  jsonBytes: 64 * 1024 * 1024,
  listEntries: 1_048_576,
  textureSide: 16384,
  attributes: 16,
  stride: 255,
  nodeDepth: 1024,
  /** The header's offsets and lengths are 32-bit: the whole file stays below 4 GiB. */
  fileBytes: 0xffff_ffff,
} as const;

/** Throws VALO_LIMIT where `value` is past the limit, for the writer: the scene cannot be written as it is. */
export function writableWithin(what: string, value: number, limit: keyof typeof VALO_LIMITS): void {
  if (value > VALO_LIMITS[limit])
    throw new ValoError(
      'VALO_LIMIT',
      `${what} is ${value}, and readers of .valo take at most ${VALO_LIMITS[limit]} (${limit}), so the scene cannot be written to .valo; make it smaller (or split it) first.`,
    );
}

/** Every JSON list of the document within listEntries, found with a stack of its own (any depth). */
export function listsWritable(doc: unknown): void {
  const stack: [unknown, string][] = [[doc, 'the document']];
  while (stack.length) {
    const [v, where] = stack.pop()!;
    if (Array.isArray(v)) {
      writableWithin(`the list ${where}`, v.length, 'listEntries');
      for (const x of v) if (typeof x === 'object' && x !== null) stack.push([x, where]);
    } else if (typeof v === 'object' && v !== null)
      for (const [k, x] of Object.entries(v)) if (typeof x === 'object' && x !== null) stack.push([x, k]);
  }
}

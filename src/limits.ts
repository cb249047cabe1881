// Budgets on the work a file may ask for, one object for every entry point (loadFBX,
// loadFile, the command line's --limit, the twin's options). Each is checked before the
// allocation that would pass it, from what the file declares, and fails with ValoError
// `FBX_LIMIT` naming the limit, the value and how to raise it. The twin holds the same
// defaults (native/src/fbx/limits.h).
//
//   await loadFBX(file, { limits: { triangles: 50_000_000 } });
import { ValoError } from './errors.js';

export interface Limits {
  /** Bytes of input: the files, a zip as it is given. */
  inputBytes: number;
  /** Bytes inflated in all: compressed arrays as they declare themselves, and zip entries. */
  inflatedBytes: number;
  /** Entries in one zip. */
  zipEntries: number;
  /** How many times its compressed size a zip entry may declare it inflates to. */
  zipRatio: number;
  /** Control points the geometry declares, in all. */
  vertices: number;
  /** Triangles after triangulation, bounded before it by the polygon corners declared (each gives at most one). */
  triangles: number;
  /** Faces smooth subdivision may produce, in all. */
  subdivisionFaces: number;
  /** Points a NURBS surface's tessellation may produce. */
  nurbsSamples: number;
  /** Pixels of one texture, as its header declares them. */
  texturePixels: number;
  /** Decoded texture bytes (RGBA8), in all. */
  textureBytes: number;
}

const MiB = 1024 * 1024;

/** Far above the largest real files valo has met, far below what would exhaust a 2 GiB budget in one allocation. */
export const DEFAULT_LIMITS: Readonly<Limits> = {
  inputBytes: 1024 * MiB,
  inflatedBytes: 1024 * MiB,
  zipEntries: 10_000,
  zipRatio: 1032,
  vertices: 20_000_000,
  triangles: 20_000_000,
  subdivisionFaces: 8_000_000,
  nurbsSamples: 4_000_000,
  texturePixels: 8192 * 8192,
  textureBytes: 1024 * MiB,
};

/** The limits' names, in DEFAULT_LIMITS's order. */
export const LIMIT_NAMES: readonly (keyof Limits)[] = /* @__PURE__ */ Object.keys(DEFAULT_LIMITS) as (keyof Limits)[];

/** The defaults with the caller's own limits over them; a limit that is not a positive number is refused. */
export function resolveLimits(given: Partial<Limits> = {}): Limits {
  const out = { ...DEFAULT_LIMITS };
  for (const [k, v] of Object.entries(given)) {
    if (!(LIMIT_NAMES as string[]).includes(k))
      throw new ValoError('LIMIT_UNKNOWN', `limits.${k} is not a limit; the limits are ${LIMIT_NAMES.join(', ')}.`);
    if (typeof v !== 'number' || !(v > 0))
      throw new ValoError('LIMIT_UNKNOWN', `limits.${k} must be a positive number.`);
    out[k as keyof Limits] = v;
  }
  return out;
}

/** A limit passed: ValoError `FBX_LIMIT`, with the limit's name and how to raise it. */
export class LimitError extends ValoError {
  constructor(
    readonly limit: keyof Limits,
    readonly value: number,
    readonly max: number,
    what: string,
  ) {
    super(
      'FBX_LIMIT',
      `${what} (${value}) is past the ${limit} limit of ${max}, so valo stopped before allocating for it. If the file is trusted, raise it: limits: { ${limit}: … } in the API, --limit ${limit}=… on the command line.`,
    );
    this.name = 'LimitError';
  }
}

/** Throws LimitError where `value` passes `limits[limit]`. */
export function within(limits: Limits, limit: keyof Limits, value: number, what: string): void {
  if (value > limits[limit]) throw new LimitError(limit, value, limits[limit], what);
}

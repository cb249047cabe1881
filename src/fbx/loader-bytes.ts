import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import { FBXFormatError } from './fbx-tree.js';
import { platformInflater, type Inflater } from './inflate.js';

/**
 * The binary file FBXLoader is handed: the file itself with two kinds of work done
 * beforehand, each of which FBXLoader would do slowly or for nothing.
 * - Compressed arrays are inflated (src/fbx/inflate.ts) and stored plain (encoding 0).
 *   FBXLoader inflates with fflate without giving it the size, which is slow for large
 *   arrays and for many small ones alike (docs/benchmarks.md, "Against the targets").
 * - What FBXLoader parses and never uses is left out: AnimationCurve objects (valo poses
 *   from its own read of the file, src/fbx/animation.ts, and never uses FBXLoader's clips;
 *   with no curves FBXLoader parses no animation at all), and the geometry records it
 *   does not read (edges, tangents, binormals, smoothing and visibility layers, normal
 *   weights). valo's own read of the file keeps them all.
 *
 * Everything else is copied as it was: node records, properties and their order. Only the
 * lengths that change move (each array's, its node's property list, and the end offset of
 * every node after an edit). Anything unexpected in what is kept, an array that does not
 * inflate to its stated size aside (that is damage, and thrown as such), leaves the file as
 * it was, so FBXLoader and the preflight's damage report see the original bytes. Records left out are not read at all:
 * damage confined to them no longer stops FBXLoader, which never read them anyway.
 */

export interface LoaderBytes {
  /** The file as FBXLoader should read it. */
  bytes: ArrayBuffer;
  /** Each inflated array, a view into `bytes`, by the offset of its data in the input (after the 12-byte array header). */
  arrays: Map<number, Uint8Array>;
}

/** The rewritten file may be at most this large. */
const MAX_OUTPUT = 1 << 30;
/** FBXLoader stops reading this many bytes before the end of the file (see endOfContent below). */
const FOOTER = 176;
const MAX_DEPTH = 64;

interface NodeRecord {
  start: number;
  end: number;
  propsStart: number;
  propsEnd: number;
}

/** Bytes [from, to) of the input become `size` bytes: an array's data (inflated) or a left-out record (none). */
interface Edit {
  from: number;
  to: number;
  size: number;
  /** Set for arrays: the data that replaces the compressed bytes. */
  array?: true;
}

/**
 * The file prepared for FBXLoader, or null when there is nothing to do or it cannot be
 * done: an ASCII or big-endian file, neither compressed arrays nor curves, or any array or
 * record that is not what the file says. Throws FBXFormatError where a compressed array does
 * not inflate to its stated size.
 */
export async function loaderBytes(
  input: ArrayBuffer,
  inflate: Inflater = platformInflater(),
  limits: Limits = DEFAULT_LIMITS,
): Promise<LoaderBytes | null> {
  const b = new Uint8Array(input);
  const walked = walk(b);
  if (!walked) return null;
  const { nodes, edits, contentEnd } = walked;
  if (!edits.length) return null;
  // Growth up to and including each edit, for moving the offsets that follow it.
  const growth: number[] = [];
  let grown = 0;
  for (const e of edits) growth.push((grown += e.size - (e.to - e.from)));
  const size = contentEnd + grown + FOOTER;
  within(limits, 'inflatedBytes', grown, 'the bytes its compressed arrays inflate to');
  if (size > MAX_OUTPUT) return null;
  /** How far a position in the input moves: the growth of every edit that ends at or before it. */
  const shift = (pos: number): number => {
    let lo = 0;
    let hi = edits.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (edits[mid]!.to <= pos) lo = mid + 1;
      else hi = mid;
    }
    return lo === 0 ? 0 : growth[lo - 1]!;
  };

  // The unchanged bytes first, then each array inflated straight into its place. The sizes
  // are the file's claims (each at most ~1032 times its compressed bytes): an allocation
  // that fails leaves the file to FBXLoader as it was, which inflates what is really there.
  let out: Uint8Array<ArrayBuffer>;
  try {
    out = new Uint8Array(size);
  } catch {
    return null;
  }
  const dv = new DataView(out.buffer);
  const arrays = new Map<number, Uint8Array>();
  let from = 0;
  let to = 0;
  for (const e of edits) {
    out.set(b.subarray(from, e.from), to);
    to += e.from - from;
    if (e.array) {
      dv.setUint32(to - 8, 0, true); // encoding: plain
      dv.setUint32(to - 4, e.size, true);
      arrays.set(e.from, out.subarray(to, to + e.size));
      to += e.size;
    }
    from = e.to;
  }
  out.set(b.subarray(from, contentEnd), to);
  to += contentEnd - from;
  // The footer as it was (FBXLoader's stop test leaves at most 176 bytes after the content),
  // padded to that length, at which FBXLoader stops right there.
  out.set(b.subarray(contentEnd, Math.min(b.length, contentEnd + FOOTER)), to);
  // An array that does not inflate to its stated size is damage, never handed on raw:
  // FBXLoader's own inflate would grow without limit on a stream that runs on (a deflate bomb).
  for (const e of edits)
    if (e.array)
      try {
        await inflate(b.subarray(e.from, e.to), arrays.get(e.from)!);
      } catch (err) {
        throw new FBXFormatError(
          `compressed array at byte ${e.from - 12} does not inflate to its stated ${e.size} bytes (${(err as Error).message})`,
        );
      }

  const wide = dv.getUint32(23, true) >= 7500;
  for (const n of nodes) {
    const at = n.start + shift(n.start);
    const end = n.end + shift(n.end);
    const propsLength = n.propsEnd + shift(n.propsEnd) - (n.propsStart + shift(n.propsStart));
    if (wide) {
      dv.setBigUint64(at, BigInt(end), true);
      dv.setBigUint64(at + 16, BigInt(propsLength), true);
    } else {
      dv.setUint32(at, end, true);
      dv.setUint32(at + 8, propsLength, true);
    }
  }
  return { bytes: out.buffer, arrays };
}

/** FBXLoader's own test for the end of the top-level records, so the rewrite ends where its parse does. */
function endOfContent(offset: number, size: number): boolean {
  return size % 16 === 0 ? ((offset + 160 + 16) & ~0xf) >= size : offset + 160 + 16 >= size;
}

/** Where a record sits, as far as leaving records out goes. */
const enum Place {
  Other,
  /** A child of the top-level Objects record. */
  Object,
  /** A child of an Objects/Geometry record. */
  InGeometry,
  /** A child of an Objects/Geometry/LayerElementNormal record. */
  InNormals,
}

/** Records FBXLoader reads nothing from (checked against its parser: geoNode.* and the layer parsers), by where they sit. */
const UNREAD: Partial<Record<Place, readonly string[]>> = {
  [Place.Object]: ['AnimationCurve'],
  [Place.InGeometry]: [
    'Edges',
    'LayerElementBinormal',
    'LayerElementTangent',
    'LayerElementSmoothing',
    'LayerElementVisibility',
  ],
  [Place.InNormals]: ['NormalsW'],
};

/**
 * Whether FBXLoader reads nothing from a record named `name` under `ancestors` (top-level
 * first): what loaderBytes leaves out, and loaderTree too (src/fbx/loader-tree.ts).
 */
export function unreadByFBXLoader(ancestors: readonly string[], name: string): boolean {
  const place =
    ancestors.length === 1 && ancestors[0] === 'Objects'
      ? Place.Object
      : ancestors.length === 2 && ancestors[0] === 'Objects' && ancestors[1] === 'Geometry'
        ? Place.InGeometry
        : ancestors.length === 3 && ancestors[1] === 'Geometry' && ancestors[2] === 'LayerElementNormal'
          ? Place.InNormals
          : Place.Other;
  return UNREAD[place]?.includes(name) ?? false;
}

/** Every node record kept and every edit, in file order; null on anything unexpected. */
function walk(b: Uint8Array): { nodes: NodeRecord[]; edits: Edit[]; contentEnd: number } | null {
  if (b.length < 27 + FOOTER || String.fromCharCode(...b.subarray(0, 20)) !== 'Kaydara FBX Binary  ') return null;
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const version = dv.getUint32(23, true);
  if (version < 6400 || version >= 20000) return null;
  const wide = version >= 7500;
  const headerSize = wide ? 25 : 13;
  const nodes: NodeRecord[] = [];
  const edits: Edit[] = [];
  const word = (p: number): number => (wide ? Number(dv.getBigUint64(p, true)) : dv.getUint32(p, true));
  const named = (at: number, length: number, name: string): boolean => {
    if (length !== name.length) return false;
    for (let i = 0; i < length; i++) if (b[at + i] !== name.charCodeAt(i)) return false;
    return true;
  };

  /** Reads the record at p, which must end by `limit`; returns its end, or -1 if it is not sound. */
  const record = (p: number, limit: number, depth: number, place: Place): number => {
    if (depth > MAX_DEPTH || p + headerSize > limit) return -1;
    const end = word(p);
    const count = word(p + (wide ? 8 : 4));
    const propsLength = word(p + (wide ? 16 : 8));
    const nameLength = b[p + headerSize - 1]!;
    if (end === 0) return p + headerSize; // a null record
    const nameAt = p + headerSize;
    const propsStart = nameAt + nameLength;
    const propsEnd = propsStart + propsLength;
    if (end > limit || end < propsEnd || propsStart > end) return -1;
    if (UNREAD[place]?.some((name) => named(nameAt, nameLength, name))) {
      edits.push({ from: p, to: end, size: 0 });
      return end;
    }
    let q = propsStart;
    for (let i = 0; i < count; i++) {
      if (q >= propsEnd) return -1;
      const type = b[q]!;
      q += 1;
      switch (type) {
        case 0x43:
        case 0x42:
        case 0x5a:
          q += 1;
          break; // C B Z
        case 0x59:
          q += 2;
          break; // Y
        case 0x49:
        case 0x46:
          q += 4;
          break; // I F
        case 0x44:
        case 0x4c:
          q += 8;
          break; // D L
        case 0x53:
        case 0x52: // S R
          if (q + 4 > propsEnd) return -1;
          q += 4 + dv.getUint32(q, true);
          break;
        case 0x66:
        case 0x64:
        case 0x6c:
        case 0x69:
        case 0x62:
        case 0x63: {
          // f d l i b c
          if (q + 12 > propsEnd) return -1;
          const n = dv.getUint32(q, true);
          const encoding = dv.getUint32(q + 4, true);
          const compressed = dv.getUint32(q + 8, true);
          const elem = type === 0x64 || type === 0x6c ? 8 : type === 0x62 || type === 0x63 ? 1 : 4;
          const size = n * elem;
          if (encoding === 1) {
            // Deflate expands at most ~1032:1; a larger claim is a lie we need not allocate for.
            if (size > compressed * 1032 + 1024) return -1;
            edits.push({ from: q + 12, to: q + 12 + compressed, size, array: true });
          } else if (encoding !== 0 || compressed !== size) return -1;
          q += 12 + compressed;
          break;
        }
        default:
          return -1;
      }
    }
    if (q !== propsEnd) return -1;
    nodes.push({ start: p, end, propsStart, propsEnd });
    const inner =
      depth === 0 && named(nameAt, nameLength, 'Objects')
        ? Place.Object
        : place === Place.Object && named(nameAt, nameLength, 'Geometry')
          ? Place.InGeometry
          : place === Place.InGeometry && named(nameAt, nameLength, 'LayerElementNormal')
            ? Place.InNormals
            : Place.Other;
    while (q < end) {
      const next = record(q, end, depth + 1, inner);
      if (next < 0) return -1;
      q = next;
    }
    return end;
  };

  let p = 27;
  while (!endOfContent(p, b.length)) {
    const next = record(p, b.length, 0, Place.Other);
    if (next < 0) return null;
    p = next;
  }
  return { nodes, edits, contentEnd: p };
}

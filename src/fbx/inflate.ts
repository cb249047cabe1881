import { unzlibSync } from 'fflate';

/**
 * Inflates a binary FBX file's compressed arrays before FBXLoader reads it, then hands it
 * the same values stored plain (encoding 0). FBXLoader calls fflate without telling it the
 * output size, so fflate grows its buffer as it goes: Samba Dancing's 778 arrays (3.3 MB
 * inflating to 7.3 MB) took 190-250 ms of Chromium's parse, and a small array about
 * 150 µs whatever its size (the stress scene has 10,000). Measured per array in Chromium,
 * fflate given the size takes 13 µs under 128 bytes and about 85 µs at 2.6 KB, where
 * DecompressionStream takes 55-100 µs for any small one and wins from about 4 KiB (1.8 ms
 * against 4.6 ms at 144 KB). Node's zlib is fastest at every size.
 *
 * The rewrite changes nothing else: node records, properties and their order are copied,
 * and only the lengths that grow (each array's, its node's property list and the end
 * offset of every node after it) are moved. Anything unexpected, an array that does not
 * inflate to its stated size above all, leaves the file as it was, so FBXLoader and the
 * preflight's damage report see the original bytes.
 */

/** Inflates one zlib stream that must come to exactly `size` bytes; rejects otherwise. */
export type Inflater = (compressed: Uint8Array, size: number) => Promise<Uint8Array> | Uint8Array;

export interface InflatedFile {
  /** The file with the inflated arrays stored plain. */
  bytes: ArrayBuffer;
  /** Each inflated array by the offset of its data in the input (after the 12-byte array header). */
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

interface ArrayRecord {
  /** Offset of the array header (element count, encoding, compressed length). */
  header: number;
  compressed: number;
  size: number;
}

/** Compressed arrays from this size go to DecompressionStream, smaller ones to fflate (see above). */
const STREAM_FROM = 4096;

/** Node's zlib in Node; elsewhere fflate for small arrays and DecompressionStream (where there is one) for large. */
export function platformInflater(): Inflater {
  const proc = (globalThis as { process?: { versions?: { node?: string }; getBuiltinModule?: (id: string) => unknown } }).process;
  const zlib = proc?.versions?.node && proc.getBuiltinModule ? (proc.getBuiltinModule('node:zlib') as { inflateSync(b: Uint8Array, o?: { maxOutputLength?: number }): Uint8Array } | undefined) : undefined;
  if (zlib) {
    return (compressed, size) => {
      const out = zlib.inflateSync(compressed, { maxOutputLength: size + 1 });
      if (out.length !== size) throw new Error(`inflates to ${out.length} bytes, expected ${size}`);
      return new Uint8Array(out.buffer, out.byteOffset, out.byteLength);
    };
  }
  const stream = typeof DecompressionStream === 'function';
  return (compressed, size) => (stream && compressed.length >= STREAM_FROM ? streamInflate(compressed, size) : sizedInflate(compressed, size));
}

export function sizedInflate(compressed: Uint8Array, size: number): Uint8Array {
  const out = unzlibSync(compressed, { out: new Uint8Array(size) });
  // fflate fills at most the buffer it is given, as FBXLoader reads at most the stated count; a stream that ends early comes back short.
  if (out.length !== size) throw new Error(`inflates to ${out.length} bytes, expected ${size}`);
  return out;
}

export async function streamInflate(compressed: Uint8Array, size: number): Promise<Uint8Array> {
  const stream = new DecompressionStream('deflate');
  const writer = stream.writable.getWriter();
  // Errors surface on the reader; the writer's own promises would only repeat them.
  writer.write(compressed as Uint8Array<ArrayBuffer>).catch(() => {});
  writer.close().catch(() => {});
  const reader = stream.readable.getReader();
  const out = new Uint8Array(size);
  let n = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    if (n + value.length > size) {
      void reader.cancel();
      throw new Error(`inflates to more than ${size} bytes`);
    }
    out.set(value, n);
    n += value.length;
  }
  if (n !== size) throw new Error(`inflates to ${n} bytes, expected ${size}`);
  return out;
}

/**
 * The file with its compressed arrays inflated, or null when there is nothing to do or it
 * cannot be done: an ASCII or big-endian file, no compressed arrays, or any array or record that is not what the file says.
 */
export async function inflateArrays(input: ArrayBuffer, inflate: Inflater = platformInflater()): Promise<InflatedFile | null> {
  const b = new Uint8Array(input);
  const walked = walk(b);
  if (!walked) return null;
  const { nodes, arrays, contentEnd } = walked;
  if (!arrays.length) return null;
  // Growth up to and including each array, for moving the offsets that follow it.
  const growth: number[] = [];
  let grown = 0;
  for (const a of arrays) growth.push((grown += a.size - a.compressed));
  const size = contentEnd + grown + FOOTER;
  if (size > MAX_OUTPUT) return null;
  /** How far a position in the input moves: the growth of every array whose data ends at or before it. */
  const shift = (pos: number): number => {
    let lo = 0;
    let hi = arrays.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (arrays[mid]!.header + 12 + arrays[mid]!.compressed <= pos) lo = mid + 1;
      else hi = mid;
    }
    return lo === 0 ? 0 : growth[lo - 1]!;
  };

  const inflated = new Map<number, Uint8Array>();
  try {
    for (const a of arrays) {
      const data = a.header + 12;
      const raw = await inflate(b.subarray(data, data + a.compressed), a.size);
      if (raw.length !== a.size) return null;
      inflated.set(data, raw);
    }
  } catch {
    return null;
  }

  const out = new Uint8Array(size);
  const dv = new DataView(out.buffer);
  let from = 0;
  let to = 0;
  for (const a of arrays) {
    const data = a.header + 12;
    out.set(b.subarray(from, data), to);
    to += data - from;
    dv.setUint32(to - 8, 0, true); // encoding: plain
    dv.setUint32(to - 4, a.size, true);
    out.set(inflated.get(data)!, to);
    to += a.size;
    from = data + a.compressed;
  }
  out.set(b.subarray(from, contentEnd), to);
  to += contentEnd - from;
  // The footer as it was, cut or padded to the length at which FBXLoader stops right there.
  out.set(b.subarray(contentEnd, Math.min(b.length, contentEnd + FOOTER)), to);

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
  return { bytes: out.buffer, arrays: inflated };
}

/** FBXLoader's own test for the end of the top-level records, so the rewrite ends where its parse does. */
function endOfContent(offset: number, size: number): boolean {
  return size % 16 === 0 ? ((offset + 160 + 16) & ~0xf) >= size : offset + 160 + 16 >= size;
}

/** Every node record and every compressed array worth inflating, in file order; null on anything unexpected. */
function walk(b: Uint8Array): { nodes: NodeRecord[]; arrays: ArrayRecord[]; contentEnd: number } | null {
  if (b.length < 27 + FOOTER || String.fromCharCode(...b.subarray(0, 20)) !== 'Kaydara FBX Binary  ') return null;
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const version = dv.getUint32(23, true);
  if (version < 6400 || version >= 20000) return null;
  const wide = version >= 7500;
  const headerSize = wide ? 25 : 13;
  const nodes: NodeRecord[] = [];
  const arrays: ArrayRecord[] = [];
  const word = (p: number): number => (wide ? Number(dv.getBigUint64(p, true)) : dv.getUint32(p, true));

  /** Reads the record at p, which must end by `limit`; returns its end, or -1 if it is not sound. */
  const record = (p: number, limit: number, depth: number): number => {
    if (depth > MAX_DEPTH || p + headerSize > limit) return -1;
    const end = word(p);
    const count = word(p + (wide ? 8 : 4));
    const propsLength = word(p + (wide ? 16 : 8));
    const nameLength = b[p + headerSize - 1]!;
    if (end === 0) return p + headerSize; // a null record
    const propsStart = p + headerSize + nameLength;
    const propsEnd = propsStart + propsLength;
    if (end > limit || end < propsEnd || propsStart > end) return -1;
    let q = propsStart;
    for (let i = 0; i < count; i++) {
      if (q >= propsEnd) return -1;
      const type = b[q]!;
      q += 1;
      switch (type) {
        case 0x43: case 0x42: case 0x5a: q += 1; break; // C B Z
        case 0x59: q += 2; break; // Y
        case 0x49: case 0x46: q += 4; break; // I F
        case 0x44: case 0x4c: q += 8; break; // D L
        case 0x53: case 0x52: // S R
          if (q + 4 > propsEnd) return -1;
          q += 4 + dv.getUint32(q, true);
          break;
        case 0x66: case 0x64: case 0x6c: case 0x69: case 0x62: case 0x63: { // f d l i b c
          if (q + 12 > propsEnd) return -1;
          const n = dv.getUint32(q, true);
          const encoding = dv.getUint32(q + 4, true);
          const compressed = dv.getUint32(q + 8, true);
          const elem = type === 0x64 || type === 0x6c ? 8 : type === 0x62 || type === 0x63 ? 1 : 4;
          const size = n * elem;
          if (encoding === 1) {
            // Deflate expands at most ~1032:1; a larger claim is a lie we need not allocate for.
            if (size > compressed * 1032 + 1024) return -1;
            arrays.push({ header: q, compressed, size });
          } else if (encoding !== 0 || compressed !== size) return -1;
          q += 12 + compressed;
          break;
        }
        default:
          return -1;
      }
    }
    if (q !== propsEnd) return -1;
    const node: NodeRecord = { start: p, end, propsStart, propsEnd };
    nodes.push(node);
    while (q < end) {
      const next = record(q, end, depth + 1);
      if (next < 0) return -1;
      q = next;
    }
    return end;
  };

  let p = 27;
  while (!endOfContent(p, b.length)) {
    const next = record(p, b.length, 0);
    if (next < 0) return null;
    p = next;
  }
  return { nodes, arrays, contentEnd: p };
}

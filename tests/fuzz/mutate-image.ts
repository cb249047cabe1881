// Mutants of images, by format (PNG, JPEG, TGA, BMP, GIF): the fields of each header that
// decoders size their work from (dimensions above all: a dimension bomb is a small file that
// declares a huge image), chunk and segment lengths, the data after them, and truncation.
// The same recipe always makes the same bytes (mutate.ts).
import { crc32 } from './bombs.ts';
import { recipeRng, type Mutant, type Recipe } from './mutate.ts';

type Rand = () => number;
const pick = <T>(rand: Rand, xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
const int = (rand: Rand, n: number) => Math.floor(rand() * n);

/** A header field: where it is, how wide, its byte order, and whether it is a dimension. */
interface Field {
  name: string;
  at: number;
  size: 1 | 2 | 4;
  big: boolean;
  dimension?: boolean;
}

/** Dimensions that make decoders allocate: past 16 and 32 bits, past the texture limit, zero. */
const DIMENSIONS = [0, 1, 8191, 8192, 8193, 16384, 20000, 32767, 32768, 65535, 65536, 0x7fffffff, 0xffffffff];
const VALUES = [0, 1, 2, 3, 4, 7, 8, 15, 16, 24, 32, 64, 127, 128, 255, 256, 0x7fff, 0xffff, 0x7fffffff, 0xffffffff];

export type ImageKind = 'png' | 'jpeg' | 'tga' | 'bmp' | 'gif';

export function imageKind(bytes: Uint8Array, name: string): ImageKind | null {
  if (bytes[0] === 0x89 && bytes[1] === 0x50) return 'png';
  if (bytes[0] === 0xff && bytes[1] === 0xd8) return 'jpeg';
  if (bytes[0] === 0x42 && bytes[1] === 0x4d) return 'bmp';
  if (bytes[0] === 0x47 && bytes[1] === 0x49 && bytes[2] === 0x46) return 'gif';
  return /\.tga$/i.test(name) ? 'tga' : null;
}

/** PNG chunks: where each starts (its length field), its type and data length. */
function pngChunks(b: Uint8Array): { at: number; type: string; length: number }[] {
  const out: { at: number; type: string; length: number }[] = [];
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  for (let p = 8; p + 12 <= b.length; ) {
    const length = dv.getUint32(p);
    out.push({ at: p, type: String.fromCharCode(...b.subarray(p + 4, p + 8)), length });
    p += 12 + length;
  }
  return out;
}

/** JPEG segments before the scan: marker offset and whether it is a start of frame. */
function jpegSegments(b: Uint8Array): { at: number; marker: number }[] {
  const out: { at: number; marker: number }[] = [];
  for (let p = 2; p + 4 <= b.length && b[p] === 0xff; ) {
    const marker = b[p + 1]!;
    out.push({ at: p, marker });
    if (marker === 0xda) break;
    p += 2 + ((b[p + 2]! << 8) | b[p + 3]!);
  }
  return out;
}

function fields(kind: ImageKind, b: Uint8Array): Field[] {
  const le = (name: string, at: number, size: 1 | 2 | 4, dimension = false): Field => ({
    name,
    at,
    size,
    big: false,
    dimension,
  });
  const be = (name: string, at: number, size: 1 | 2 | 4, dimension = false): Field => ({
    name,
    at,
    size,
    big: true,
    dimension,
  });
  switch (kind) {
    case 'png':
      return [
        be('width', 16, 4, true),
        be('height', 20, 4, true),
        be('bit depth', 24, 1),
        be('colour type', 25, 1),
        be('compression', 26, 1),
        be('filter', 27, 1),
        be('interlace', 28, 1),
      ];
    case 'jpeg': {
      const out: Field[] = [];
      for (const s of jpegSegments(b)) {
        out.push(be(`segment ${s.marker.toString(16)} length`, s.at + 2, 2));
        if (s.marker >= 0xc0 && s.marker <= 0xcf && s.marker !== 0xc4 && s.marker !== 0xc8 && s.marker !== 0xcc)
          out.push(
            be('precision', s.at + 4, 1),
            be('height', s.at + 5, 2, true),
            be('width', s.at + 7, 2, true),
            be('components', s.at + 9, 1),
            be('sampling', s.at + 11, 1),
          );
      }
      return out;
    }
    case 'tga':
      return [
        le('id length', 0, 1),
        le('colour map type', 1, 1),
        le('image type', 2, 1),
        le('colour map start', 3, 2),
        le('colour map length', 5, 2),
        le('colour map depth', 7, 1),
        le('width', 12, 2, true),
        le('height', 14, 2, true),
        le('depth', 16, 1),
        le('descriptor', 17, 1),
      ];
    case 'bmp':
      return [
        le('file size', 2, 4),
        le('data offset', 10, 4),
        le('header size', 14, 4),
        le('width', 18, 4, true),
        le('height', 22, 4, true),
        le('planes', 26, 2),
        le('bits per pixel', 28, 2),
        le('compression', 30, 4),
        le('image size', 34, 4),
        le('colours used', 46, 4),
      ];
    case 'gif': {
      const out = [le('screen width', 6, 2, true), le('screen height', 8, 2, true), le('flags', 10, 1)];
      const table = b[10]! & 0x80 ? 3 << ((b[10]! & 7) + 1) : 0;
      let p = 13 + table;
      while (p < b.length && b[p] === 0x21) {
        // Extensions: skip their sub-blocks to reach the image descriptor.
        p += 2;
        while (p < b.length && b[p]! > 0) p += 1 + b[p]!;
        p++;
      }
      if (b[p] === 0x2c)
        out.push(
          le('image left', p + 1, 2),
          le('image top', p + 3, 2),
          le('image width', p + 5, 2, true),
          le('image height', p + 7, 2, true),
          le('image flags', p + 9, 1),
          le('LZW code size', p + 10, 1),
          le('first block length', p + 11, 1),
        );
      return out;
    }
  }
}

function write(b: Uint8Array, f: Field, v: number): void {
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  if (f.at + f.size > b.length) return;
  if (f.size === 1) dv.setUint8(f.at, v & 0xff);
  else if (f.size === 2) dv.setUint16(f.at, v & 0xffff, !f.big);
  else dv.setUint32(f.at, v >>> 0, !f.big);
}

/** PNG readers check each chunk's CRC: half the mutants carry a mended one, so the header is read. */
function mendPngCrc(b: Uint8Array): void {
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  for (const c of pngChunks(b)) {
    const end = c.at + 8 + c.length;
    if (end + 4 > b.length) break;
    dv.setUint32(end, crc32(b.subarray(c.at + 4, end)));
  }
}

const KINDS = ['dimension', 'dimension', 'dimension', 'field', 'field', 'length', 'data', 'truncate'] as const;

/** A mutant of an image: one header field, a chunk or segment length, some data bytes, or its end. */
export function mutateImage(source: Uint8Array, r: Recipe): Mutant {
  const rand = recipeRng(r);
  const out = source.slice();
  const kind = imageKind(out, r.source);
  const what = pick(rand, KINDS);
  if (!kind || what === 'truncate') {
    const n = int(rand, out.length);
    return { bytes: out.slice(0, n), mutation: `truncate to ${n} bytes` };
  }
  const all = fields(kind, out).filter((f) => f.at + f.size <= out.length);
  const dims = all.filter((f) => f.dimension);
  let mutation: string;
  if ((what === 'dimension' && dims.length) || (what === 'field' && all.length)) {
    const f = pick(rand, what === 'dimension' ? dims : all);
    const v = pick(rand, what === 'dimension' ? DIMENSIONS : VALUES);
    write(out, f, v);
    // Both sides at once, now and then: a square bomb.
    const other = dims.find((d) => d !== f);
    if (what === 'dimension' && other && rand() < 0.4) write(out, other, v);
    mutation = `${kind} ${f.name} = ${v}`;
  } else if (what === 'length' && kind === 'png') {
    const c = pick(rand, pngChunks(out));
    const v = pick(rand, [0, 1, c.length - 1, c.length + 1, 0x7fffffff, 0xffffffff]);
    new DataView(out.buffer).setUint32(c.at, v >>> 0);
    mutation = `png ${c.type} length ${c.length} -> ${v >>> 0}`;
  } else {
    const from = Math.min(out.length - 1, kind === 'png' ? 33 : 18);
    const at: number[] = [];
    for (let k = 1 + int(rand, 4); k > 0; k--) {
      const p = from + int(rand, Math.max(1, out.length - from));
      out[p] = rand() < 0.5 ? out[p]! ^ (1 << int(rand, 8)) : pick(rand, [0, 0xff, 0x7f, 0x80]);
      at.push(p);
    }
    mutation = `${kind} data at ${at.join(',')}`;
  }
  if (kind === 'png' && rand() < 0.5) {
    mendPngCrc(out);
    mutation += ' (CRCs mended)';
  }
  return { bytes: out, mutation };
}

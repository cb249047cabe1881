// BC1/BC3 and ETC2 decoders written from the specifications (EXT_texture_compression_s3tc;
// the OpenGL ES 3.0 specification's ETC2 section, for the individual and differential modes
// valo writes), for the tests of src/image/bc.ts and src/image/etc.ts: the unit tests measure the
// encoders' error with them, and the browser tests hold a GPU's decoding to them.
import type { BlockFormat } from '../src/gl/texture.ts';
import type { RawImage } from '../src/gl/image-source.ts';

const expand5 = (v: number) => (v << 3) | (v >> 2);
const expand6 = (v: number) => (v << 2) | (v >> 4);
export const rgb565 = (c: number) => [expand5(c >> 11), expand6((c >> 5) & 63), expand5(c & 31)] as const;

/** Decodes BC1/BC3 blocks to RGBA8 as the specification describes (exact thirds, rounded). */
export function decodeBlocks(data: Uint8Array, width: number, height: number, format: BlockFormat): RawImage {
  if (format === 'etc2') return decodeEtc(data, width, height);
  const out = new Uint8Array(width * height * 4);
  const size = format === 'bc1' ? 8 : 16;
  const bw = Math.ceil(width / 4);
  for (let by = 0; by < Math.ceil(height / 4); by++)
    for (let bx = 0; bx < bw; bx++) {
      const o = (by * bw + bx) * size;
      const c = o + (format === 'bc3' ? 8 : 0);
      const c0 = data[c]! | (data[c + 1]! << 8),
        c1 = data[c + 2]! | (data[c + 3]! << 8);
      const p0 = rgb565(c0),
        p1 = rgb565(c1);
      const four = c0 > c1 || format === 'bc3';
      const pal = [
        [...p0, 255],
        [...p1, 255],
        four
          ? p0.map((v, i) => Math.round((2 * v + p1[i]!) / 3)).concat(255)
          : p0.map((v, i) => Math.round((v + p1[i]!) / 2)).concat(255),
        four ? p0.map((v, i) => Math.round((v + 2 * p1[i]!) / 3)).concat(255) : [0, 0, 0, 0],
      ];
      const bits = (data[c + 4]! | (data[c + 5]! << 8) | (data[c + 6]! << 16) | (data[c + 7]! << 24)) >>> 0;
      let alphas: number[] | null = null;
      let abits = 0n;
      if (format === 'bc3') {
        const a0 = data[o]!,
          a1 = data[o + 1]!;
        alphas = [a0, a1];
        for (let k = 1; k < 7; k++)
          alphas.push(
            a0 > a1 ? Math.round(((7 - k) * a0 + k * a1) / 7) : k <= 4 ? Math.round(((5 - k) * a0 + k * a1) / 5) : 0,
          );
        if (a0 <= a1) alphas[7] = 255;
        for (let k = 5; k >= 0; k--) abits = (abits << 8n) | BigInt(data[o + 2 + k]!);
      }
      for (let i = 0; i < 16; i++) {
        const x = bx * 4 + (i & 3),
          y = by * 4 + (i >> 2);
        if (x >= width || y >= height) continue;
        const p = pal[(bits >>> (2 * i)) & 3]!;
        const d = (y * width + x) * 4;
        out.set(p, d);
        if (alphas) out[d + 3] = alphas[Number((abits >> BigInt(3 * i)) & 7n)]!;
      }
    }
  return { width, height, data: out };
}

const ETC_TABLES = [
  [2, 8],
  [5, 17],
  [9, 29],
  [13, 42],
  [18, 60],
  [24, 80],
  [33, 106],
  [47, 183],
];

/** ETC2 RGB blocks in the individual and differential modes; T, H and planar blocks throw (valo never writes them). */
function decodeEtc(data: Uint8Array, width: number, height: number): RawImage {
  const out = new Uint8Array(width * height * 4);
  const bw = Math.ceil(width / 4);
  for (let by = 0; by < Math.ceil(height / 4); by++)
    for (let bx = 0; bx < bw; bx++) {
      const o = (by * bw + bx) * 8;
      const b = data.subarray(o, o + 8);
      const diff = (b[3]! >> 1) & 1,
        flip = b[3]! & 1;
      const tables = [b[3]! >> 5, (b[3]! >> 2) & 7];
      let bases: number[][];
      if (diff) {
        const c1 = [b[0]! >> 3, b[1]! >> 3, b[2]! >> 3];
        const d = [b[0]! & 7, b[1]! & 7, b[2]! & 7].map((v) => (v >= 4 ? v - 8 : v));
        const c2 = c1.map((v, i) => v + d[i]!);
        if (c2.some((v) => v < 0 || v > 31)) throw new Error(`block ${bx},${by}: a T, H or planar block`);
        bases = [c1, c2].map((c) => c.map((v) => (v << 3) | (v >> 2)));
      } else {
        bases = [
          [b[0]! >> 4, b[1]! >> 4, b[2]! >> 4],
          [b[0]! & 15, b[1]! & 15, b[2]! & 15],
        ].map((c) => c.map((v) => v * 17));
      }
      const msb = (b[4]! << 8) | b[5]!,
        lsb = (b[6]! << 8) | b[7]!;
      for (let p = 0; p < 16; p++) {
        const x = p >> 2,
          y = p & 3;
        const half = flip ? (y < 2 ? 0 : 1) : x < 2 ? 0 : 1;
        const [a, big] = ETC_TABLES[tables[half]!]!;
        const m = (((msb >> p) & 1) << 1) | ((lsb >> p) & 1);
        const offset = [a!, big!, -a!, -big!][m]!;
        const px = bx * 4 + x,
          py = by * 4 + y;
        if (px >= width || py >= height) continue;
        const d = (py * width + px) * 4;
        for (let c = 0; c < 3; c++) out[d + c] = Math.max(0, Math.min(255, bases[half]![c]! + offset));
        out[d + 3] = 255;
      }
    }
  return { width, height, data: out };
}

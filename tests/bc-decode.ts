// A BC1/BC3 decoder written from the EXT_texture_compression_s3tc specification, for the
// tests of src/gl/bc.ts: the unit tests measure the encoder's error with it, and the
// browser test holds a GPU's decoding to it.
import type { BlockFormat } from '../src/gl/bc.ts';
import type { RawImage } from '../src/gl/tga.ts';

const expand5 = (v: number) => (v << 3) | (v >> 2);
const expand6 = (v: number) => (v << 2) | (v >> 4);
export const rgb565 = (c: number) => [expand5(c >> 11), expand6((c >> 5) & 63), expand5(c & 31)] as const;

/** Decodes BC1/BC3 blocks to RGBA8 as the specification describes (exact thirds, rounded). */
export function decodeBlocks(data: Uint8Array, width: number, height: number, format: BlockFormat): RawImage {
  const out = new Uint8Array(width * height * 4);
  const size = format === 'bc1' ? 8 : 16;
  const bw = Math.ceil(width / 4);
  for (let by = 0; by < Math.ceil(height / 4); by++)
    for (let bx = 0; bx < bw; bx++) {
      const o = (by * bw + bx) * size;
      const c = o + (format === 'bc3' ? 8 : 0);
      const c0 = data[c]! | (data[c + 1]! << 8), c1 = data[c + 2]! | (data[c + 3]! << 8);
      const p0 = rgb565(c0), p1 = rgb565(c1);
      const four = c0 > c1 || format === 'bc3';
      const pal = [
        [...p0, 255],
        [...p1, 255],
        four ? p0.map((v, i) => Math.round((2 * v + p1[i]!) / 3)).concat(255) : p0.map((v, i) => Math.round((v + p1[i]!) / 2)).concat(255),
        four ? p0.map((v, i) => Math.round((v + 2 * p1[i]!) / 3)).concat(255) : [0, 0, 0, 0],
      ];
      const bits = (data[c + 4]! | (data[c + 5]! << 8) | (data[c + 6]! << 16) | (data[c + 7]! << 24)) >>> 0;
      let alphas: number[] | null = null;
      let abits = 0n;
      if (format === 'bc3') {
        const a0 = data[o]!, a1 = data[o + 1]!;
        alphas = [a0, a1];
        for (let k = 1; k < 7; k++) alphas.push(a0 > a1 ? Math.round(((7 - k) * a0 + k * a1) / 7) : k <= 4 ? Math.round(((5 - k) * a0 + k * a1) / 5) : 0);
        if (a0 <= a1) alphas[7] = 255;
        for (let k = 5; k >= 0; k--) abits = (abits << 8n) | BigInt(data[o + 2 + k]!);
      }
      for (let i = 0; i < 16; i++) {
        const x = bx * 4 + (i & 3), y = by * 4 + (i >> 2);
        if (x >= width || y >= height) continue;
        const p = pal[(bits >>> (2 * i)) & 3]!;
        const d = (y * width + x) * 4;
        out.set(p, d);
        if (alphas) out[d + 3] = alphas[Number((abits >> BigInt(3 * i)) & 7n)]!;
      }
    }
  return { width, height, data: out };
}

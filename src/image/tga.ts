import { ValoError } from '../errors.js';
import type { RawImage } from '../gl/image-source.js';

/**
 * Decodes Truevision TGA, which browsers cannot: colour-mapped, true-colour and greyscale,
 * raw or RLE, 8/15/16/24/32 bits, any origin. Returns RGBA8, top row first.
 */
export function decodeTGA(input: ArrayBuffer | Uint8Array, name = 'image.tga'): RawImage {
  const b = input instanceof Uint8Array ? input : new Uint8Array(input);
  const fail = (why: string): never => {
    throw new ValoError(
      'IMAGE_DECODE',
      `${name}: not a readable TGA file (${why}). Re-save it as PNG, or as an uncompressed 24/32-bit TGA.`,
    );
  };
  if (b.length < 18) fail('shorter than its 18-byte header');
  const idLength = b[0]!;
  const mapType = b[1]!;
  const imageType = b[2]!;
  const mapFirst = b[3]! | (b[4]! << 8);
  const mapLength = b[5]! | (b[6]! << 8);
  const mapDepth = b[7]!;
  const width = b[12]! | (b[13]! << 8);
  const height = b[14]! | (b[15]! << 8);
  const depth = b[16]!;
  const descriptor = b[17]!;
  const rle = imageType >= 9;
  const kind = imageType & 7; // 1 colour-mapped, 2 true-colour, 3 greyscale
  if (![1, 2, 3].includes(kind) || (imageType & ~0xb) !== 0) fail(`image type ${imageType}`);
  if (width === 0 || height === 0) fail('zero size');
  if (width * height > 16384 * 16384) fail(`size ${width}x${height} is too large`);
  if (kind === 1 && mapType !== 1) fail('colour-mapped image without a colour map');
  const validDepth =
    kind === 3
      ? depth === 8 || depth === 16
      : kind === 1
        ? depth === 8 || depth === 16
        : [15, 16, 24, 32].includes(depth);
  if (!validDepth) fail(`${depth} bits per pixel`);

  let p = 18 + idLength;
  let palette: Uint8Array | null = null;
  if (mapType === 1) {
    const entryBytes = Math.ceil(mapDepth / 8);
    if (![15, 16, 24, 32].includes(mapDepth)) fail(`colour map of ${mapDepth} bits`);
    if (p + mapLength * entryBytes > b.length) fail('colour map runs past the end');
    palette = new Uint8Array((mapFirst + mapLength) * 4);
    for (let i = 0; i < mapLength; i++) readColor(b, p + i * entryBytes, mapDepth, palette, (mapFirst + i) * 4);
    p += mapLength * entryBytes;
  }

  const bpp = Math.ceil(depth / 8);
  const count = width * height;
  // Pixels in file order, each `bpp` bytes.
  let pixels: Uint8Array;
  if (!rle) {
    if (p + count * bpp > b.length) fail('pixel data runs past the end');
    pixels = b.subarray(p, p + count * bpp);
  } else {
    pixels = new Uint8Array(count * bpp);
    let n = 0;
    while (n < count) {
      if (p >= b.length) fail('RLE data runs past the end');
      const header = b[p++]!;
      const run = (header & 0x7f) + 1;
      if (n + run > count) fail('RLE packet runs past the image');
      if (header & 0x80) {
        if (p + bpp > b.length) fail('RLE data runs past the end');
        for (let r = 0; r < run; r++) pixels.set(b.subarray(p, p + bpp), (n + r) * bpp);
        p += bpp;
      } else {
        if (p + run * bpp > b.length) fail('RLE data runs past the end');
        pixels.set(b.subarray(p, p + run * bpp), n * bpp);
        p += run * bpp;
      }
      n += run;
    }
  }

  const out = new Uint8Array(count * 4);
  const topDown = (descriptor & 0x20) !== 0;
  const rightToLeft = (descriptor & 0x10) !== 0;
  const alphaBits = descriptor & 0x0f;
  for (let y = 0; y < height; y++) {
    const row = topDown ? y : height - 1 - y;
    for (let x = 0; x < width; x++) {
      const col = rightToLeft ? width - 1 - x : x;
      const src = (y * width + x) * bpp;
      const dst = (row * width + col) * 4;
      if (kind === 2) {
        readColor(pixels, src, depth, out, dst);
        if (depth === 32 && alphaBits === 0) out[dst + 3] = 255;
      } else if (kind === 3) {
        const v = pixels[src]!;
        out[dst] = out[dst + 1] = out[dst + 2] = v;
        out[dst + 3] = depth === 16 ? pixels[src + 1]! : 255;
      } else {
        const index = depth === 16 ? pixels[src]! | (pixels[src + 1]! << 8) : pixels[src]!;
        if (!palette || index * 4 >= palette.length) fail(`colour index ${index} outside the colour map`);
        out.set(palette!.subarray(index * 4, index * 4 + 4), dst);
      }
    }
  }
  return { width, height, data: out };
}

/** TGA stores BGR(A); 15/16-bit pixels are 5:5:5 with an optional attribute bit. */
function readColor(src: Uint8Array, at: number, depth: number, out: Uint8Array, to: number): void {
  if (depth === 24 || depth === 32) {
    out[to] = src[at + 2]!;
    out[to + 1] = src[at + 1]!;
    out[to + 2] = src[at]!;
    out[to + 3] = depth === 32 ? src[at + 3]! : 255;
  } else {
    const v = src[at]! | (src[at + 1]! << 8);
    const five = (x: number): number => (((x & 31) * 255 + 15) / 31) | 0;
    out[to] = five(v >> 10);
    out[to + 1] = five(v >> 5);
    out[to + 2] = five(v);
    // Most writers leave the attribute bit clear even in opaque images, so it is not alpha.
    out[to + 3] = 255;
  }
}

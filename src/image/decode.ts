// Image bytes to pixels: the format told from the bytes, PNG, JPEG, GIF, BMP and WebP
// through the browser's decoder, TGA through valo's own (tga.ts).
import { ValoError } from '../errors.js';
import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import type { ImageSource } from '../gl/image-source.js';
import { decodeTGA } from './tga.js';

export type ImageFormat = 'png' | 'jpeg' | 'gif' | 'bmp' | 'webp' | 'tga';

const MIME: Record<Exclude<ImageFormat, 'tga'>, string> = {
  png: 'image/png',
  jpeg: 'image/jpeg',
  gif: 'image/gif',
  bmp: 'image/bmp',
  webp: 'image/webp',
};

/** Tells the format from the bytes, falling back to the file name (TGA has no magic number). */
export function sniffImageFormat(bytes: Uint8Array, name = ''): ImageFormat | null {
  const at = (i: number): number => bytes[i] ?? -1;
  if (at(0) === 0x89 && at(1) === 0x50 && at(2) === 0x4e && at(3) === 0x47) return 'png';
  if (at(0) === 0xff && at(1) === 0xd8 && at(2) === 0xff) return 'jpeg';
  if (at(0) === 0x47 && at(1) === 0x49 && at(2) === 0x46 && at(3) === 0x38) return 'gif';
  if (at(0) === 0x42 && at(1) === 0x4d) return 'bmp';
  if (
    at(0) === 0x52 &&
    at(1) === 0x49 &&
    at(2) === 0x46 &&
    at(3) === 0x46 &&
    at(8) === 0x57 &&
    at(9) === 0x45 &&
    at(10) === 0x42 &&
    at(11) === 0x50
  )
    return 'webp';
  if (/\.tga$/i.test(name)) return 'tga';
  // A TGA header is plausible: a known image type and a sane pixel depth.
  if (bytes.length >= 18 && [1, 2, 3, 9, 10, 11].includes(at(2)) && [8, 15, 16, 24, 32].includes(at(16))) return 'tga';
  return null;
}

/**
 * An image's size as its header declares it, before any pixel is decoded: what the texture
 * limits are checked against (src/limits.ts). Null where the header is not read (too short,
 * or a format without one here).
 */
export function declaredImageSize(bytes: Uint8Array, name = ''): { width: number; height: number } | null {
  const format = sniffImageFormat(bytes, name);
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const has = (n: number) => bytes.length >= n;
  switch (format) {
    case 'png':
      return has(24) ? { width: dv.getUint32(16), height: dv.getUint32(20) } : null;
    case 'gif':
      return has(10) ? { width: dv.getUint16(6, true), height: dv.getUint16(8, true) } : null;
    case 'bmp':
      return has(26) ? { width: Math.abs(dv.getInt32(18, true)), height: Math.abs(dv.getInt32(22, true)) } : null;
    case 'tga':
      return has(18) ? { width: dv.getUint16(12, true), height: dv.getUint16(14, true) } : null;
    case 'webp': {
      if (!has(30)) return null;
      const chunk = String.fromCharCode(bytes[12]!, bytes[13]!, bytes[14]!, bytes[15]!);
      if (chunk === 'VP8X')
        return { width: 1 + (dv.getUint32(24, true) & 0xffffff), height: 1 + (dv.getUint32(27, true) & 0xffffff) };
      if (chunk === 'VP8 ') return { width: dv.getUint16(26, true) & 0x3fff, height: dv.getUint16(28, true) & 0x3fff };
      if (chunk === 'VP8L') {
        const b = dv.getUint32(21, true);
        return { width: (b & 0x3fff) + 1, height: ((b >> 14) & 0x3fff) + 1 };
      }
      return null;
    }
    case 'jpeg': {
      // The first start-of-frame segment (SOF0 to SOF15, less DHT, JPG and DAC) holds the size.
      let p = 2;
      while (p + 9 <= bytes.length) {
        if (bytes[p] !== 0xff) return null;
        const marker = bytes[p + 1]!;
        if (marker === 0xff) {
          p++;
          continue;
        }
        if (marker >= 0xc0 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc)
          return { width: dv.getUint16(p + 7), height: dv.getUint16(p + 5) };
        if (marker === 0xd8 || (marker >= 0xd0 && marker <= 0xd7) || marker === 0x01) {
          p += 2;
          continue;
        }
        p += 2 + dv.getUint16(p + 2);
      }
      return null;
    }
    default:
      return null;
  }
}

/** Throws LimitError where an image's declared size passes the texture limits: before its pixels are decoded. */
export function checkImageSize(bytes: Uint8Array, name: string, limits: Limits = DEFAULT_LIMITS): void {
  const size = declaredImageSize(bytes, name);
  if (size)
    within(
      limits,
      'texturePixels',
      size.width * size.height,
      `${name}'s pixels (${size.width}×${size.height}, as its header declares)`,
    );
}

/**
 * Decodes image bytes: PNG, JPEG, GIF, BMP and WebP through the browser's decoder
 * (`createImageBitmap`, which workers have too), TGA through our own. Colours are left
 * as stored: no premultiplication and no colour-space conversion.
 */
export async function decodeImage(input: ArrayBuffer | Uint8Array, name = 'image'): Promise<ImageSource> {
  const bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
  const format = sniffImageFormat(bytes, name);
  if (!format) {
    throw new ValoError('IMAGE_FORMAT', `${name}: unknown image format. valo reads PNG, JPEG, BMP, GIF, WebP and TGA.`);
  }
  if (format === 'tga') return decodeTGA(bytes, name);
  if (typeof createImageBitmap !== 'function') {
    throw new ValoError('IMAGE_DECODER', `${name}: this environment has no image decoder (createImageBitmap).`);
  }
  try {
    const blob = new Blob([bytes as Uint8Array<ArrayBuffer>], { type: MIME[format] });
    return await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  } catch (e) {
    throw new ValoError(
      'IMAGE_DECODE',
      `${name}: the ${format.toUpperCase()} data could not be decoded; the file may be damaged.`,
      { cause: e },
    );
  }
}

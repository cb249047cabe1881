// Image bytes to pixels: the format told from the bytes, PNG, JPEG, GIF, BMP and WebP
// through the browser's decoder, TGA through valo's own (tga.ts).
import { ValoError } from '../errors.js';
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

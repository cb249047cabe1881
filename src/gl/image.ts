import { ValoError } from '../errors.js';
import { decodeTGA, type RawImage } from './tga.js';

export type { RawImage } from './tga.js';

/** Anything a texture can be made from. */
export type ImageSource = ImageBitmap | ImageData | HTMLImageElement | HTMLCanvasElement | OffscreenCanvas | RawImage;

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
  if (at(0) === 0x52 && at(1) === 0x49 && at(2) === 0x46 && at(3) === 0x46 && at(8) === 0x57 && at(9) === 0x45 && at(10) === 0x42 && at(11) === 0x50) return 'webp';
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
    throw new ValoError('IMAGE_DECODE', `${name}: the ${format.toUpperCase()} data could not be decoded; the file may be damaged.`, { cause: e });
  }
}

export function isRawImage(s: ImageSource): s is RawImage {
  return 'data' in s && !(typeof ImageData !== 'undefined' && s instanceof ImageData);
}

export function imageSize(s: ImageSource): { width: number; height: number } {
  if (typeof HTMLImageElement !== 'undefined' && s instanceof HTMLImageElement) return { width: s.naturalWidth, height: s.naturalHeight };
  return { width: s.width, height: s.height };
}

/** Box-filters RGBA8 pixels down to at most `max` on each side, keeping the aspect ratio. */
export function downscaleRaw(img: RawImage, max: number): RawImage {
  const scale = Math.min(1, max / Math.max(img.width, img.height));
  const w = Math.max(1, Math.floor(img.width * scale));
  const h = Math.max(1, Math.floor(img.height * scale));
  const out = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) {
    const y0 = Math.floor((y * img.height) / h);
    const y1 = Math.max(y0 + 1, Math.floor(((y + 1) * img.height) / h));
    for (let x = 0; x < w; x++) {
      const x0 = Math.floor((x * img.width) / w);
      const x1 = Math.max(x0 + 1, Math.floor(((x + 1) * img.width) / w));
      const sum = [0, 0, 0, 0];
      for (let sy = y0; sy < y1; sy++)
        for (let sx = x0; sx < x1; sx++)
          for (let c = 0; c < 4; c++) sum[c]! += img.data[(sy * img.width + sx) * 4 + c]!;
      const n = (y1 - y0) * (x1 - x0);
      for (let c = 0; c < 4; c++) out[(y * w + x) * 4 + c] = Math.round(sum[c]! / n);
    }
  }
  return { width: w, height: h, data: out };
}

/** Reads any image source back as RGBA8 pixels (through a 2D canvas for browser images). */
export function toRawImage(s: ImageSource): RawImage {
  if (isRawImage(s)) return s;
  if (typeof ImageData !== 'undefined' && s instanceof ImageData) return { width: s.width, height: s.height, data: s.data };
  const { width, height } = imageSize(s);
  const canvas = new OffscreenCanvas(width, height);
  const c2d = canvas.getContext('2d', { colorSpace: 'srgb' })!;
  c2d.drawImage(s as CanvasImageSource, 0, 0);
  return { width, height, data: c2d.getImageData(0, 0, width, height).data };
}

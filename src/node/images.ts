// Texture decoding for Node, which has no createImageBitmap: PNG (pngjs), JPEG (jpeg-js)
// and TGA (valo's own). Other formats get a clear error, and the texture its checker.
import { PNG } from 'pngjs';
import jpeg from 'jpeg-js';
import { ValoError } from '../errors.js';
import type { RawImage } from '../gl/image-source.js';
import { sniffImageFormat } from '../image/decode.js';
import { checkImageSize } from '../image/image-size.js';
import { DEFAULT_LIMITS, type Limits } from '../limits.js';
import { decodeTGA } from '../image/tga.js';

/**
 * Decodes a PNG, JPEG or TGA in Node. An image whose header declares more pixels than
 * `limits.texturePixels` is refused (ValoError `FBX_LIMIT`) before a pixel is decoded.
 */
export async function decodeImageNode(
  bytes: Uint8Array,
  name: string,
  limits: Limits = DEFAULT_LIMITS,
): Promise<RawImage> {
  checkImageSize(bytes, name, limits);
  const format = sniffImageFormat(bytes, name);
  try {
    if (format === 'png') {
      const png = PNG.sync.read(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength));
      return {
        width: png.width,
        height: png.height,
        data: new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.byteLength),
      };
    }
    if (format === 'jpeg') {
      const img = jpeg.decode(bytes, { useTArray: true, formatAsRGBA: true, maxMemoryUsageInMB: 1024 });
      return { width: img.width, height: img.height, data: img.data };
    }
  } catch (e) {
    throw new ValoError(
      'IMAGE_DECODE',
      `${name}: the ${format!.toUpperCase()} data could not be decoded; the file may be damaged.`,
      { cause: e },
    );
  }
  if (format === 'tga') return decodeTGA(bytes, name);
  throw new ValoError(
    'IMAGE_DECODER',
    `${name}: ${format ? format.toUpperCase() : 'this format'} cannot be decoded on the command line (PNG, JPEG and TGA can); re-save it as PNG, or convert in the viewer page.`,
  );
}

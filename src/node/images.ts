// Texture decoding for Node, which has no createImageBitmap: PNG (pngjs), JPEG (jpeg-js)
// and TGA (valo's own). Other formats get a clear error, and the texture its checker.
import { PNG } from 'pngjs';
import jpeg from 'jpeg-js';
import { ValoError } from '../errors.js';
import type { RawImage } from '../gl/image-source.js';
import { sniffImageFormat } from '../image/decode.js';
import { checkImageSize } from '../image/image-size.js';
import { DEFAULT_LIMITS, LimitError, type Limits } from '../limits.js';
import { decodeTGA } from '../image/tga.js';

/**
 * What jpeg-js holds while it decodes, per pixel: a typed array for every 8×8 block of each
 * component, the component lines and the RGBA result. Its own count leaves out each array's
 * overhead, so a JPEG is held to textureBytes by this estimate first (the fuzz harness found
 * an 8192×8192 header, inside texturePixels, that took a 2 GiB process down).
 */
const JPEG_WORKING_BYTES = 32;

/**
 * Decodes a PNG, JPEG or TGA in Node. An image whose header declares more pixels than
 * `limits.texturePixels`, or a JPEG whose decoding would take more than `limits.textureBytes`,
 * is refused (ValoError `FBX_LIMIT`) before a pixel is decoded.
 */
export async function decodeImageNode(
  bytes: Uint8Array,
  name: string,
  limits: Limits = DEFAULT_LIMITS,
): Promise<RawImage> {
  const size = checkImageSize(bytes, name, limits);
  const format = sniffImageFormat(bytes, name);
  if (format === 'jpeg' && size && size.width * size.height * JPEG_WORKING_BYTES > limits.textureBytes)
    throw new LimitError(
      'textureBytes',
      size.width * size.height * JPEG_WORKING_BYTES,
      limits.textureBytes,
      `the memory decoding ${name} takes (${size.width}×${size.height}, about ${JPEG_WORKING_BYTES} bytes a pixel in Node)`,
    );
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
      // jpeg-js's own count, about half of what it holds: the backstop where no header was read above.
      const maxMemoryUsageInMB = Math.max(1, Math.floor(limits.textureBytes / 2 / 1048576));
      const img = jpeg.decode(bytes, { useTArray: true, formatAsRGBA: true, maxMemoryUsageInMB });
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

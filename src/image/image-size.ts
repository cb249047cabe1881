// An image's size as its header declares it, read before any pixel is decoded: what the
// texture limits are held to (src/limits.ts). Kept apart from decode.ts, which the core
// bundle carries, since only the loaders need it.
import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import { sniffImageFormat } from './decode.js';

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

/**
 * Throws LimitError where an image's declared size passes the texture limits, before its
 * pixels are decoded; returns that size (null where the header is not read).
 */
export function checkImageSize(
  bytes: Uint8Array,
  name: string,
  limits: Limits = DEFAULT_LIMITS,
): { width: number; height: number } | null {
  const size = declaredImageSize(bytes, name);
  if (size)
    within(
      limits,
      'texturePixels',
      size.width * size.height,
      `${name}'s pixels (${size.width}×${size.height}, as its header declares)`,
    );
  return size;
}

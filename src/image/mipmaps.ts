// A texture's mip chain built on the CPU: a 2×2 box filter, in linear light for sRGB images
// (as GL asks of generateMipmap for sRGB textures). GPUs each build their own chain a little
// differently; a .valo file carries this one, so every device and both cores sample the
// same texels.
import type { ColorSpace, RawImage } from '../gl/image-source.js';

/** An sRGB-encoded channel (0..1) in linear light. */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

const TO_LINEAR = Float64Array.from({ length: 256 }, (_, i) => srgbToLinear(i / 255));

function toSrgbByte(linear: number): number {
  const c = linear <= 0.0031308 ? linear * 12.92 : 1.055 * Math.pow(linear, 1 / 2.4) - 0.055;
  return Math.max(0, Math.min(255, Math.round(c * 255)));
}

/** Levels 1 and down to 1×1 (level 0 is `image`); each is max(1, floor(size / 2)) of the one above. */
export function buildMipChain(image: RawImage, colorSpace: ColorSpace): RawImage[] {
  const levels: RawImage[] = [];
  let src = image;
  const srgb = colorSpace === 'srgb';
  while (src.width > 1 || src.height > 1) {
    const w = Math.max(1, src.width >> 1);
    const h = Math.max(1, src.height >> 1);
    const out = new Uint8Array(w * h * 4);
    // A dimension already at 1 is not halved: its one texel is used twice.
    const sx = src.width > 1 ? 1 : 0;
    const sy = src.height > 1 ? 1 : 0;
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) {
        const x0 = x * 2 * sx,
          y0 = y * 2 * sy;
        const at = [
          (y0 * src.width + x0) * 4,
          (y0 * src.width + x0 + sx) * 4,
          ((y0 + sy) * src.width + x0) * 4,
          ((y0 + sy) * src.width + x0 + sx) * 4,
        ];
        const o = (y * w + x) * 4;
        for (let c = 0; c < 3; c++) {
          if (srgb) {
            let sum = 0;
            for (const i of at) sum += TO_LINEAR[src.data[i + c]!]!;
            out[o + c] = toSrgbByte(sum / 4);
          } else {
            let sum = 0;
            for (const i of at) sum += src.data[i + c]!;
            out[o + c] = (sum + 2) >> 2;
          }
        }
        let alpha = 0;
        for (const i of at) alpha += src.data[i + 3]!;
        out[o + 3] = (alpha + 2) >> 2;
      }
    src = { width: w, height: h, data: out };
    levels.push(src);
  }
  return levels;
}

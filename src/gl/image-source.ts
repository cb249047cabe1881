// What a texture is made from: pixels in memory or a browser image, with their size. The
// GL layer uploads these; the codecs that make them are in src/image/.

/** Pixels in memory: RGBA8, top row first. */
export interface RawImage {
  width: number;
  height: number;
  data: Uint8Array | Uint8ClampedArray;
}

/** Anything a texture can be made from. */
export type ImageSource = ImageBitmap | ImageData | HTMLImageElement | HTMLCanvasElement | OffscreenCanvas | RawImage;

/** `srgb` colour maps are decoded to linear by the sampler; data maps (normals, masks) stay `linear`. */
export type ColorSpace = 'srgb' | 'linear';

export function isRawImage(s: ImageSource): s is RawImage {
  return 'data' in s && !(typeof ImageData !== 'undefined' && s instanceof ImageData);
}

export function imageSize(s: ImageSource): { width: number; height: number } {
  if (typeof HTMLImageElement !== 'undefined' && s instanceof HTMLImageElement)
    return { width: s.naturalWidth, height: s.naturalHeight };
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
  if (typeof ImageData !== 'undefined' && s instanceof ImageData)
    return { width: s.width, height: s.height, data: s.data };
  const { width, height } = imageSize(s);
  const canvas = new OffscreenCanvas(width, height);
  const c2d = canvas.getContext('2d', { colorSpace: 'srgb' })!;
  c2d.drawImage(s as CanvasImageSource, 0, 0);
  return { width, height, data: c2d.getImageData(0, 0, width, height).data };
}

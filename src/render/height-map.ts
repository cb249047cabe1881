import type { RawImage } from '../gl/image-source.js';

export const HEIGHT_MAP_SIZE = 128;

/**
 * The height texture user stages read as `uHeightMap` (the displacement example among
 * them): rows of pyramids, h = min(255, tri(x) · tri(y)) with tri(t) = |(t mod 32) − 16|,
 * in integers so both cores make the same bytes (native/src/render/height_map.cpp).
 */
export function heightMapImage(): RawImage {
  const tri = (t: number) => Math.abs((t & 31) - 16);
  const data = new Uint8Array(HEIGHT_MAP_SIZE * HEIGHT_MAP_SIZE * 4);
  for (let y = 0; y < HEIGHT_MAP_SIZE; y++) {
    for (let x = 0; x < HEIGHT_MAP_SIZE; x++) {
      const h = Math.min(255, tri(x) * tri(y));
      const p = (y * HEIGHT_MAP_SIZE + x) * 4;
      data[p] = data[p + 1] = data[p + 2] = h;
      data[p + 3] = 255;
    }
  }
  return { width: HEIGHT_MAP_SIZE, height: HEIGHT_MAP_SIZE, data };
}

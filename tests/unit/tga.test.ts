import { describe, expect, test } from 'vitest';
import { ValoError, decodeTGA, sniffImageFormat } from 'valo';

const header = (
  type: number,
  w: number,
  h: number,
  depth: number,
  descriptor: number,
  extra: Partial<Record<number, number>> = {},
) => {
  const b = [0, 0, type, 0, 0, 0, 0, 0, 0, 0, 0, 0, w & 255, w >> 8, h & 255, h >> 8, depth, descriptor];
  for (const [k, v] of Object.entries(extra)) b[Number(k)] = v!;
  return b;
};

describe('TGA decoder', () => {
  test('24-bit, bottom-left origin: rows are flipped to top-first, BGR to RGB', () => {
    const img = decodeTGA(Uint8Array.from([...header(2, 2, 2, 24, 0), 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255]));
    expect(Array.from(img.data)).toEqual([
      ...[0, 0, 255, 255, 255, 255, 255, 255], // top row: blue, white
      ...[255, 0, 0, 255, 0, 255, 0, 255], // bottom row: red, green
    ]);
  });

  test('32-bit top-left with alpha, and RLE packets', () => {
    const raw = decodeTGA(Uint8Array.from([...header(2, 1, 2, 32, 0x28), 1, 2, 3, 4, 5, 6, 7, 8]));
    expect(Array.from(raw.data)).toEqual([3, 2, 1, 4, 7, 6, 5, 8]);
    // RLE: a run of 3 red pixels then a raw packet of 1 green, 24-bit, top-left.
    const rle = decodeTGA(Uint8Array.from([...header(10, 4, 1, 24, 0x20), 0x82, 0, 0, 255, 0x00, 0, 255, 0]));
    expect(Array.from(rle.data)).toEqual([255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255]);
  });

  test('greyscale, 16-bit and colour-mapped images', () => {
    expect(Array.from(decodeTGA(Uint8Array.from([...header(3, 1, 1, 8, 0x20), 77])).data)).toEqual([77, 77, 77, 255]);
    // 16-bit 5:5:5: pure red is 0x7C00.
    expect(Array.from(decodeTGA(Uint8Array.from([...header(2, 1, 1, 16, 0x20), 0x00, 0x7c])).data)).toEqual([
      255, 0, 0, 255,
    ]);
    // Colour map of two 24-bit entries; the pixel picks entry 1 (green).
    const mapped = [...header(1, 1, 1, 8, 0x20, { 1: 1, 5: 2, 7: 24 }), 0, 0, 255, 0, 255, 0, 1];
    expect(Array.from(decodeTGA(Uint8Array.from(mapped)).data)).toEqual([0, 255, 0, 255]);
  });

  test('damaged files get a clear error, never a crash', () => {
    const bad = [
      new Uint8Array(5),
      Uint8Array.from([...header(2, 4, 4, 24, 0), 1, 2, 3]),
      Uint8Array.from([...header(10, 4, 4, 24, 0), 0xff]),
      Uint8Array.from(header(7, 1, 1, 24, 0)),
      Uint8Array.from([...header(1, 1, 1, 8, 0x20, { 1: 1, 5: 1, 7: 24 }), 0, 0, 255, 9]),
    ];
    for (const b of bad) {
      expect(() => decodeTGA(b, 'wood.tga')).toThrowError(ValoError);
      expect(() => decodeTGA(b, 'wood.tga')).toThrow(/^wood\.tga: /);
    }
  });

  test('formats are sniffed from bytes, TGA from its name or header', () => {
    expect(sniffImageFormat(Uint8Array.from([0x89, 0x50, 0x4e, 0x47]))).toBe('png');
    expect(sniffImageFormat(Uint8Array.from([0xff, 0xd8, 0xff, 0xe0]))).toBe('jpeg');
    expect(sniffImageFormat(new TextEncoder().encode('GIF89a'))).toBe('gif');
    expect(sniffImageFormat(new TextEncoder().encode('BM....'))).toBe('bmp');
    expect(sniffImageFormat(new TextEncoder().encode('RIFF\0\0\0\0WEBPVP8 '))).toBe('webp');
    expect(sniffImageFormat(new Uint8Array(4), 'C:\\tex\\WOOD.TGA')).toBe('tga');
    expect(sniffImageFormat(Uint8Array.from(header(2, 1, 1, 24, 0)))).toBe('tga');
    expect(sniffImageFormat(new Uint8Array(4), 'x.dds')).toBe(null);
  });
});

// BC1/BC3 compression (src/image/bc.ts): the block layout against a decoder written from the
// EXT_texture_compression_s3tc specification (tests/bc-decode.ts), and the error on the default scene's crate
// and on the corpus's colour maps. tests/gl/textures.test.ts checks the
// same blocks as a GPU decodes them.
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { blockByteLength, blockFormatFor, encodeBlocks, encodeBlocksAsync } from '../../src/image/bc.ts';
import type { RawImage } from '../../src/gl/image-source.ts';
import { decodeBlocks, rgb565 } from '../bc-decode.ts';
import { decodeTGA } from '../../src/image/tga.ts';
import { buildMipChain } from '../../src/image/mipmaps.ts';
import { decodeImageNode } from '../../src/node/images.ts';
import { crateTGA } from '../../scripts/default-scene.ts';

/** Peak signal-to-noise ratio over RGB (and alpha where asked), with the largest channel error. */
function error(a: RawImage, b: RawImage, alpha = false): { psnr: number; max: number } {
  let sum = 0,
    n = 0,
    max = 0;
  for (let i = 0; i < a.data.length; i++) {
    if (!alpha && (i & 3) === 3) continue;
    const d = a.data[i]! - b.data[i]!;
    sum += d * d;
    n++;
    max = Math.max(max, Math.abs(d));
  }
  const mse = sum / n;
  return { psnr: mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse), max };
}

/** 37×21 RGBA from integer arithmetic alone, made alike in native/tests/bc_test.cpp. */
function twinPattern(): RawImage {
  const w = 37,
    h = 21;
  const data = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++)
      data.set(
        [(x * 7 + y * 3) % 256, (x * x + y * 11) % 256, (x * y * 5) % 256, (255 - x * 6 + y) % 256],
        (y * w + x) * 4,
      );
  return { width: w, height: h, data };
}
const CRATE_DIGESTS = 'fed6b3ce 9ef709d2 fd0cbc57 457909fa 1d171b70 c81ba2d7 55d05c79';
const PATTERN_DIGEST = '55842703';
const CHECKER_DIGEST = 'ca3b2304';
const CRATE_ETC_DIGESTS = 'ae30d21f ff18cdfc 49a6528 247c6453 be234e6c 992b5ad2 963384b0';
const PATTERN_ETC_DIGEST = '514e253';
const CRATE_ETC_DECODED = 'c64dafcb';

const roundTrip = (img: RawImage, format = blockFormatFor(img)) =>
  decodeBlocks(encodeBlocks(img, format), img.width, img.height, format);

describe('BC1 and BC3 encoding', () => {
  test('sizes: 8 or 16 bytes a 4×4 block, partial blocks whole', () => {
    expect(blockByteLength(64, 64, 'bc1')).toBe(2048);
    expect(blockByteLength(2, 1, 'bc1')).toBe(8);
    expect(blockByteLength(5, 4, 'bc3')).toBe(32);
    const img = { width: 6, height: 3, data: new Uint8Array(6 * 3 * 4).fill(200) };
    expect(encodeBlocks(img, 'bc1').length).toBe(16);
  });

  test('flat blocks come back within 1 of their colour, at any colour', () => {
    let worst = 0;
    for (let v = 0; v < 256; v += 5) {
      const c = [v, (v * 7) % 256, 255 - v];
      const img = { width: 4, height: 4, data: new Uint8Array(64).map((_, i) => ((i & 3) === 3 ? 255 : c[i & 3]!)) };
      worst = Math.max(worst, error(img, roundTrip(img)).max);
    }
    expect(worst).toBeLessThanOrEqual(1);
  });

  test('two-colour blocks are exact where the colours are 565 colours', () => {
    const a = rgb565(0xf800 | (20 << 5) | 3),
      b = rgb565((3 << 11) | (50 << 5) | 28);
    const data = new Uint8Array(64);
    for (let i = 0; i < 16; i++) data.set([...(i % 3 === 0 ? a : b), 255], i * 4);
    const img = { width: 4, height: 4, data };
    expect(error(img, roundTrip(img)).max).toBe(0);
  });

  test("blocks whose colours the bounding box's diagonal does not separate: a red and green checker", () => {
    for (const [a, b] of [
      [
        [255, 0, 0],
        [0, 255, 0],
      ],
      [
        [200, 100, 0],
        [100, 200, 0],
      ],
    ] as const) {
      const data = new Uint8Array(64);
      for (let i = 0; i < 16; i++) data.set([...((i + (i >> 2)) % 2 ? a : b), 255], i * 4);
      const img = { width: 4, height: 4, data };
      // Two colours on one line: within 565's rounding (4 and 2 levels), not one flat colour.
      expect(error(img, roundTrip(img)).max).toBeLessThanOrEqual(4);
    }
  });

  test('gradients, edge blocks and alpha', () => {
    const w = 13,
      h = 7;
    const data = new Uint8Array(w * h * 4);
    // Colours on a line through RGB, as BC1 stores each block; alpha runs another way.
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) {
        const t = x * 13 + y * 5;
        data.set([t, 40 + t / 2, 255 - t, 255 - x * 10 - y * 3], (y * w + x) * 4);
      }
    const img = { width: w, height: h, data };
    expect(blockFormatFor(img)).toBe('bc3');
    const e = error(img, roundTrip(img), true);
    // Four steps over each block's span of 54: off by up to about a sixth of it.
    expect(e.psnr).toBeGreaterThan(35);
    expect(e.max).toBeLessThanOrEqual(12);
    // Opaque images take BC1; alpha that varies takes BC3, whose alpha is within half a step of 1/7.
    expect(blockFormatFor({ width: 1, height: 1, data: Uint8Array.of(1, 2, 3, 255) })).toBe('bc1');
    const back = roundTrip(img);
    for (let i = 3; i < data.length; i += 4)
      expect(Math.abs(back.data[i]! - data[i]!)).toBeLessThanOrEqual(Math.ceil(255 / 14));
  });

  test('encoding a slice at a time gives the same blocks, with turns between the slices', async () => {
    const img = twinPattern();
    let turns = 0;
    const counting = setInterval(() => turns++, 0);
    const sliced = await encodeBlocksAsync(img, 'bc3', 0); // one row of blocks a slice
    clearInterval(counting);
    expect(Array.from(sliced)).toEqual(Array.from(encodeBlocks(img, 'bc3')));
    expect(turns).toBeGreaterThan(0);
  });

  test("the default scene's crate: error stated in the README", () => {
    const crate = decodeTGA(crateTGA());
    for (const format of ['bc1', 'etc2'] as const) {
      const e = error(crate, roundTrip(crate, format));
      console.log(`${format}: crate 64x64, PSNR ${e.psnr.toFixed(1)} dB, largest channel error ${e.max}`);
      expect(e.psnr).toBeGreaterThan(32);
    }
  });

  test('etc2: flat blocks within a few levels, edge blocks, and only the modes ETC1 has', () => {
    let worst = 0;
    for (let v = 0; v < 256; v += 5) {
      const c = [v, (v * 7) % 256, 255 - v];
      const img = { width: 4, height: 4, data: new Uint8Array(64).map((_, i) => ((i & 3) === 3 ? 255 : c[i & 3]!)) };
      worst = Math.max(worst, error(img, roundTrip(img, 'etc2')).max);
    }
    // A 5-bit base (steps of about 8) and one offset for all three channels: off by up to
    // half a step where the channels round different ways, and the offset's 2 more.
    expect(worst).toBeLessThanOrEqual(6);
    const w = 13,
      h = 7;
    const data = new Uint8Array(w * h * 4);
    // Brightness running across the image, as ETC's offsets (one for all three channels) follow it.
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++)
        data.set([20 + x * 9 + y * 4, 50 + x * 9 + y * 4, 10 + x * 9 + y * 4, 255], (y * w + x) * 4);
    const img = { width: w, height: h, data };
    expect(encodeBlocks(img, 'etc2').length).toBe(blockByteLength(w, h, 'etc2'));
    // The decoder throws on T, H and planar blocks: every one of these is ETC1's.
    expect(error(img, roundTrip(img, 'etc2')).psnr).toBeGreaterThan(36);
  });

  test('the digests native/tests/bc_test.cpp holds the C++ twin to: both cores write the same blocks', () => {
    const fnv = (b: Uint8Array) => {
      let h = 2166136261;
      for (const x of b) h = Math.imul(h ^ x, 16777619);
      return (h >>> 0).toString(16);
    };
    const crate = decodeTGA(crateTGA());
    const crateDigests = [crate, ...buildMipChain(crate, 'srgb')].map((l) => fnv(encodeBlocks(l, 'bc1')));
    expect(crateDigests.join(' ')).toBe(CRATE_DIGESTS);
    expect(fnv(encodeBlocks(twinPattern(), 'bc3'))).toBe(PATTERN_DIGEST);
    // A red and green checker, whose axis comes from the channel that varies most.
    const checker = new Uint8Array(64);
    for (let i = 0; i < 16; i++) checker.set(i % 2 ? [255, 0, 0, 255] : [0, 255, 0, 255], i * 4);
    expect(fnv(encodeBlocks({ width: 4, height: 4, data: checker }, 'bc1'))).toBe(CHECKER_DIGEST);
    expect([crate, ...buildMipChain(crate, 'srgb')].map((l) => fnv(encodeBlocks(l, 'etc2'))).join(' ')).toBe(
      CRATE_ETC_DIGESTS,
    );
    expect(fnv(encodeBlocks(twinPattern(), 'etc2'))).toBe(PATTERN_ETC_DIGEST);
    // What llvmpipe must read back from the crate's ETC2 blocks (ETC decodes exactly).
    expect(fnv(decodeBlocks(encodeBlocks(crate, 'etc2'), 64, 64, 'etc2').data as Uint8Array)).toBe(CRATE_ETC_DECODED);
  });

  const corpus = '../shared/corpus';
  test.skipIf(!existsSync(corpus))('corpus colour maps: PSNR and speed', async () => {
    const files = [
      'ufbx/images/barbarian.png',
      'ufbx/images/maze.png',
      'ufbx/textures/marvelous_quad_diffuse_100-1.png',
      'threejs-via-cx20/warrior/100820_kl_npc_d_512.png',
      'threejs-via-cx20/archer/ArcherRi01.png',
      'threejs-via-cx20/monkey.fbm/UVTexture.png',
    ];
    for (const f of files) {
      const img = await decodeImageNode(readFileSync(`${corpus}/${f}`), f);
      const s3tc = blockFormatFor(img);
      for (const format of s3tc === 'bc1' ? (['bc1', 'etc2'] as const) : ([s3tc] as const)) {
        const t0 = performance.now();
        const blocks = encodeBlocks(img, format);
        const ms = performance.now() - t0;
        const e = error(img, decodeBlocks(blocks, img.width, img.height, format), format === 'bc3');
        console.log(
          `${format}: ${f} ${img.width}x${img.height}, PSNR ${e.psnr.toFixed(1)} dB, largest channel error ${e.max}, ${((ms / (img.width * img.height)) * 1e6).toFixed(0)} ms a megapixel`,
        );
        // The maze (one-texel black lines over three colours) is the worst: about 27 dB.
        expect(e.psnr).toBeGreaterThan(26);
      }
    }
  });
});

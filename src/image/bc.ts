// S3TC block compression (BC1 for opaque images, BC3 where alpha varies): 4 and 8 bits a
// texel against RGBA8's 32. It is lossy, so only textures asked for it are compressed
// (`Texture`'s `compress`, the Renderer's `compressTextures`). Each 4×4 block takes its
// endpoints on the colours' principal axis, then refines them by least squares for the
// chosen indices (the method of stb_dxt and squish's range fit); flat blocks use endpoint
// pairs whose one-third point comes within 1 of the colour. Errors are measured in
// tests/unit/bc.test.ts and given in docs/api.md.
// Devices without S3TC (phones) get ETC2 instead, from etc.ts.
import type { RawImage } from '../gl/image-source.js';
import type { BlockFormat } from '../gl/texture.js';
import { encodeEtcRows } from './etc.js';

/** Bytes of one mip level: 8 (BC1, ETC2) or 16 (BC3) per 4×4 block, partial blocks whole. */
export function blockByteLength(width: number, height: number, format: BlockFormat): number {
  return Math.ceil(width / 4) * Math.ceil(height / 4) * (format === 'bc3' ? 16 : 8);
}

/** BC3 where some texel is not fully opaque, BC1 otherwise. */
export function blockFormatFor(img: RawImage): BlockFormat {
  const d = img.data;
  for (let i = 3; i < d.length; i += 4) if (d[i] !== 255) return 'bc3';
  return 'bc1';
}

const expand5 = (v: number): number => (v << 3) | (v >> 2);
const expand6 = (v: number): number => (v << 2) | (v >> 4);

/**
 * For each 8-bit value, the endpoint pair (packed hi << 8 | lo) whose point at one third,
 * (2·hi + lo) / 3, comes nearest: a flat block is then off by at most about 1 rather than
 * by the 565 step.
 */
function flatTable(bits: number): Uint16Array {
  const n = 1 << bits;
  const expand = bits === 5 ? expand5 : expand6;
  const t = new Uint16Array(256);
  for (let v = 0; v < 256; v++) {
    let best = Infinity;
    for (let hi = 0; hi < n; hi++)
      for (let lo = 0; lo < n; lo++) {
        // Endpoints far apart pick up a decoder's rounding of the third; keep them near.
        const e = Math.abs((2 * expand(hi) + expand(lo)) / 3 - v) + Math.abs(expand(hi) - expand(lo)) * 0.03;
        if (e < best) {
          best = e;
          t[v] = (hi << 8) | lo;
        }
      }
  }
  return t;
}
let FLAT5: Uint16Array | null = null;
let FLAT6: Uint16Array | null = null;

/** Scratch shared by every block: 16 texels as RGBA floats. */
const px = new Float64Array(64);
const idx = new Uint8Array(16);
const bestIdx = new Uint8Array(16);

/** Copies the 4×4 block at (bx, by) into `px`, repeating edge texels where the image ends. */
function gather(img: RawImage, bx: number, by: number): void {
  const { width, height, data } = img;
  for (let y = 0; y < 4; y++) {
    const sy = Math.min(by * 4 + y, height - 1);
    for (let x = 0; x < 4; x++) {
      const sx = Math.min(bx * 4 + x, width - 1);
      const s = (sy * width + sx) * 4;
      const o = (y * 4 + x) * 4;
      px[o] = data[s]!;
      px[o + 1] = data[s + 1]!;
      px[o + 2] = data[s + 2]!;
      px[o + 3] = data[s + 3]!;
    }
  }
}

const pack565 = (r: number, g: number, b: number): number => {
  const q = (v: number, m: number): number => Math.max(0, Math.min(m, Math.round((v * m) / 255)));
  return (q(r, 31) << 11) | (q(g, 63) << 5) | q(b, 31);
};

const palette = new Float64Array(12);

/** Fills `idx` with each texel's nearest of the four colours c0, c1, ⅔c0+⅓c1, ⅓c0+⅔c1; returns the squared error. */
function assign(c0: number, c1: number): number {
  const r0 = expand5(c0 >> 11),
    g0 = expand6((c0 >> 5) & 63),
    b0 = expand5(c0 & 31);
  const r1 = expand5(c1 >> 11),
    g1 = expand6((c1 >> 5) & 63),
    b1 = expand5(c1 & 31);
  palette[0] = r0;
  palette[1] = g0;
  palette[2] = b0;
  palette[3] = r1;
  palette[4] = g1;
  palette[5] = b1;
  palette[6] = (2 * r0 + r1) / 3;
  palette[7] = (2 * g0 + g1) / 3;
  palette[8] = (2 * b0 + b1) / 3;
  palette[9] = (r0 + 2 * r1) / 3;
  palette[10] = (g0 + 2 * g1) / 3;
  palette[11] = (b0 + 2 * b1) / 3;
  let total = 0;
  for (let i = 0; i < 16; i++) {
    const r = px[i * 4]!,
      g = px[i * 4 + 1]!,
      b = px[i * 4 + 2]!;
    let best = Infinity,
      which = 0;
    for (let k = 0; k < 4; k++) {
      const dr = r - palette[k * 3]!,
        dg = g - palette[k * 3 + 1]!,
        db = b - palette[k * 3 + 2]!;
      const e = dr * dr + dg * dg + db * db;
      if (e < best) {
        best = e;
        which = k;
      }
    }
    idx[i] = which;
    total += best;
  }
  return total;
}

/** Weight of c0 for each index. */
const W0 = [1, 0, 2 / 3, 1 / 3];

/**
 * Endpoints that minimise the squared error for the indices in `idx` (least squares on
 * c0·w + c1·(1 − w) per channel), packed 565; null when the indices do not tell them apart.
 */
function refine(): [number, number] | null {
  let aa = 0,
    ab = 0,
    bb = 0;
  let ar = 0,
    ag = 0,
    abl = 0,
    br = 0,
    bg = 0,
    bbl = 0;
  for (let i = 0; i < 16; i++) {
    const w = W0[idx[i]!]!,
      v = 1 - w;
    aa += w * w;
    ab += w * v;
    bb += v * v;
    const r = px[i * 4]!,
      g = px[i * 4 + 1]!,
      b = px[i * 4 + 2]!;
    ar += w * r;
    ag += w * g;
    abl += w * b;
    br += v * r;
    bg += v * g;
    bbl += v * b;
  }
  const det = aa * bb - ab * ab;
  if (Math.abs(det) < 1e-9) return null;
  const f = 1 / det;
  const c0 = pack565((ar * bb - br * ab) * f, (ag * bb - bg * ab) * f, (abl * bb - bbl * ab) * f);
  const c1 = pack565((br * aa - ar * ab) * f, (bg * aa - ag * ab) * f, (bbl * aa - abl * ab) * f);
  return [c0, c1];
}

/** Writes the BC1 colour block for `px` at `out[o]`, always in four-colour mode (c0 > c1). */
function colourBlock(out: Uint8Array, o: number): void {
  let mr = 0,
    mg = 0,
    mb = 0;
  let minR = 255,
    minG = 255,
    minB = 255,
    maxR = 0,
    maxG = 0,
    maxB = 0;
  for (let i = 0; i < 16; i++) {
    const r = px[i * 4]!,
      g = px[i * 4 + 1]!,
      b = px[i * 4 + 2]!;
    mr += r;
    mg += g;
    mb += b;
    if (r < minR) minR = r;
    if (r > maxR) maxR = r;
    if (g < minG) minG = g;
    if (g > maxG) maxG = g;
    if (b < minB) minB = b;
    if (b > maxB) maxB = b;
  }
  let c0: number, c1: number;
  let err: number;
  if (minR === maxR && minG === maxG && minB === maxB) {
    const t5 = (FLAT5 ??= flatTable(5)),
      t6 = (FLAT6 ??= flatTable(6));
    const r = t5[maxR]!,
      g = t6[maxG]!,
      b = t5[maxB]!;
    c0 = ((r >> 8) << 11) | ((g >> 8) << 5) | (b >> 8);
    c1 = ((r & 255) << 11) | ((g & 255) << 5) | (b & 255);
    err = assign(c0, c1);
  } else {
    mr /= 16;
    mg /= 16;
    mb /= 16;
    let crr = 0,
      crg = 0,
      crb = 0,
      cgg = 0,
      cgb = 0,
      cbb = 0;
    for (let i = 0; i < 16; i++) {
      const r = px[i * 4]! - mr,
        g = px[i * 4 + 1]! - mg,
        b = px[i * 4 + 2]! - mb;
      crr += r * r;
      crg += r * g;
      crb += r * b;
      cgg += g * g;
      cgb += g * b;
      cbb += b * b;
    }
    // The principal axis by power iteration, starting from the bounding box's diagonal, or,
    // where the covariance maps that to nothing (a red and green checker), from the channel
    // that varies most.
    let ax = maxR - minR,
      ay = maxG - minG,
      az = maxB - minB;
    for (let k = 0; k < 6; k++) {
      const x = crr * ax + crg * ay + crb * az;
      const y = crg * ax + cgg * ay + cgb * az;
      const z = crb * ax + cgb * ay + cbb * az;
      const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
      if (m < 1e-12) {
        if (k > 0) break;
        ax = crr >= cgg && crr >= cbb ? 1 : 0;
        ay = ax === 0 && cgg >= cbb ? 1 : 0;
        az = ax === 0 && ay === 0 ? 1 : 0;
        continue;
      }
      ax = x / m;
      ay = y / m;
      az = z / m;
    }
    let lo = Infinity,
      hi = -Infinity,
      iLo = 0,
      iHi = 0;
    for (let i = 0; i < 16; i++) {
      const d = px[i * 4]! * ax + px[i * 4 + 1]! * ay + px[i * 4 + 2]! * az;
      if (d < lo) {
        lo = d;
        iLo = i;
      }
      if (d > hi) {
        hi = d;
        iHi = i;
      }
    }
    c0 = pack565(px[iHi * 4]!, px[iHi * 4 + 1]!, px[iHi * 4 + 2]!);
    c1 = pack565(px[iLo * 4]!, px[iLo * 4 + 1]!, px[iLo * 4 + 2]!);
    err = assign(c0, c1);
    bestIdx.set(idx);
    for (let pass = 0; pass < 2 && err > 0; pass++) {
      const r = refine();
      if (!r || (r[0] === c0 && r[1] === c1)) break;
      const e = assign(r[0], r[1]);
      if (e >= err) break;
      [c0, c1] = r;
      err = e;
      bestIdx.set(idx);
    }
    idx.set(bestIdx);
  }
  if (c0 < c1) {
    [c0, c1] = [c1, c0];
    for (let i = 0; i < 16; i++) idx[i]! ^= 1;
  } else if (c0 === c1) {
    // Equal endpoints would select three-colour mode, where index 3 is black.
    idx.fill(0);
  }
  let bits = 0;
  for (let i = 15; i >= 0; i--) bits = (bits << 2) | idx[i]!;
  out[o] = c0 & 255;
  out[o + 1] = c0 >> 8;
  out[o + 2] = c1 & 255;
  out[o + 3] = c1 >> 8;
  out[o + 4] = bits & 255;
  out[o + 5] = (bits >>> 8) & 255;
  out[o + 6] = (bits >>> 16) & 255;
  out[o + 7] = bits >>> 24;
}

/** Writes the BC3 alpha block for `px` at `out[o]`: endpoints at the block's extremes, eight steps between. */
function alphaBlock(out: Uint8Array, o: number): void {
  let a0 = 0,
    a1 = 255;
  for (let i = 0; i < 16; i++) {
    const a = px[i * 4 + 3]!;
    if (a > a0) a0 = a;
    if (a < a1) a1 = a;
  }
  out[o] = a0;
  out[o + 1] = a1;
  let lo = 0,
    hi = 0; // 48 bits of 3-bit indices, in two halves of 24
  for (let i = 0; i < 16; i++) {
    let k = 0;
    if (a0 > a1) {
      // Step t from a0 (t = 0) to a1 (t = 7); index 0 is a0, 1 is a1, 2..7 are t = 1..6.
      const t = Math.round(((a0 - px[i * 4 + 3]!) * 7) / (a0 - a1));
      k = t === 0 ? 0 : t === 7 ? 1 : t + 1;
    }
    if (i < 8) lo |= k << (3 * i);
    else hi |= k << (3 * (i - 8));
  }
  out[o + 2] = lo & 255;
  out[o + 3] = (lo >> 8) & 255;
  out[o + 4] = (lo >> 16) & 255;
  out[o + 5] = hi & 255;
  out[o + 6] = (hi >> 8) & 255;
  out[o + 7] = (hi >> 16) & 255;
}

/** Encodes rows of blocks [from, to) of `img` into `out`. */
function encodeRows(img: RawImage, format: BlockFormat, out: Uint8Array, from: number, to: number): void {
  if (format === 'etc2') return encodeEtcRows(img, out, from, to);
  const bw = Math.ceil(img.width / 4);
  const size = format === 'bc3' ? 16 : 8;
  for (let by = from; by < to; by++)
    for (let bx = 0; bx < bw; bx++) {
      gather(img, bx, by);
      const o = (by * bw + bx) * size;
      if (format === 'bc3') {
        alphaBlock(out, o);
        colourBlock(out, o + 8);
      } else colourBlock(out, o);
    }
}

/** Compresses an RGBA8 image (top row first, as uploaded) to BC1 or BC3 blocks, row by row of blocks. */
export function encodeBlocks(img: RawImage, format: BlockFormat): Uint8Array {
  const out = new Uint8Array(blockByteLength(img.width, img.height, format));
  encodeRows(img, format, out, 0, Math.ceil(img.height / 4));
  return out;
}

/**
 * The same blocks, encoded in slices of about `sliceMs` with the page given a turn between
 * them, so a large texture (docs/api.md gives the encode times) never holds it in one task.
 */
export async function encodeBlocksAsync(img: RawImage, format: BlockFormat, sliceMs = 8): Promise<Uint8Array> {
  const out = new Uint8Array(blockByteLength(img.width, img.height, format));
  const rows = Math.ceil(img.height / 4);
  for (let from = 0; from < rows; ) {
    const t0 = performance.now();
    // At least one row of blocks a slice, however short the slice.
    do {
      encodeRows(img, format, out, from, from + 1);
      from++;
    } while (from < rows && performance.now() - t0 < sliceMs);
    if (from < rows) await new Promise((r) => setTimeout(r, 0));
  }
  return out;
}

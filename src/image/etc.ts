// ETC2 RGB blocks for devices without S3TC (phones: WEBGL_compressed_texture_etc), 4 bits a
// texel. Only ETC2's ETC1-compatible modes are written, individual and differential (each
// differential delta kept in range, so no block reads as T, H or planar). Each half of a
// 4×4 block, split side by side or one above the other, whichever fits better, takes its
// mean colour as the base and the intensity table whose four offsets come nearest.
// Opaque images only: ETC2's alpha (EAC) is not written, so those stay RGBA8.
import type { RawImage } from '../gl/image-source.js';

/** ETC1's intensity tables: each row's small and large offset (index 0: +a, 1: +b, 2: −a, 3: −b). */
const TABLES = [
  [2, 8],
  [5, 17],
  [9, 29],
  [13, 42],
  [18, 60],
  [24, 80],
  [33, 106],
  [47, 183],
] as const;

const OFFSETS = TABLES.map(([a, b]) => [a, b, -a, -b] as const);

const px = new Int32Array(48); // 16 texels' RGB, column-major (index x·4 + y, as ETC numbers them)
const modifier = new Uint8Array(16);
const best = new Uint8Array(16);

/** The table fitHalf chose last. */
let fittedTable = 0;

/** Squared error of one half with base (r, g, b) and its best table (left in `fittedTable`); its texels' offsets go to `out`. */
function fitHalf(half: readonly number[], r: number, g: number, b: number, out: Uint8Array): number {
  // Where base + offset stays in 0..255 on every channel, the error is exactly
  // Σd² + 2·o·Σd + 3·o² (d = base − texel); only offsets that clamp need each channel.
  const lo = Math.min(r, g, b),
    hi = Math.max(r, g, b);
  let bestError = Infinity;
  let bestTable = 0;
  for (let t = 0; t < 8; t++) {
    const offsets = OFFSETS[t]!;
    let total = 0;
    for (let i = 0; i < 8; i++) {
      const p = half[i]!;
      const dr = r - px[p * 3]!,
        dg = g - px[p * 3 + 1]!,
        db = b - px[p * 3 + 2]!;
      const sum = dr + dg + db,
        squares = dr * dr + dg * dg + db * db;
      let e = Infinity,
        which = 0;
      for (let m = 0; m < 4; m++) {
        const o = offsets[m]!;
        let err: number;
        if (lo + o >= 0 && hi + o <= 255) err = squares + 2 * o * sum + 3 * o * o;
        else {
          const er = Math.min(255, Math.max(0, r + o)) - px[p * 3]!;
          const eg = Math.min(255, Math.max(0, g + o)) - px[p * 3 + 1]!;
          const eb = Math.min(255, Math.max(0, b + o)) - px[p * 3 + 2]!;
          err = er * er + eg * eg + eb * eb;
        }
        if (err < e) {
          e = err;
          which = m;
        }
      }
      modifier[p] = which;
      total += e;
      if (total >= bestError) break;
    }
    if (total < bestError) {
      bestError = total;
      bestTable = t;
      for (let i = 0; i < 8; i++) out[half[i]!] = modifier[half[i]!]!;
    }
  }
  fittedTable = bestTable;
  return bestError;
}

const HALVES = [
  // flip 0: left (x < 2) and right columns; flip 1: top (y < 2) and bottom rows.
  [
    [0, 1, 2, 3, 4, 5, 6, 7],
    [8, 9, 10, 11, 12, 13, 14, 15],
  ],
  [
    [0, 1, 4, 5, 8, 9, 12, 13],
    [2, 3, 6, 7, 10, 11, 14, 15],
  ],
] as const;

const expand4 = (v: number): number => (v << 4) | v;
const expand5 = (v: number): number => (v << 3) | (v >> 2);
const q = (v: number, max: number): number => Math.max(0, Math.min(max, Math.round((v * max) / 255)));

const trial = new Uint8Array(16);
const mean = new Float64Array(6);
const header = new Uint8Array(4);
const base = new Int32Array(6); // both halves' quantised bases

/** Writes the block in `px` at `out[o]`. */
function block(out: Uint8Array, o: number): void {
  let bestError = Infinity;
  for (let flip = 0; flip < 2; flip++) {
    const halves = HALVES[flip]!;
    mean.fill(0);
    for (let h = 0; h < 2; h++) {
      const half = halves[h]!;
      for (let i = 0; i < 8; i++) for (let c = 0; c < 3; c++) mean[h * 3 + c]! += px[half[i]! * 3 + c]! / 8;
    }
    // Differential (5-bit bases, the second within -4..3 of the first) where the halves are
    // that close; individual (4-bit bases) always.
    for (let diff = 1; diff >= 0; diff--) {
      const max = diff ? 31 : 15;
      for (let c = 0; c < 6; c++) base[c] = q(mean[c]!, max);
      if (diff) {
        let fits = true;
        for (let c = 0; c < 3; c++) {
          const d = base[3 + c]! - base[c]!;
          if (d < -4 || d > 3) fits = false;
        }
        if (!fits) continue;
      }
      const x = diff ? expand5 : expand4;
      const e0 = fitHalf(halves[0], x(base[0]!), x(base[1]!), x(base[2]!), trial);
      const t0 = fittedTable;
      const e1 = fitHalf(halves[1], x(base[3]!), x(base[4]!), x(base[5]!), trial);
      const t1 = fittedTable;
      if (e0 + e1 < bestError) {
        bestError = e0 + e1;
        for (let c = 0; c < 3; c++)
          header[c] = diff ? (base[c]! << 3) | ((base[3 + c]! - base[c]!) & 7) : (base[c]! << 4) | base[3 + c]!;
        header[3] = (t0 << 5) | (t1 << 2) | (diff << 1) | flip;
        best.set(trial);
      }
    }
  }
  out.set(header, o);
  let msb = 0,
    lsb = 0;
  for (let p = 0; p < 16; p++) {
    msb |= (best[p]! >> 1) << p;
    lsb |= (best[p]! & 1) << p;
  }
  out[o + 4] = msb >> 8;
  out[o + 5] = msb & 255;
  out[o + 6] = lsb >> 8;
  out[o + 7] = lsb & 255;
}

/** Encodes rows of blocks [from, to) of an opaque RGBA8 image (top row first) as ETC2 RGB into `out`. */
export function encodeEtcRows(img: RawImage, out: Uint8Array, from: number, to: number): void {
  const { width, height, data } = img;
  const bw = Math.ceil(width / 4);
  for (let by = from; by < to; by++)
    for (let bx = 0; bx < bw; bx++) {
      for (let x = 0; x < 4; x++)
        for (let y = 0; y < 4; y++) {
          const sx = Math.min(bx * 4 + x, width - 1),
            sy = Math.min(by * 4 + y, height - 1);
          const s = (sy * width + sx) * 4,
            d = (x * 4 + y) * 3;
          px[d] = data[s]!;
          px[d + 1] = data[s + 1]!;
          px[d + 2] = data[s + 2]!;
        }
      block(out, (by * bw + bx) * 8);
    }
}

// Mutants of zips: the end record, the central directory's entries and their local headers
// (sizes, method, flags, name and extra lengths, where each entry's data is), entries made to
// share their data or to declare far more than they hold (zip bombs), the data itself, and
// truncation. The same recipe always makes the same bytes (mutate.ts).
import { recipeRng, type Mutant, type Recipe } from './mutate.ts';

type Rand = () => number;
const pick = <T>(rand: Rand, xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
const int = (rand: Rand, n: number) => Math.floor(rand() * n);

const HOSTILE_U32 = [0, 1, 2, 0x7fffffff, 0x80000000, 0xfffffff0, 0xffffffff] as const;
const HOSTILE_U16 = [0, 1, 2, 0x7fff, 0x8000, 0xffff] as const;

interface Entry {
  /** The central directory entry's offset. */
  at: number;
  local: number;
  compressed: number;
  size: number;
}

interface Layout {
  end: number;
  dirAt: number;
  dirSize: number;
  entries: Entry[];
}

function layout(b: Uint8Array): Layout | null {
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  let end = -1;
  for (let p = b.length - 22; p >= Math.max(0, b.length - 22 - 0xffff); p--)
    if (dv.getUint32(p, true) === 0x06054b50) {
      end = p;
      break;
    }
  if (end < 0) return null;
  const dirSize = dv.getUint32(end + 12, true);
  const dirAt = dv.getUint32(end + 16, true);
  const entries: Entry[] = [];
  for (let p = dirAt; p + 46 <= end && dv.getUint32(p, true) === 0x02014b50; ) {
    entries.push({
      at: p,
      local: dv.getUint32(p + 42, true),
      compressed: dv.getUint32(p + 20, true),
      size: dv.getUint32(p + 24, true),
    });
    p += 46 + dv.getUint16(p + 28, true) + dv.getUint16(p + 30, true) + dv.getUint16(p + 32, true);
  }
  return { end, dirAt, dirSize, entries };
}

const KINDS = [
  'entry-size',
  'entry-size',
  'bomb',
  'bomb',
  'overlap',
  'duplicate',
  'entry-offset',
  'entry-method',
  'entry-flags',
  'entry-lengths',
  'local',
  'end-record',
  'data',
  'truncate',
] as const;

/** A mutant of a zip archive, changed in one way. */
export function mutateZip(source: Uint8Array, r: Recipe): Mutant {
  const rand = recipeRng(r);
  let out = source.slice();
  const z = layout(out);
  const kind = pick(rand, KINDS);
  if (!z || !z.entries.length || kind === 'truncate') {
    const n = int(rand, out.length);
    return { bytes: out.slice(0, n), mutation: `truncate to ${n} bytes` };
  }
  let dv = new DataView(out.buffer);
  const e = pick(rand, z.entries);
  const other = pick(rand, z.entries);
  switch (kind) {
    case 'entry-size': {
      const field = pick(rand, [20, 24] as const);
      const v = pick(rand, [...HOSTILE_U32, e.size + 1, Math.max(0, e.size - 1), e.compressed + 1]);
      dv.setUint32(e.at + field, v >>> 0, true);
      if (rand() < 0.5 && e.local + 30 <= out.length) dv.setUint32(e.local + field - 2, v >>> 0, true);
      return { bytes: out, mutation: `${field === 20 ? 'compressed' : 'size'} of entry @${e.at} -> ${v >>> 0}` };
    }
    case 'bomb': {
      // Declared sizes at and past the ratio limit (src/limits.ts, zipRatio 1032), or huge.
      const v = Math.min(0xffffffff, pick(rand, [1031, 1032, 1033, 4096, 1 << 20]) * Math.max(1, e.compressed));
      dv.setUint32(e.at + 24, v, true);
      if (e.local + 30 <= out.length) dv.setUint32(e.local + 22, v, true);
      return { bytes: out, mutation: `bomb: entry @${e.at} declares ${v} bytes from ${e.compressed}` };
    }
    case 'overlap': {
      dv.setUint32(e.at + 42, other.local, true);
      return { bytes: out, mutation: `entry @${e.at} points at the data of entry @${other.at}` };
    }
    case 'duplicate': {
      // One central entry repeated n times, the end record counting them: many names, one stream.
      const len = (z.entries[z.entries.indexOf(e) + 1]?.at ?? z.dirAt + z.dirSize) - e.at;
      const n = 1 + int(rand, 200);
      const copy = out.subarray(e.at, e.at + len);
      const grown = new Uint8Array(out.length + n * len);
      grown.set(out.subarray(0, z.end));
      for (let k = 0; k < n; k++) grown.set(copy, z.end + k * len);
      grown.set(out.subarray(z.end), z.end + n * len);
      const gv = new DataView(grown.buffer);
      const at = z.end + n * len;
      gv.setUint16(at + 8, (z.entries.length + n) & 0xffff, true);
      gv.setUint16(at + 10, (z.entries.length + n) & 0xffff, true);
      gv.setUint32(at + 12, z.dirSize + n * len, true);
      out = grown;
      dv = gv;
      return { bytes: out, mutation: `entry @${e.at} repeated ${n} times` };
    }
    case 'entry-offset': {
      const v = pick(rand, [...HOSTILE_U32, e.local + 1, z.dirAt, z.end]);
      dv.setUint32(e.at + 42, v >>> 0, true);
      return { bytes: out, mutation: `local offset of entry @${e.at} -> ${v >>> 0}` };
    }
    case 'entry-method': {
      const v = pick(rand, [0, 1, 8, 9, 12, 14, 99, 0xffff]);
      dv.setUint16(e.at + 10, v, true);
      if (rand() < 0.5 && e.local + 30 <= out.length) dv.setUint16(e.local + 8, v, true);
      return { bytes: out, mutation: `method of entry @${e.at} -> ${v}` };
    }
    case 'entry-flags': {
      const v = pick(rand, [0, 1, 8, 0x800, 0x809, 0xffff]);
      dv.setUint16(e.at + 8, v, true);
      if (e.local + 30 <= out.length) dv.setUint16(e.local + 6, v, true);
      return { bytes: out, mutation: `flags of entry @${e.at} -> ${v}` };
    }
    case 'entry-lengths': {
      const field = pick(rand, [28, 30, 32] as const);
      const v = pick(rand, HOSTILE_U16);
      dv.setUint16(e.at + field, v, true);
      return {
        bytes: out,
        mutation: `${{ 28: 'name', 30: 'extra', 32: 'comment' }[field]} length of entry @${e.at} -> ${v}`,
      };
    }
    case 'local': {
      if (e.local + 30 > out.length) return { bytes: out, mutation: 'no local header' };
      const field = pick(rand, [0, 18, 22, 26, 28] as const);
      const wide = field === 0 || field === 18 || field === 22;
      const v = wide ? pick(rand, HOSTILE_U32) : pick(rand, HOSTILE_U16);
      if (wide) dv.setUint32(e.local + field, v >>> 0, true);
      else dv.setUint16(e.local + field, v, true);
      return { bytes: out, mutation: `local header @${e.local} field ${field} -> ${v >>> 0}` };
    }
    case 'end-record': {
      const field = pick(rand, [8, 10, 12, 16, 20] as const);
      const wide = field === 12 || field === 16;
      const v = wide ? pick(rand, [...HOSTILE_U32, z.dirAt + 1]) : pick(rand, HOSTILE_U16);
      if (wide) dv.setUint32(z.end + field, v >>> 0, true);
      else dv.setUint16(z.end + field, v, true);
      return { bytes: out, mutation: `end record field ${field} -> ${v >>> 0}` };
    }
    case 'data': {
      const from = Math.min(e.local + 30, out.length - 1);
      const to = Math.max(from + 1, Math.min(z.dirAt, from + e.compressed + 16));
      const at: number[] = [];
      for (let k = 1 + int(rand, 4); k > 0; k--) {
        const p = from + int(rand, to - from);
        if (p < out.length) out[p] = out[p]! ^ (1 << int(rand, 8));
        at.push(p);
      }
      return { bytes: out, mutation: `data bytes at ${at.join(',')}` };
    }
  }
}

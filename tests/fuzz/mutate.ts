// Structure-aware mutants of FBX (binary and ASCII) and .valo files. A mutant is named by
// its recipe, (source, seed, index): the same recipe always makes the same bytes, so a
// failure replays exactly, and corpus-derived inputs never need to be stored.
import { BINARY_MAGIC } from '../../src/fbx/fbx-tree.ts';

export interface Recipe {
  source: string;
  seed: number;
  index: number;
}

export interface Mutant {
  bytes: Uint8Array;
  /** What was done, for the report: `json-number meshes.0.stride = 4294967296`. */
  mutation: string;
}

/** mulberry32: small, fast and the same on every platform. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** One generator per recipe: the seed and index mixed so neighbouring indices differ. */
export function recipeRng(r: Recipe): () => number {
  return rng(Math.imul(r.seed ^ 0x9e3779b9, 0x85ebca6b) ^ Math.imul(r.index + 1, 0xc2b2ae35));
}

type Rand = () => number;
const pick = <T>(rand: Rand, xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
const int = (rand: Rand, n: number) => Math.floor(rand() * n);

/** Values that break readers: zero, negatives, just past 16 and 32 bits, fractions, huge. */
const HOSTILE_NUMBERS = [
  0,
  -1,
  1,
  2.5,
  3,
  15,
  16,
  255,
  256,
  16385,
  65535,
  65536,
  2 ** 31 - 1,
  2 ** 31,
  2 ** 32,
  2 ** 32 + 16,
  2 ** 53,
  1e308,
  -1e308,
  1e-300,
] as const;
const HOSTILE_U32 = [0, 1, 2, 15, 16, 31, 32, 33, 0x7fffffff, 0x80000000, 0xfffffff0, 0xffffffff] as const;

function flipBytes(rand: Rand, bytes: Uint8Array, from: number, to: number, count: number): string {
  const out: number[] = [];
  if (to <= from) return 'no bytes';
  for (let k = 0; k < count; k++) {
    const at = from + int(rand, to - from);
    bytes[at] = rand() < 0.5 ? bytes[at]! ^ (1 << int(rand, 8)) : pick(rand, [0, 0xff, 0x7f, 0x80]);
    out.push(at);
  }
  return `at ${out.join(',')}`;
}

function truncate(rand: Rand, bytes: Uint8Array): Mutant {
  const n = int(rand, bytes.byteLength);
  return { bytes: bytes.slice(0, n), mutation: `truncate to ${n} bytes` };
}

// ---- .valo -------------------------------------------------------------------------------

interface ValoParts {
  header: Uint8Array;
  json: unknown;
  bin: Uint8Array;
}

function valoParts(bytes: Uint8Array): ValoParts {
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const jo = dv.getUint32(16, true);
  const jl = dv.getUint32(20, true);
  const bo = dv.getUint32(24, true);
  const bl = dv.getUint32(28, true);
  return {
    header: bytes.slice(0, 32),
    json: JSON.parse(new TextDecoder().decode(bytes.subarray(jo, jo + jl))),
    bin: bytes.slice(bo, bo + bl),
  };
}

function valoBytes(p: ValoParts, jsonText = JSON.stringify(p.json)): Uint8Array {
  const text = new TextEncoder().encode(jsonText);
  const jl = Math.ceil(text.byteLength / 16) * 16;
  const out = new Uint8Array(32 + jl + p.bin.byteLength);
  out.set(p.header);
  out.fill(0x20, 32, 32 + jl);
  out.set(text, 32);
  out.set(p.bin, 32 + jl);
  const dv = new DataView(out.buffer);
  dv.setUint32(16, 32, true);
  dv.setUint32(20, jl, true);
  dv.setUint32(24, 32 + jl, true);
  dv.setUint32(28, p.bin.byteLength, true);
  return out;
}

type Path = (string | number)[];
function paths(
  x: unknown,
  prefix: Path = [],
  out: { path: Path; value: unknown }[] = [],
): { path: Path; value: unknown }[] {
  out.push({ path: prefix, value: x });
  if (Array.isArray(x)) x.forEach((v, i) => paths(v, [...prefix, i], out));
  else if (x && typeof x === 'object') for (const [k, v] of Object.entries(x)) paths(v, [...prefix, k], out);
  return out;
}
function parentOf(root: unknown, path: Path): Record<string | number, unknown> {
  let x = root as Record<string | number, unknown>;
  for (const k of path.slice(0, -1)) x = x[k] as Record<string | number, unknown>;
  return x;
}

const VALO_MUTATIONS = [
  'json-number',
  'json-number',
  'json-number',
  'json-drop',
  'json-drop',
  'json-type',
  'json-list',
  'header',
  'bin-bytes',
  'raw-bytes',
  'truncate',
  'alias',
  'deep',
  'json-text',
  'json-nest',
] as const;

/** A mutant of a .valo file: its JSON, header or binary chunk changed in one way. */
export function mutateValo(source: Uint8Array, r: Recipe): Mutant {
  const rand = recipeRng(r);
  const kind = pick(rand, VALO_MUTATIONS);
  const p = valoParts(source);
  const all = paths(p.json).filter((e) => e.path.length > 0);
  switch (kind) {
    case 'json-number': {
      const nums = all.filter((e) => typeof e.value === 'number');
      const e = pick(rand, nums);
      const v = pick(rand, HOSTILE_NUMBERS);
      parentOf(p.json, e.path)[e.path.at(-1)!] = v;
      return { bytes: valoBytes(p), mutation: `json-number ${e.path.join('.')} = ${v}` };
    }
    case 'json-drop': {
      const keyed = all.filter((e) => typeof e.path.at(-1) === 'string');
      const e = pick(rand, keyed);
      delete parentOf(p.json, e.path)[e.path.at(-1)!];
      return { bytes: valoBytes(p), mutation: `json-drop ${e.path.join('.')}` };
    }
    case 'json-type': {
      const e = pick(rand, all);
      const v = pick(rand, [null, 'x', true, [], {}, 0, [0, 0, 0]] as unknown[]);
      parentOf(p.json, e.path)[e.path.at(-1)!] = v;
      return { bytes: valoBytes(p), mutation: `json-type ${e.path.join('.')} = ${JSON.stringify(v)}` };
    }
    case 'json-list': {
      const lists = all.filter((e) => Array.isArray(e.value) && (e.value as unknown[]).length > 0);
      if (!lists.length) return truncate(rand, source);
      const e = pick(rand, lists);
      const list = e.value as unknown[];
      const k = int(rand, list.length);
      const how = pick(rand, ['duplicate', 'remove', 'reverse'] as const);
      if (how === 'duplicate') list.splice(k, 0, structuredClone(list[k]));
      else if (how === 'remove') list.splice(k, 1);
      else list.reverse();
      return { bytes: valoBytes(p), mutation: `json-list ${how} ${e.path.join('.')}[${k}]` };
    }
    case 'header': {
      const out = source.slice();
      const field = pick(rand, [8, 12, 16, 20, 24, 28]);
      const dv = new DataView(out.buffer);
      const old = dv.getUint32(field, true);
      const v = rand() < 0.5 ? pick(rand, HOSTILE_U32) : (old + pick(rand, [-16, -1, 1, 16, source.byteLength])) >>> 0;
      dv.setUint32(field, v, true);
      return { bytes: out, mutation: `header @${field} ${old} -> ${v}` };
    }
    case 'bin-bytes': {
      const n = 1 + int(rand, 8);
      const where = flipBytes(rand, p.bin, 0, p.bin.byteLength, n);
      return { bytes: valoBytes(p), mutation: `bin-bytes ${n} ${where}` };
    }
    case 'raw-bytes': {
      const out = source.slice();
      const n = 1 + int(rand, 4);
      return {
        bytes: out,
        mutation: `raw-bytes ${flipBytes(rand, out, 0, Math.min(out.byteLength, 32 + new DataView(out.buffer).getUint32(20, true)), n)}`,
      };
    }
    case 'truncate':
      return truncate(rand, source);
    case 'alias': {
      // Views that name other bytes, or the same bytes many times over (the copy budget).
      const doc = p.json as { meshes?: { vertices: unknown; indices: unknown }[]; textures?: { pixels: unknown }[] };
      const meshes = doc.meshes ?? [];
      if (!meshes.length) return truncate(rand, source);
      const a = pick(rand, meshes);
      const b = pick(rand, meshes);
      const how = pick(rand, ['same-vertices', 'swap-views', 'many-copies'] as const);
      if (how === 'same-vertices') a.vertices = structuredClone(b.vertices);
      else if (how === 'swap-views') [a.vertices, a.indices] = [a.indices, a.vertices];
      else
        for (let k = 0; k < 200; k++)
          meshes.push({
            ...structuredClone(a),
            bounds: { min: [k, 0, 0], max: [k + 1, 1, 1] },
          } as (typeof meshes)[number]);
      return { bytes: valoBytes(p), mutation: `alias ${how}` };
    }
    case 'deep': {
      const doc = p.json as { nodes?: { name: string; parent: number; matrix: number[]; visible: boolean }[] };
      const nodes = doc.nodes ?? [];
      const count = pick(rand, [1000, 1030, 5000]);
      const start = nodes.length;
      for (let k = 0; k < count; k++)
        nodes.push({
          name: `n${k}`,
          parent: start + k - 1 < 0 ? 0 : start + k - 1,
          matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
          visible: true,
        });
      return { bytes: valoBytes(p), mutation: `deep chain of ${count} nodes` };
    }
    case 'json-nest': {
      // Nesting far deeper than a recursive parser or reviver survives, where a reader ignores it or not.
      const depth = pick(rand, [3000, 100_000]);
      const [open, close] = rand() < 0.5 ? ['[', ']'] : ['{"a":', '}'];
      const deep = open.repeat(depth) + (open === '[' ? '' : '0') + close.repeat(depth);
      const text = JSON.stringify(p.json);
      const at = rand() < 0.5 ? '"extra":' : '"name":';
      const mutated =
        at === '"extra":' ? `{"extra":${deep},${text.slice(1)}` : text.replace('"name":', `"name":${deep},"was":`);
      return { bytes: valoBytes(p, mutated), mutation: `json-nest ${depth} ${open} at ${at}` };
    }
    case 'json-text': {
      // Text-level damage the JSON parsers must agree on.
      const text = JSON.stringify(p.json);
      const at = int(rand, text.length);
      const insert = pick(rand, ['\\ud800', '1e400', '\u0000', ',', '}', '"', '\ufeff', '-0', '[]'] as const);
      const mutated =
        insert === '\\ud800'
          ? text.replace(/"name":"/, '"name":"\\ud800')
          : text.slice(0, at) + insert + text.slice(at);
      return { bytes: valoBytes(p, mutated), mutation: `json-text insert ${JSON.stringify(insert)} at ${at}` };
    }
  }
}

// ---- binary FBX --------------------------------------------------------------------------

interface RecordInfo {
  at: number;
  wide: boolean;
  props: { at: number; type: string }[];
}

/** The record and property positions of a binary FBX file, walked without trusting much. */
function fbxRecords(b: Uint8Array): RecordInfo[] {
  const dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const version = dv.getUint32(23, true);
  const wide = version >= 7500;
  const out: RecordInfo[] = [];
  const head = wide ? 25 : 13;
  const walk = (at: number, end: number, depth: number): void => {
    while (at + head <= end && depth < 64 && out.length < 100_000) {
      const endOffset = wide ? Number(dv.getBigUint64(at, true)) : dv.getUint32(at, true);
      const numProps = wide ? Number(dv.getBigUint64(at + 8, true)) : dv.getUint32(at + 4, true);
      const propLen = wide ? Number(dv.getBigUint64(at + 16, true)) : dv.getUint32(at + 8, true);
      const nameLen = b[at + head - 1]!;
      if (endOffset === 0) return;
      if (endOffset > b.byteLength || endOffset <= at) return;
      const info: RecordInfo = { at, wide, props: [] };
      out.push(info);
      let p = at + head + nameLen;
      for (let k = 0; k < numProps && p < b.byteLength; k++) {
        const type = String.fromCharCode(b[p]!);
        info.props.push({ at: p, type });
        const size: Record<string, number> = { Y: 2, C: 1, I: 4, F: 4, D: 8, L: 8 };
        if (size[type]) p += 1 + size[type];
        else if ('fdlib'.includes(type)) p += 13 + dv.getUint32(p + 9, true);
        else if (type === 'S' || type === 'R') p += 5 + dv.getUint32(p + 1, true);
        else break;
      }
      walk(at + head + nameLen + propLen, endOffset, depth + 1);
      at = endOffset;
    }
  };
  walk(27, b.byteLength, 0);
  return out;
}

const FBX_BINARY_MUTATIONS = [
  'record-length',
  'record-length',
  'prop-type',
  'array-length',
  'array-encoding',
  'array-compressed',
  'zlib',
  'zlib',
  'name-length',
  'string-length',
  'raw-bytes',
  'truncate',
] as const;

function setU32(b: Uint8Array, at: number, v: number): void {
  new DataView(b.buffer, b.byteOffset).setUint32(at, v >>> 0, true);
}
function getU32(b: Uint8Array, at: number): number {
  return new DataView(b.buffer, b.byteOffset).getUint32(at, true);
}

/** A mutant of a binary FBX file: one record header, property or array changed. */
export function mutateFBXBinary(source: Uint8Array, r: Recipe): Mutant {
  const rand = recipeRng(r);
  const out = source.slice();
  const records = fbxRecords(out);
  const kind = pick(rand, FBX_BINARY_MUTATIONS);
  const props = records.flatMap((rec) => rec.props);
  const arrays = props.filter((p) => 'fdlib'.includes(p.type));
  const strings = props.filter((p) => p.type === 'S' || p.type === 'R');
  const hostile = (old: number) => (rand() < 0.5 ? pick(rand, HOSTILE_U32) : old + pick(rand, [-2, -1, 1, 2, 8, old]));
  if (!records.length || kind === 'truncate') return truncate(rand, out);
  switch (kind) {
    case 'record-length': {
      const rec = pick(rand, records);
      const field = pick(rand, [0, 1, 2]);
      const at = rec.at + field * (rec.wide ? 8 : 4);
      const old = getU32(out, at);
      const v = hostile(old);
      setU32(out, at, v);
      if (rec.wide) setU32(out, at + 4, rand() < 0.1 ? 0xffffffff : 0);
      return {
        bytes: out,
        mutation: `record-length @${rec.at} field ${['end', 'props', 'propLen'][field]} ${old} -> ${v >>> 0}`,
      };
    }
    case 'prop-type': {
      if (!props.length) return truncate(rand, out);
      const p = pick(rand, props);
      const t = pick(rand, [...'YCILFDSRfdlibcZ\0']);
      out[p.at] = t.charCodeAt(0);
      return { bytes: out, mutation: `prop-type @${p.at} ${p.type} -> ${JSON.stringify(t)}` };
    }
    case 'array-length':
    case 'array-encoding':
    case 'array-compressed': {
      if (!arrays.length) return truncate(rand, out);
      const p = pick(rand, arrays);
      const at = p.at + 1 + (kind === 'array-length' ? 0 : kind === 'array-encoding' ? 4 : 8);
      const old = getU32(out, at);
      const v = kind === 'array-encoding' ? pick(rand, [0, 1, 2, 0xffffffff]) : hostile(old);
      setU32(out, at, v);
      return { bytes: out, mutation: `${kind} @${p.at} ${old} -> ${v >>> 0}` };
    }
    case 'zlib': {
      const packed = arrays.filter((p) => getU32(out, p.at + 5) === 1);
      if (!packed.length) return truncate(rand, out);
      const p = pick(rand, packed);
      const len = getU32(out, p.at + 9);
      const n = 1 + int(rand, 3);
      return { bytes: out, mutation: `zlib @${p.at} ${flipBytes(rand, out, p.at + 13, p.at + 13 + len, n)}` };
    }
    case 'name-length': {
      const rec = pick(rand, records);
      const at = rec.at + (rec.wide ? 24 : 12);
      const old = out[at]!;
      out[at] = pick(rand, [0, 1, old + 1, old - 1, 255]) & 0xff;
      return { bytes: out, mutation: `name-length @${rec.at} ${old} -> ${out[at]}` };
    }
    case 'string-length': {
      if (!strings.length) return truncate(rand, out);
      const p = pick(rand, strings);
      const old = getU32(out, p.at + 1);
      const v = hostile(old);
      setU32(out, p.at + 1, v);
      return { bytes: out, mutation: `string-length @${p.at} ${old} -> ${v >>> 0}` };
    }
    case 'raw-bytes':
      return { bytes: out, mutation: `raw-bytes ${flipBytes(rand, out, 27, out.byteLength, 1 + int(rand, 6))}` };
  }
}

// ---- ASCII FBX ---------------------------------------------------------------------------

const ASCII_MUTATIONS = ['delete', 'duplicate', 'number', 'number', 'number', 'brace', 'string', 'truncate'] as const;

/** A mutant of an ASCII FBX file: one token deleted, repeated or replaced. */
export function mutateFBXAscii(source: Uint8Array, r: Recipe): Mutant {
  const rand = recipeRng(r);
  const text = new TextDecoder('latin1').decode(source);
  const tokens = [...text.matchAll(/"[^"\n]*"|-?[\d.]+(?:e[-+]?\d+)?|[A-Za-z_][\w|]*:?|[{},*:]/gi)];
  const kind = pick(rand, ASCII_MUTATIONS);
  if (!tokens.length || kind === 'truncate') return truncate(rand, source);
  const numbers = tokens.filter((t) => /^-?[\d.]/.test(t[0]));
  const strings = tokens.filter((t) => t[0].startsWith('"'));
  const choose = (from: RegExpExecArray[]) => pick(rand, from.length ? from : tokens);
  const splice = (t: RegExpExecArray, by: string) => text.slice(0, t.index) + by + text.slice(t.index! + t[0].length);
  let mutated: string;
  let what: string;
  switch (kind) {
    case 'delete': {
      const t = choose(tokens);
      mutated = splice(t, '');
      what = `delete ${JSON.stringify(t[0])} at ${t.index}`;
      break;
    }
    case 'duplicate': {
      const t = choose(tokens);
      mutated = splice(t, `${t[0]} ${t[0]}`);
      what = `duplicate ${JSON.stringify(t[0])} at ${t.index}`;
      break;
    }
    case 'number': {
      const t = choose(numbers);
      const v = pick(rand, [
        '-1',
        '0',
        '1e308',
        '-1e308',
        '4294967296',
        '2147483648',
        '1e999',
        'nan',
        '-',
        '.',
        '99999999999999999999',
      ]);
      mutated = splice(t, v);
      what = `number ${t[0]} -> ${v} at ${t.index}`;
      break;
    }
    case 'brace': {
      const t = choose(tokens);
      const v = pick(rand, ['{', '}', ',', '*', ':', '{}']);
      mutated = splice(t, v);
      what = `brace ${JSON.stringify(t[0])} -> ${v} at ${t.index}`;
      break;
    }
    case 'string': {
      const t = choose(strings);
      const v = pick(rand, ['""', '"', '"\\', '"Model::"', '"x"']);
      mutated = splice(t, v);
      what = `string ${t[0].slice(0, 40)} -> ${v} at ${t.index}`;
      break;
    }
  }
  return { bytes: Uint8Array.from(mutated, (c) => c.charCodeAt(0) & 0xff), mutation: `ascii ${what}` };
}

/** A mutant of any FBX file, by its format. */
export function mutateFBX(source: Uint8Array, r: Recipe): Mutant {
  const binary = new TextDecoder('latin1').decode(source.subarray(0, BINARY_MAGIC.length)) === BINARY_MAGIC;
  return binary ? mutateFBXBinary(source, r) : mutateFBXAscii(source, r);
}

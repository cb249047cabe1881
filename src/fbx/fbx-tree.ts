import { DEFAULT_LIMITS, within, type Limits } from '../limits.js';
import { syncInflater } from './inflate.js';

const inflateInto = syncInflater();

/**
 * valo's own FBX reader: the node tree of a binary or ASCII file, read before FBXLoader so
 * the bridge can report what a file is and repair what FBXLoader would throw on. It never
 * trusts a length field: every read is bounded by the file, nesting and array sizes are
 * capped, and a damaged file ends in an FBXFormatError, never a hang or a crash.
 */

export type FBXArray = Float64Array | Float32Array | Int32Array | BigInt64Array | Uint8Array;
export type FBXValue = number | bigint | string | boolean | Uint8Array | FBXArray | number[];

export interface FBXNode {
  name: string;
  props: FBXValue[];
  children: FBXNode[];
  /** Binary property type codes (`I`, `L`, `D`, `S`, `d`...), one per prop, when read from a binary file. */
  types?: string;
  /** For `P` nodes read from a binary file: each property's byte offset (its type code), so one value can be patched in place. */
  at?: number[];
}

export type FBXFormat = 'binary' | 'binary-be' | 'ascii';

export interface FBXDocument {
  format: FBXFormat;
  version: number;
  nodes: FBXNode[];
  /**
   * Compressed arrays already inflated elsewhere (src/fbx/loader-bytes.ts), by the offset of
   * their data in the bytes this tree was read from; a lazy array takes its bytes from here.
   */
  inflated: Map<number, Uint8Array>;
}

export class FBXFormatError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FBXFormatError';
  }
}

export const BINARY_MAGIC = 'Kaydara FBX Binary  \0';
const MAX_DEPTH = 64;
/** A decompressed array may not exceed this many bytes (the largest real files need far less). */
const MAX_ARRAY_BYTES = 1 << 30;

export function sniffFormat(bytes: Uint8Array): { format: FBXFormat; version: number } | null {
  if (bytes.length >= 27 && latin1(bytes, 0, 21) === BINARY_MAGIC) {
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const le = dv.getUint32(23, true);
    const be = dv.getUint32(23, false);
    // Big-endian files carry the version big-endian; the sane reading wins.
    if (le >= 2000 && le < 20000) return { format: 'binary', version: le };
    if (be >= 2000 && be < 20000) return { format: 'binary-be', version: be };
    return { format: 'binary', version: le };
  }
  const head = latin1(bytes, 0, Math.min(bytes.length, 4096));
  const m = /FBXVersion:\s*(\d+)/.exec(head) ?? /FBX\s+(\d)\.(\d)\.?\d*\s+project file/.exec(head);
  if (m) {
    const version = m[2] !== undefined ? Number(m[1]) * 1000 + Number(m[2]) * 100 : Number(m[1]);
    return { format: 'ascii', version };
  }
  if (/^\s*(;|FBXHeaderExtension:)/.test(head)) return { format: 'ascii', version: 0 };
  return null;
}

/**
 * Reads the node tree. The geometry's size is held to `limits` from what the arrays declare,
 * before any is inflated (LimitError): a compressed gigabyte index costs nothing to refuse.
 */
export function readFBXTree(input: ArrayBuffer | Uint8Array, limits: Limits = DEFAULT_LIMITS): FBXDocument {
  const bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
  const kind = sniffFormat(bytes);
  if (!kind) throw new FBXFormatError('not an FBX file: no binary FBX header and no ASCII FBX header');
  const inflated = new Map<number, Uint8Array>();
  const budget = new ArrayBudget(limits);
  if (kind.format === 'ascii') {
    // Text arrays are as large as the text they come from: counted once they are read.
    const nodes = new AsciiReader(bytes).read();
    const stack = [...nodes];
    while (stack.length) {
      const n = stack.pop()!;
      const v = n.props[0];
      if (ArrayBuffer.isView(v) || Array.isArray(v)) budget.array(n.name, (v as ArrayLike<unknown>).length, 0);
      stack.push(...n.children);
    }
    return { ...kind, nodes, inflated };
  }
  return {
    ...kind,
    nodes: new BinaryReader(bytes, kind.format === 'binary-be', kind.version, inflated, budget).read(),
    inflated,
  };
}

/** What a file's arrays declare, summed as they are read and held to the limits. */
class ArrayBudget {
  private inflated = 0;
  private vertices = 0;
  private corners = 0;
  constructor(private readonly limits: Limits) {}

  /** An array of `n` elements in a node named `owner`, `inflates` bytes of it compressed. */
  array(owner: string, n: number, inflates: number): void {
    if (inflates) {
      this.inflated += inflates;
      within(this.limits, 'inflatedBytes', this.inflated, 'the bytes its compressed arrays inflate to');
    }
    if (owner === 'Vertices') {
      this.vertices += Math.floor(n / 3);
      within(this.limits, 'vertices', this.vertices, 'the control points its geometry declares');
    } else if (owner === 'PolygonVertexIndex') {
      this.corners += n;
      within(
        this.limits,
        'triangles',
        this.corners,
        'the polygon corners its geometry declares (each gives at most one triangle)',
      );
    }
  }
}

function latin1(b: Uint8Array, from: number, to: number): string {
  let s = '';
  for (let i = from; i < to && i < b.length; i++) s += String.fromCharCode(b[i]!);
  return s;
}

const utf8 = new TextDecoder('utf-8', { fatal: false });

/**
 * A string property: short ASCII ones (names, property types, flags: nearly all of a
 * file's strings) built here, since a call into TextDecoder costs more than such a string.
 */
function utf8String(raw: Uint8Array): string {
  if (raw.length > 64) return utf8.decode(raw);
  let s = '';
  for (let i = 0; i < raw.length; i++) {
    const c = raw[i]!;
    if (c >= 0x80) return utf8.decode(raw);
    s += String.fromCharCode(c);
  }
  return s;
}

class BinaryReader {
  private dv: DataView;
  private wide: boolean;
  private le: boolean;

  constructor(
    private b: Uint8Array,
    bigEndian: boolean,
    version: number,
    private inflated: Map<number, Uint8Array>,
    private budget: ArrayBudget,
  ) {
    this.dv = new DataView(b.buffer, b.byteOffset, b.byteLength);
    this.wide = version >= 7500;
    this.le = !bigEndian;
  }

  read(): FBXNode[] {
    const nodes: FBXNode[] = [];
    let at = 27;
    while (at < this.b.length) {
      const r = this.node(at, 0);
      if (!r) break; // null record: end of the top level
      nodes.push(r.node);
      at = r.end;
    }
    return nodes;
  }

  private need(at: number, n: number, what: string): void {
    if (at < 0 || at + n > this.b.length)
      throw new FBXFormatError(`truncated at byte ${at}: ${what} runs past the end of the file`);
  }

  private u32(at: number): number {
    this.need(at, 4, 'a 32-bit field');
    return this.dv.getUint32(at, this.le);
  }

  private offset(at: number): number {
    if (!this.wide) return this.u32(at);
    this.need(at, 8, 'a 64-bit field');
    const v = this.dv.getBigUint64(at, this.le);
    if (v > BigInt(this.b.length))
      throw new FBXFormatError(`node at byte ${at} claims an offset past the end of the file`);
    return Number(v);
  }

  private node(at: number, depth: number): { node: FBXNode; end: number } | null {
    if (depth > MAX_DEPTH) throw new FBXFormatError(`nodes nest deeper than ${MAX_DEPTH} levels at byte ${at}`);
    const w = this.wide ? 8 : 4;
    const headerLen = 3 * w + 1;
    if (at + headerLen > this.b.length) return null; // footer or padding
    const end = this.offset(at);
    const count = this.offset(at + w);
    const listLen = this.offset(at + 2 * w);
    const nameLen = this.b[at + 3 * w]!;
    if (end === 0) return null;
    if (end <= at || end > this.b.length)
      throw new FBXFormatError(`node at byte ${at} ends at ${end}, outside the file`);
    const nameAt = at + headerLen;
    this.need(nameAt, nameLen, 'a node name');
    const name = latin1(this.b, nameAt, nameAt + nameLen);
    let p = nameAt + nameLen;
    const propsEnd = p + listLen;
    if (propsEnd > end) throw new FBXFormatError(`node ${name} at byte ${at}: properties run past the node`);
    if (count > listLen)
      throw new FBXFormatError(`node ${name} at byte ${at}: ${count} properties cannot fit in ${listLen} bytes`);
    const props: FBXValue[] = [];
    let types = '';
    const offsets = name === 'P' ? ([] as number[]) : undefined;
    for (let i = 0; i < count; i++) {
      types += String.fromCharCode(this.b[p] ?? 0);
      offsets?.push(p);
      const r = this.prop(p, propsEnd, name);
      props.push(r.value);
      if (r.lazy) lazyProp(props, props.length - 1, r.lazy);
      p = r.end;
    }
    p = propsEnd;
    const children: FBXNode[] = [];
    while (p < end) {
      if (end - p === headerLen) break; // the null record closing the child list
      const r = this.node(p, depth + 1);
      if (!r) break;
      if (r.end <= p) throw new FBXFormatError(`node ${name}: child at byte ${p} does not advance`);
      children.push(r.node);
      p = r.end;
    }
    return { node: { name, props, children, types, ...(offsets ? { at: offsets } : {}) }, end };
  }

  private prop(at: number, limit: number, owner: string): { value: FBXValue; end: number; lazy?: () => FBXValue } {
    if (at >= limit) throw new FBXFormatError(`node ${owner}: property list ends early at byte ${at}`);
    const type = String.fromCharCode(this.b[at]!);
    const p = at + 1;
    const dv = this.dv;
    const le = this.le;
    const fixed = (n: number, get: () => FBXValue) => {
      if (p + n > limit) throw new FBXFormatError(`node ${owner}: property at byte ${at} runs past its node`);
      return { value: get(), end: p + n };
    };
    switch (type) {
      case 'Y':
        return fixed(2, () => dv.getInt16(p, le));
      case 'C':
        return fixed(1, () => this.b[p] !== 0);
      case 'B':
      case 'Z':
        return fixed(1, () => this.b[p]!); // byte-sized values (MotionBuilder audio)
      case 'I':
        return fixed(4, () => dv.getInt32(p, le));
      case 'F':
        return fixed(4, () => dv.getFloat32(p, le));
      case 'D':
        return fixed(8, () => dv.getFloat64(p, le));
      case 'L':
        return fixed(8, () => dv.getBigInt64(p, le));
      case 'S':
      case 'R': {
        const len = this.u32(p);
        if (p + 4 + len > limit) throw new FBXFormatError(`node ${owner}: string at byte ${at} runs past its node`);
        const raw = this.b.subarray(p + 4, p + 4 + len);
        return { value: type === 'S' ? utf8String(raw) : raw.slice(), end: p + 4 + len };
      }
      case 'f':
      case 'd':
      case 'l':
      case 'i':
      case 'b':
      case 'c': {
        const n = this.u32(p);
        const encoding = this.u32(p + 4);
        const clen = this.u32(p + 8);
        const elem = type === 'd' || type === 'l' ? 8 : type === 'b' || type === 'c' ? 1 : 4;
        const dataAt = p + 12;
        if (dataAt + clen > limit) throw new FBXFormatError(`node ${owner}: array at byte ${at} runs past its node`);
        const bytes = n * elem;
        if (bytes > MAX_ARRAY_BYTES) throw new FBXFormatError(`node ${owner}: array of ${n} elements is too large`);
        this.budget.array(owner, n, encoding === 1 ? bytes : 0);
        let raw: Uint8Array;
        if (encoding === 0) {
          if (clen !== bytes)
            throw new FBXFormatError(`node ${owner}: array at byte ${at} holds ${clen} bytes, expected ${bytes}`);
          raw = this.b.slice(dataAt, dataAt + clen);
        } else if (encoding === 1) {
          // Deflate expands at most ~1032:1; a larger claim is a lie we need not allocate for.
          if (bytes > clen * 1032 + 1024)
            throw new FBXFormatError(`node ${owner}: compressed array at byte ${at} claims an impossible size`);
          // Inflated when first read, small ones too: FBXLoader reads a 7.x binary file's arrays
          // from its own prepared bytes, and valo reads few of them (skins, curves, blend shapes). Deferring the
          // many small ones (an animated character's curves) costs less than inflating them
          // (docs/benchmarks.md, "Against the targets"). inflateAll() checks them all.
          const b = this.b;
          const le = this.le;
          const ready = this.inflated;
          const lazy = () => {
            let inflated: Uint8Array;
            const given = ready.get(dataAt);
            if (given?.length === bytes) {
              ready.delete(dataAt);
              return typedArray(type, given, le);
            }
            try {
              // Exactly its stated size: a stream that runs on (a deflate bomb) or ends short throws.
              inflated = new Uint8Array(bytes);
              inflateInto(b.subarray(dataAt, dataAt + clen), inflated);
            } catch (e) {
              throw new FBXFormatError(
                `node ${owner}: compressed array at byte ${at} is damaged (it ${(e as Error).message})`,
              );
            }
            return typedArray(type, inflated, le);
          };
          return { value: EMPTY[type]!, lazy, end: dataAt + clen };
        } else {
          throw new FBXFormatError(`node ${owner}: array at byte ${at} has unknown encoding ${encoding}`);
        }
        return { value: typedArray(type, raw, le), end: dataAt + clen };
      }
      default:
        throw new FBXFormatError(`node ${owner}: unknown property type 0x${this.b[at]!.toString(16)} at byte ${at}`);
    }
  }
}

const EMPTY: Record<string, FBXArray> = {
  f: new Float32Array(0),
  d: new Float64Array(0),
  l: new BigInt64Array(0),
  i: new Int32Array(0),
  b: new Uint8Array(0),
  c: new Uint8Array(0),
};

/** A property that becomes its value when first read (or written). */
function lazyProp(props: FBXValue[], i: number, make: () => FBXValue): void {
  const settle = (value: FBXValue) =>
    Object.defineProperty(props, i, { value, writable: true, enumerable: true, configurable: true });
  Object.defineProperty(props, i, {
    enumerable: true,
    configurable: true,
    get() {
      const v = make();
      settle(v);
      return v;
    },
    set(v: FBXValue) {
      settle(v);
    },
  });
}

/** Reads every property, so a damaged compressed array anywhere throws its FBXFormatError now. */
export function inflateAll(nodes: readonly FBXNode[]): void {
  const stack = [...nodes];
  while (stack.length) {
    const n = stack.pop()!;
    for (let i = 0; i < n.props.length; i++) void n.props[i];
    stack.push(...n.children);
  }
}

function typedArray(type: string, raw: Uint8Array, le: boolean): FBXArray {
  // A fresh copy (sliced or inflated here) owns its whole buffer, which is kept as it is;
  // a view into a larger one (arrays inflated elsewhere, src/fbx/loader-bytes.ts) is copied.
  const whole = raw.byteOffset === 0 && raw.byteLength === raw.buffer.byteLength;
  const buf = whole ? (raw.buffer as ArrayBuffer) : raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.byteLength);
  if (!le) {
    const size = type === 'd' || type === 'l' ? 8 : type === 'b' || type === 'c' ? 1 : 4;
    const u = new Uint8Array(buf);
    for (let i = 0; i < u.length; i += size) u.subarray(i, i + size).reverse();
  }
  switch (type) {
    case 'f':
      return new Float32Array(buf);
    case 'd':
      return new Float64Array(buf);
    case 'l':
      return new BigInt64Array(buf);
    case 'i':
      return new Int32Array(buf);
    default:
      return new Uint8Array(buf);
  }
}

type Token =
  | { t: 'name'; v: string }
  | { t: 'str'; v: string }
  | { t: 'num'; v: number | bigint }
  | { t: 'word'; v: string }
  | { t: 'star'; v: number }
  | { t: ','; v?: undefined }
  | { t: '{'; v?: undefined }
  | { t: '}'; v?: undefined }
  | { t: 'nl'; v?: undefined };

/** Reads the ASCII form: `Name: value, value, ... { children }`, with `; comments`. */
class AsciiReader {
  private s: string;
  private i = 0;
  private peeked: Token | null | undefined;

  constructor(bytes: Uint8Array) {
    this.s = utf8.decode(bytes);
  }

  read(): FBXNode[] {
    const nodes = this.list(0);
    const t = this.next();
    if (t) throw new FBXFormatError(`unexpected '${t.v ?? t.t}' at character ${this.i} of the ASCII file`);
    return nodes;
  }

  private list(depth: number): FBXNode[] {
    if (depth > MAX_DEPTH) throw new FBXFormatError(`nodes nest deeper than ${MAX_DEPTH} levels`);
    const nodes: FBXNode[] = [];
    for (;;) {
      const t = this.peek();
      if (!t || t.t === '}') return nodes;
      if (t.t === 'nl' || t.t === ',') {
        this.next();
        continue;
      }
      if (t.t !== 'name')
        throw new FBXFormatError(`expected a node name at character ${this.i}, found '${String(t.v ?? t.t)}'`);
      this.next();
      nodes.push(this.node(t.v, depth));
    }
  }

  private node(name: string, depth: number): FBXNode {
    const props: FBXValue[] = [];
    let children: FBXNode[] = [];
    let afterComma = false;
    for (;;) {
      const t = this.peek();
      if (!t) break;
      if (t.t === 'nl') {
        this.next();
        if (afterComma) continue; // a value list goes on after a trailing comma
        // A `{` or a `,` continuing the values may start the next line, and `a:` arrays
        // may put all their values on the lines after the name.
        const n = this.peekPast();
        if (n && (n.t === '{' || n.t === ',')) continue;
        if (n && props.length === 0 && (n.t === 'num' || n.t === 'word' || n.t === 'str')) continue;
        break;
      }
      if (t.t === ',') {
        this.next();
        afterComma = true;
        continue;
      }
      afterComma = false;
      if (t.t === '{') {
        this.next();
        children = this.list(depth + 1);
        const close = this.next();
        if (!close || close.t !== '}') throw new FBXFormatError(`node ${name}: missing '}'`);
        break;
      }
      if (t.t === '}' || t.t === 'name') break;
      this.next();
      if (t.t === 'star') continue; // `*N {a: ...}`: the count is implied by the values
      props.push(t.v as FBXValue);
    }
    // `Vertices: *9 { a: 1,2,3 }` stores its values in a child `a`; lift them up.
    if (props.length === 0 && children.length === 1 && children[0]!.name === 'a') {
      return { name, props: [Float64Array.from(children[0]!.props, Number)], children: [] };
    }
    return { name, props, children };
  }

  private peekPast(): Token | null {
    const save = this.i;
    const saved = this.peeked;
    this.peeked = undefined;
    let t = this.next();
    while (t && t.t === 'nl') t = this.next();
    this.i = save;
    this.peeked = saved;
    return t;
  }

  private peek(): Token | null {
    if (this.peeked === undefined) this.peeked = this.lex();
    return this.peeked;
  }

  private next(): Token | null {
    const t = this.peek();
    this.peeked = undefined;
    return t;
  }

  private lex(): Token | null {
    const s = this.s;
    for (;;) {
      if (this.i >= s.length) return null;
      const c = s[this.i]!;
      if (c === ';') {
        while (this.i < s.length && s[this.i] !== '\n') this.i++;
        continue;
      }
      if (c === '\n') {
        this.i++;
        return { t: 'nl' };
      }
      if (c === ' ' || c === '\t' || c === '\r') {
        this.i++;
        continue;
      }
      break;
    }
    const c = s[this.i]!;
    if (c === ',' || c === '{' || c === '}') {
      this.i++;
      return { t: c };
    }
    if (c === '"') {
      const end = s.indexOf('"', this.i + 1);
      if (end < 0) throw new FBXFormatError(`unterminated string at character ${this.i}`);
      const v = s.slice(this.i + 1, end).replace(/&quot;/g, '"');
      this.i = end + 1;
      return { t: 'str', v };
    }
    if (c === '*') {
      const m = /^\*(\d+)/.exec(s.slice(this.i, this.i + 24));
      if (!m) throw new FBXFormatError(`bad array count at character ${this.i}`);
      this.i += m[0].length;
      return { t: 'star', v: Number(m[1]) };
    }
    const special = /^([-+]?)(?:(inf(?:inity)?)|nan(?:\([^)]*\))?|\d*\.#(INF|IND|NAN|QNAN|SNAN)\w*)(?![A-Za-z_])/i.exec(
      s.slice(this.i, this.i + 64),
    );
    if (special) {
      // Non-finite values as MSVC, glibc and others print them.
      this.i += special[0].length;
      // Writers append junk such as `nan(ind))`; the value ends at the next separator.
      while (this.i < s.length && !/[\s,}{;]/.test(s[this.i]!)) this.i++;
      const inf = special[2] !== undefined || special[3]?.toUpperCase() === 'INF';
      return { t: 'num', v: inf ? (special[1] === '-' ? -Infinity : Infinity) : NaN };
    }
    const m = /^[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/.exec(s.slice(this.i, this.i + 64));
    if (m && !/^[A-Za-z_]/.test(s[this.i + m[0].length] ?? '')) {
      this.i += m[0].length;
      // Object ids are 64-bit; past 2^53 a double would merge distinct ids.
      if (/^[-+]?\d{16,19}$/.test(m[0])) {
        const big = BigInt(m[0]);
        if (big >= -(1n << 63n) && big < 1n << 63n) return { t: 'num', v: big };
      }
      return { t: 'num', v: Number(m[0]) };
    }
    const w = /^[A-Za-z_|][A-Za-z0-9_|\-.#]*/.exec(s.slice(this.i, this.i + 256));
    if (w) {
      this.i += w[0].length;
      if (s[this.i] === ':') {
        this.i++;
        return { t: 'name', v: w[0] };
      }
      return { t: 'word', v: w[0] };
    }
    throw new FBXFormatError(`unexpected character '${c}' at character ${this.i}`);
  }
}

/** First child named `name`. */
export function child(n: FBXNode | undefined, name: string): FBXNode | undefined {
  return n?.children.find((c) => c.name === name);
}

/** The Properties70 (7.x) or Properties60 (6.x) entries of a node, by property name. */
export function properties(n: FBXNode | undefined): Map<string, FBXValue[]> {
  const out = new Map<string, FBXValue[]>();
  const block = child(n, 'Properties70') ?? child(n, 'Properties60');
  for (const p of block?.children ?? []) {
    if ((p.name === 'P' || p.name === 'Property') && typeof p.props[0] === 'string') {
      // P: name, type, label, flags, values...; Property (6.x): name, type, flags, values...
      out.set(p.props[0], p.props.slice(p.name === 'P' ? 4 : 3));
    }
  }
  return out;
}

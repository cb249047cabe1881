import { zlibSync } from 'fflate';
import { BINARY_MAGIC, type FBXNode, type FBXValue } from './fbx-tree.js';

/**
 * Writes a node tree as binary FBX: 32-bit offsets, or 64-bit ones from version 7500. The
 * default-scene generator writes ours with it; the tree the preflight hands FBXLoader is
 * defined as what FBXLoader reads from this writer's output (src/fbx/loader-tree.ts).
 * Types recorded by the reader are kept; otherwise they are inferred from the JS value.
 * Arrays are compressed as exporters do unless `compress` is false.
 */
export function writeFBXBinary(
  nodes: readonly FBXNode[],
  version = 7400,
  {
    compress = true,
    bigEndian = false,
    leaveOut,
  }: {
    compress?: boolean;
    bigEndian?: boolean;
    /** Records not to write, by their ancestors' names (top-level first) and their own. */
    leaveOut?: (ancestors: readonly string[], name: string) => boolean;
  } = {},
): Uint8Array<ArrayBuffer> {
  const w = new Writer();
  w.compress = compress;
  w.leaveOut = leaveOut;
  // Big-endian as old PowerPC exporters wrote it (the tests' fixtures): every number swapped,
  // and 1 after the 0x1A where little-endian files have 0.
  w.le = !bigEndian;
  w.bytes(latin1Bytes(BINARY_MAGIC));
  w.bytes(Uint8Array.of(0x1a, bigEndian ? 0x01 : 0x00));
  w.u32(version);
  const wide = version >= 7500;
  for (const n of nodes) writeNode(w, n, wide);
  w.bytes(new Uint8Array(wide ? 25 : 13)); // the top-level null record
  // Footer as the FBX SDK writes it; FBXLoader stops reading 160-176 bytes before the end.
  w.bytes(
    Uint8Array.of(0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66, 0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e),
  );
  w.bytes(new Uint8Array(4));
  w.bytes(new Uint8Array((16 - (w.length % 16)) % 16));
  w.u32(version);
  w.bytes(new Uint8Array(120));
  w.bytes(
    Uint8Array.of(0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e, 0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b),
  );
  return w.finish();
}

function latin1Bytes(s: string): Uint8Array {
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

const encoder = new TextEncoder();
/** Node names repeat throughout a file: each is encoded once. */
const nameBytes = new Map<string, Uint8Array>();
const stringBytes = new Map<string, Uint8Array>();

function writeNode(w: Writer, n: FBXNode, wide: boolean): void {
  if (w.leaveOut?.(w.ancestors, n.name)) return;
  const start = w.length;
  const field = wide ? 8 : 4;
  w.field(0, wide); // end offset, patched below
  w.field(n.props.length, wide);
  w.field(0, wide); // property list length, patched below
  let name = nameBytes.get(n.name);
  if (!name) {
    name = latin1Bytes(n.name.slice(0, 255));
    if (nameBytes.size < 4096) nameBytes.set(n.name, name);
  }
  w.u8(name.length);
  w.bytes(name);
  const propsStart = w.length;
  for (let i = 0; i < n.props.length; i++) writeProp(w, n.props[i]!, n.types?.[i]);
  w.patchField(start + 2 * field, w.length - propsStart, wide);
  if (n.children.length) {
    w.ancestors.push(n.name);
    for (const c of n.children) writeNode(w, c, wide);
    w.ancestors.pop();
    w.zeros(3 * field + 1);
  }
  w.patchField(start, w.length, wide);
}

/** Each array type's element size and the typed array that holds it in the file's order. */
const ARRAY_TYPES: Record<
  string,
  { size: number; make: (n: number) => Float64Array | Float32Array | Int32Array | BigInt64Array | Uint8Array }
> = {
  d: { size: 8, make: (n) => new Float64Array(n) },
  f: { size: 4, make: (n) => new Float32Array(n) },
  i: { size: 4, make: (n) => new Int32Array(n) },
  l: { size: 8, make: (n) => new BigInt64Array(n) },
  b: { size: 1, make: (n) => new Uint8Array(n) },
  c: { size: 1, make: (n) => new Uint8Array(n) },
};

/** An array's bytes, little-endian: a typed array of the file's type is copied as it is; other values are converted. */
function arrayBytes(t: string, values: ArrayLike<number | bigint>, le: boolean): Uint8Array {
  const spec = ARRAY_TYPES[t]!;
  const same =
    (t === 'd' && values instanceof Float64Array) ||
    (t === 'f' && values instanceof Float32Array) ||
    (t === 'i' && values instanceof Int32Array) ||
    (t === 'l' && values instanceof BigInt64Array);
  let typed: ArrayBufferView;
  if (same) typed = values as unknown as ArrayBufferView;
  else {
    const out = spec.make(values.length);
    if (out instanceof BigInt64Array)
      for (let i = 0; i < values.length; i++) {
        const x = values[i]!;
        out[i] = BigInt.asIntN(64, int64Value(x));
      }
    else for (let i = 0; i < values.length; i++) out[i] = Number(values[i]);
    typed = out;
  }
  const raw = new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength);
  if (le || spec.size === 1) return raw;
  // Big-endian (the tests' fixtures): each element's bytes reversed.
  const swapped = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i += spec.size)
    for (let k = 0; k < spec.size; k++) swapped[i + k] = raw[i + spec.size - 1 - k]!;
  return swapped;
}

/** A value written as a 64-bit integer (`L`, `l`): a bigint as it is, a number truncated; wrapped to 64 bits when stored. */
export function int64Value(v: FBXValue | number | bigint): bigint {
  return typeof v === 'bigint' ? v : BigInt(Math.trunc(Number(v)));
}

/** The type code a property is written with: the one read with it, or else one inferred from its value. */
export function propertyType(v: FBXValue, type: string | undefined): string {
  return type && type !== '\0' ? type : inferType(v);
}

function writeProp(w: Writer, v: FBXValue, type?: string): void {
  const t = propertyType(v, type);
  w.u8(t.charCodeAt(0));
  switch (t) {
    case 'Y':
      return w.i16(Number(v));
    case 'C':
      return w.u8(v ? 1 : 0);
    case 'B':
    case 'Z':
      return w.u8(Number(v));
    case 'I':
      return w.i32(Number(v));
    case 'F':
      return w.f32(Number(v));
    case 'D':
      return w.f64(Number(v));
    case 'L':
      return w.i64(int64Value(v));
    case 'S': {
      const str = String(v);
      // Property names and types repeat in every Properties70: short strings are encoded once.
      let b = str.length <= 64 ? stringBytes.get(str) : undefined;
      if (!b) {
        b = encoder.encode(str);
        if (str.length <= 64 && stringBytes.size < 65536) stringBytes.set(str, b);
      }
      w.u32(b.length);
      return w.bytes(b);
    }
    case 'R': {
      const b = v instanceof Uint8Array ? v : new Uint8Array(0);
      w.u32(b.length);
      return w.bytes(b);
    }
    default: {
      const values = v as ArrayLike<number | bigint>;
      if (!ARRAY_TYPES[t] || typeof values.length !== 'number') throw new Error(`cannot write FBX property type ${t}`);
      const raw = arrayBytes(t, values, w.le);
      // Compress arrays worth it, as exporters do, at the fastest level: the file is read once.
      const packed = w.compress && raw.length > 128 ? zlibSync(raw, { level: 1 }) : null;
      w.u32(values.length);
      w.u32(packed ? 1 : 0);
      w.u32((packed ?? raw).length);
      return w.bytes(packed ?? raw);
    }
  }
}

function inferType(v: FBXValue): string {
  if (typeof v === 'bigint') return 'L';
  if (typeof v === 'boolean') return 'C';
  if (typeof v === 'string') return 'S';
  if (typeof v === 'number') {
    if (Number.isInteger(v)) return v >= -2147483648 && v <= 2147483647 ? 'I' : 'L';
    return 'D';
  }
  if (v instanceof Float64Array || Array.isArray(v)) {
    const a = v as ArrayLike<number>;
    for (let i = 0; i < a.length; i++) if (!Number.isInteger(a[i]) || Math.abs(a[i]!) > 2147483647) return 'd';
    return 'i';
  }
  if (v instanceof Float32Array) return 'f';
  if (v instanceof Int32Array) return 'i';
  if (v instanceof BigInt64Array) return 'l';
  return 'R';
}

class Writer {
  compress = true;
  le = true;
  leaveOut: ((ancestors: readonly string[], name: string) => boolean) | undefined;
  readonly ancestors: string[] = [];
  private buf: Uint8Array<ArrayBuffer> = new Uint8Array(1 << 16);
  private dv = new DataView(this.buf.buffer);
  length = 0;

  private grow(n: number): void {
    if (this.length + n <= this.buf.length) return;
    let size = this.buf.length * 2;
    while (size < this.length + n) size *= 2;
    const next = new Uint8Array(size);
    next.set(this.buf.subarray(0, this.length));
    this.buf = next;
    this.dv = new DataView(next.buffer);
  }
  bytes(b: Uint8Array): void {
    this.grow(b.length);
    // Names and short strings by hand: set() costs more than the copy for a few bytes.
    if (b.length < 16) for (let i = 0; i < b.length; i++) this.buf[this.length + i] = b[i]!;
    else this.buf.set(b, this.length);
    this.length += b.length;
  }
  u8(v: number): void {
    this.grow(1);
    this.dv.setUint8(this.length, v);
    this.length += 1;
  }
  i16(v: number): void {
    this.grow(2);
    this.dv.setInt16(this.length, v, this.le);
    this.length += 2;
  }
  u32(v: number): void {
    this.grow(4);
    this.dv.setUint32(this.length, v, this.le);
    this.length += 4;
  }
  i32(v: number): void {
    this.grow(4);
    this.dv.setInt32(this.length, v, this.le);
    this.length += 4;
  }
  f32(v: number): void {
    this.grow(4);
    this.dv.setFloat32(this.length, v, this.le);
    this.length += 4;
  }
  f64(v: number): void {
    this.grow(8);
    this.dv.setFloat64(this.length, v, this.le);
    this.length += 8;
  }
  i64(v: bigint): void {
    this.grow(8);
    this.dv.setBigInt64(this.length, BigInt.asIntN(64, v), this.le);
    this.length += 8;
  }
  /** A record header field: 32 bits, or 64 from version 7500. */
  field(v: number, wide: boolean): void {
    if (!wide) return this.u32(v);
    this.grow(8);
    this.dv.setBigUint64(this.length, BigInt(v), this.le);
    this.length += 8;
  }
  patchField(at: number, v: number, wide: boolean): void {
    if (wide) this.patchU64(at, v);
    else this.patchU32(at, v);
  }
  zeros(n: number): void {
    this.grow(n);
    this.buf.fill(0, this.length, this.length + n);
    this.length += n;
  }
  patchU32(at: number, v: number): void {
    this.dv.setUint32(at, v, this.le);
  }
  patchU64(at: number, v: number): void {
    this.dv.setBigUint64(at, BigInt(v), this.le);
  }
  finish(): Uint8Array<ArrayBuffer> {
    return this.buf.slice(0, this.length);
  }
}

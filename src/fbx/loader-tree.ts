import type { FBXNode, FBXValue } from './fbx-tree.js';
import { int64Value, propertyType } from './fbx-writer.js';
import { unreadByFBXLoader } from './loader-bytes.js';
import { FBXTree } from './third_party/FBXLoader.js';

/**
 * The tree FBXLoader is handed for a file the preflight rewrote (FBX 6.x and older, ASCII,
 * big-endian, repaired): exactly what FBXLoader's BinaryParser makes of that tree written
 * as binary FBX 7.4 without the records FBXLoader never reads (writeFBXBinary with
 * unreadByFBXLoader), built from the tree without the bytes in between. Writing the tree
 * and having FBXLoader parse it again cost a 6.x file most of what its upgrade cost
 * (docs/benchmarks.md, "FBX 6.x"). tests/corpus/loader-bytes.test.ts holds it to
 * BinaryParser's tree for every such corpus file.
 *
 * The value of each property is the one the write and BinaryParser's read would give:
 * integers wrapped to their width, floats rounded to theirs, strings cut at their first
 * NUL (so `Name\0\x01Class` reads `Name`), 64-bit integers and arrays as plain numbers.
 */
export function loaderTree(
  nodes: readonly FBXNode[],
  /** Records left out, by their ancestors' names and their own; null keeps them all (FBXLoader's clips included). */
  leaveOut: LeaveOut | null = unreadByFBXLoader,
): FBXTree {
  const tree = new FBXTree();
  const ancestors: string[] = [];
  const skip = leaveOut ?? (() => false);
  for (const n of nodes) {
    if (skip(ancestors, n.name)) continue;
    const node = shape(n, ancestors, skip);
    tree.add(node.name as string, node);
  }
  return tree;
}

type Shaped = Record<string, unknown>;
type LeaveOut = (ancestors: readonly string[], name: string) => boolean;

/** BinaryParser.parseNode, on a node of the tree rather than a record of the file. */
function shape(n: FBXNode, ancestors: string[], skip: LeaveOut): Shaped {
  const node: Shaped = {};
  const name = asRead(n.name.slice(0, 255), true);
  const propertyList = n.props.map((v, i) => value(v, n.types?.[i]));
  const id = propertyList.length > 0 ? propertyList[0] : '';
  const attrName = propertyList.length > 1 ? propertyList[1] : '';
  const attrType = propertyList.length > 2 ? propertyList[2] : '';
  // The writer closes a list of children with a null record even when it leaves them all out.
  node.singleProperty = n.props.length === 1 && n.children.length === 0;
  if (n.children.length) {
    ancestors.push(n.name);
    for (const c of n.children) if (!skip(ancestors, c.name)) subNode(name, node, shape(c, ancestors, skip));
    ancestors.pop();
  }
  node.propertyList = propertyList;
  if (typeof id === 'number') node.id = id;
  if (attrName !== '') node.attrName = attrName;
  if (attrType !== '') node.attrType = attrType;
  if (name !== '') node.name = name;
  return node;
}

/** BinaryParser.parseSubNode, as it is. */
function subNode(name: string, node: Shaped, sub: Shaped): void {
  const list = sub.propertyList as unknown[];
  const subName = sub.name as string;
  if (sub.singleProperty === true) {
    const v = list[0];
    if (Array.isArray(v)) {
      node[subName] = sub;
      sub.a = v;
    } else node[subName] = v;
  } else if (name === 'Connections' && subName === 'C') {
    const array = list.slice(1);
    if (node.connections === undefined) node.connections = [];
    (node.connections as unknown[]).push(array);
  } else if (subName === 'Properties70') {
    for (const key of Object.keys(sub)) node[key] = sub[key];
  } else if (name === 'Properties70' && subName === 'P') {
    let propName = list[0] as string;
    let type1 = list[1] as string;
    if (propName.indexOf('Lcl ') === 0) propName = propName.replace('Lcl ', 'Lcl_');
    if (type1.indexOf('Lcl ') === 0) type1 = type1.replace('Lcl ', 'Lcl_');
    const vector =
      type1 === 'Color' ||
      type1 === 'ColorRGB' ||
      type1 === 'Vector' ||
      type1 === 'Vector3D' ||
      type1.indexOf('Lcl_') === 0;
    node[propName] = {
      type: type1,
      type2: list[2],
      flag: list[3],
      value: vector ? [list[4], list[5], list[6]] : list[4],
    };
  } else if (node[subName] === undefined) {
    if (typeof sub.id === 'number') node[subName] = { [sub.id]: sub };
    else node[subName] = sub;
  } else if (subName === 'PoseNode') {
    if (!Array.isArray(node[subName])) node[subName] = [node[subName]];
    (node[subName] as unknown[]).push(sub);
  } else {
    const group = node[subName] as Record<string, unknown>;
    if (group[sub.id as number] === undefined) group[sub.id as number] = sub;
  }
}

const encoder = new TextEncoder();
const decoder = new TextDecoder();

/**
 * A string as BinaryParser reads it back: UTF-8 (node names: their low bytes, as the
 * writer writes them), decoded up to the first NUL.
 */
function asRead(s: string, latin1 = false): string {
  const nul = s.indexOf('\u0000');
  // Nearly every string is plain ASCII: it reads back as it is.
  if (/^[\u0001-\u007f]*$/.test(nul < 0 ? s : s.slice(0, nul))) return nul < 0 ? s : s.slice(0, nul);
  let bytes: Uint8Array;
  if (latin1) {
    bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
  } else bytes = encoder.encode(s);
  const end = bytes.indexOf(0);
  return decoder.decode(end < 0 ? bytes : bytes.subarray(0, end));
}

/** A signed 64-bit integer, as the writer wraps it, in its two 32-bit halves. */
function int64(v: FBXValue | number | bigint): number {
  const x = BigInt.asUintN(64, int64Value(v));
  return fromHalves(Number(x & 0xffffffffn), Number(x >> 32n));
}

/**
 * BinaryReader.getInt64's arithmetic, as it is: a negative value's low half goes through
 * signed 32-bit operators, so some come out 2^32 off (TimeSpanStart of -7697693000000000
 * reads -7697688705032704). FBXLoader is handed what its own parser would read.
 */
function fromHalves(low: number, high: number): number {
  if (high & 0x80000000) {
    high = ~high & 0xffffffff;
    low = ~low & 0xffffffff;
    if (low === 0xffffffff) high = (high + 1) & 0xffffffff;
    low = (low + 1) & 0xffffffff;
    return -(high * 0x100000000 + low);
  }
  return high * 0x100000000 + low;
}

/** Whether typed arrays hold their elements little-endian here, as they do on every platform valo runs on. */
const LITTLE = new Uint8Array(Uint16Array.of(1).buffer)[0] === 1;

/** A property's value as the writer writes it (its type code, or one inferred) and BinaryParser reads it. */
function value(v: FBXValue, type: string | undefined): unknown {
  const t = propertyType(v, type);
  switch (t) {
    case 'Y':
      return (Number(v) << 16) >> 16;
    case 'C':
      return !!v;
    case 'I':
      return Number(v) | 0;
    case 'F':
      return Math.fround(Number(v));
    case 'D':
      return Number(v);
    case 'L':
      return int64(v);
    case 'S':
      return asRead(String(v));
    case 'R':
      // A copy of its own (a Node Buffer's slice() would share its pool).
      return v instanceof Uint8Array ? new Uint8Array(v).buffer : new ArrayBuffer(0);
    case 'd':
    case 'f':
    case 'i':
    case 'l':
    case 'b':
    case 'c':
      return array(t, v);
    case 'B':
    case 'Z':
      // Written as one byte each; FBXLoader's reader knows neither type.
      throw new Error(`THREE.FBXLoader: Unknown property type ${t}`);
    default:
      throw new Error(`cannot write FBX property type ${t}`);
  }
}

/** An array property as a plain array of what each element reads back as. */
function array(t: string, v: FBXValue): unknown[] {
  const values = v as ArrayLike<number | bigint>;
  if (typeof values.length !== 'number') throw new Error(`cannot write FBX property type ${t}`);
  const n = values.length;
  const out = new Array<unknown>(n);
  switch (t) {
    case 'd':
      if (values instanceof Float64Array) for (let i = 0; i < n; i++) out[i] = values[i];
      else for (let i = 0; i < n; i++) out[i] = Number(values[i]);
      break;
    case 'f':
      if (values instanceof Float32Array) for (let i = 0; i < n; i++) out[i] = values[i];
      else for (let i = 0; i < n; i++) out[i] = Math.fround(Number(values[i]));
      break;
    case 'i':
      if (values instanceof Int32Array) for (let i = 0; i < n; i++) out[i] = values[i];
      else for (let i = 0; i < n; i++) out[i] = Number(values[i]) | 0;
      break;
    case 'l':
      if (values instanceof BigInt64Array && LITTLE) {
        const halves = new Uint32Array(values.buffer, values.byteOffset, 2 * n);
        for (let i = 0; i < n; i++) out[i] = fromHalves(halves[2 * i]!, halves[2 * i + 1]!);
      } else for (let i = 0; i < n; i++) out[i] = int64(values[i]!);
      break;
    default:
      // b, c: a byte each, which reads as its lowest bit.
      for (let i = 0; i < n; i++) out[i] = (Number(values[i]) & 1) === 1;
  }
  return out;
}

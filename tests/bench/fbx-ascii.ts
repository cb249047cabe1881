// A node tree written as ASCII FBX 7.4, as the FBX SDK lays it out: the bench's 7.x rewrite of
// an ASCII 6.x file (tests/bench/upgrade.ts), so the two loads it compares differ in version
// only, not in format. Binary names (`Name\0\x01Class`) are written `Class::Name`; arrays as
// `*N { a: … }`; raw bytes as base64.
import type { FBXNode, FBXValue } from '../../src/fbx/fbx-tree.ts';

export function writeFBXAscii(nodes: readonly FBXNode[], version = 7400): string {
  const out: string[] = [`; FBX ${Math.floor(version / 1000)}.${Math.floor(version / 100) % 10}.0 project file`, ''];
  for (const n of nodes) write(out, n, '', []);
  return `${out.join('\n')}\n`;
}

function write(out: string[], n: FBXNode, indent: string, ancestors: string[]): void {
  const inHeader = ancestors.length === 1 && ancestors[0] === 'FBXHeaderExtension';
  const props = inHeader && n.name === 'FBXVersion' ? ['7400'] : n.props.map(value);
  const array = n.props.length === 1 && ArrayBuffer.isView(n.props[0]) && !(n.props[0] instanceof Uint8Array);
  if (array) {
    const a = n.props[0] as ArrayLike<number | bigint>;
    out.push(`${indent}${n.name}: *${a.length} {`, `${indent}\ta: ${Array.from(a, number).join(',')}`, `${indent}}`);
    return;
  }
  const head = `${indent}${n.name}: ${props.join(', ')}`;
  if (!n.children.length) {
    out.push(head);
    return;
  }
  out.push(`${head} {`);
  ancestors.push(n.name);
  for (const c of n.children) write(out, c, `${indent}\t`, ancestors);
  ancestors.pop();
  out.push(`${indent}}`);
}

function number(x: number | bigint): string {
  if (typeof x === 'bigint') return String(x);
  if (Number.isNaN(x)) return 'nan';
  if (!Number.isFinite(x)) return x > 0 ? 'inf' : '-inf';
  return String(x);
}

function value(v: FBXValue): string {
  if (typeof v === 'number' || typeof v === 'bigint') return number(v);
  if (typeof v === 'boolean') return v ? 'T' : 'F';
  if (typeof v === 'string') {
    const named = v.split('\u0000\u0001');
    const s = named.length === 2 ? `${named[1]}::${named[0]}` : v;
    return `"${s.replace(/"/g, '&quot;')}"`;
  }
  if (v instanceof Uint8Array) return `"${Buffer.from(v).toString('base64')}"`;
  return `*${v.length} { a: ${Array.from(v as ArrayLike<number | bigint>, number).join(',')} }`;
}

// Writes a node tree as ASCII FBX, so the fuzzer has an ASCII source of its own (the
// default scene) where the corpus is absent.
import type { FBXNode, FBXValue } from '../../src/fbx/fbx-tree.ts';

function scalar(v: number | bigint | string | boolean): string {
  if (typeof v === 'string') {
    // Binary files name objects `Name\0\x01Class`; ASCII files write `Class::Name`.
    const at = v.indexOf('\0\x01');
    const text = at < 0 ? v : `${v.slice(at + 2)}::${v.slice(0, at)}`;
    return `"${text.replace(/"/g, '&quot;')}"`;
  }
  if (typeof v === 'boolean') return v ? 'T' : 'F';
  return String(v);
}

function value(v: FBXValue): string {
  if (typeof v === 'object' && v !== null && 'length' in v && typeof v !== 'string') {
    if (v instanceof Uint8Array && !(v as unknown as { BYTES_PER_ELEMENT: number }).BYTES_PER_ELEMENT) return '""';
    const items = Array.from(v as ArrayLike<number | bigint>, (x) => String(x));
    return `*${items.length} {\n\ta: ${items.join(',')}\n}`;
  }
  return scalar(v as number | bigint | string | boolean);
}

function node(n: FBXNode, indent: string): string {
  // Raw bytes (embedded media) have no ASCII form here: left out.
  const props = n.props.filter((p, k) => !(p instanceof Uint8Array && n.types?.[k] === 'R')).map(value);
  const arrays = props.filter((p) => p.startsWith('*'));
  const plain = props.filter((p) => !p.startsWith('*'));
  let s = `${indent}${n.name}: ${plain.join(', ')}`;
  if (arrays.length === 1 && plain.length === 0) s = `${indent}${n.name}: ${arrays[0]!.replace(/\n/g, `\n${indent}`)}`;
  if (n.children.length) s += ` {\n${n.children.map((c) => node(c, `${indent}\t`)).join('\n')}\n${indent}}`;
  return s;
}

export function writeFBXAscii(nodes: readonly FBXNode[], version = 7400): string {
  const v = String(version);
  return `; FBX ${v[0]}.${v[1]}.${v[2]} project file\n; Written by valo's fuzz harness\n\n${nodes.map((n) => node(n, '')).join('\n')}\n`;
}

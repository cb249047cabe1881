// Uniform blocks on a context that has none (headless-gl's WebGL2 flattens them and gives
// their members no locations): each `uniform Block { … };` becomes plain uniforms in the
// source, line for line, and the program sets them from the std140 bytes of the buffer bound
// at the block's binding. The shader files stay as they are. Programs reach this through
// the context (GLContext.blockFlattening, set by useBlockFlattening), which valo/node fills
// in, so a browser bundle, whose contexts all have blocks, leaves it out. (The type-only
// imports of context and program point back at what uses this.)
import { ShaderError } from '../errors.js';
import type { GLContext } from './context.js';
import type { UniformBlockInfo, UniformInfo } from './program.js';
import type { AssembledSource } from './shader-source.js';

/** One member of a flattened block: where its values sit in the block's std140 bytes. */
export interface FlatMember {
  name: string;
  /** 'f' float, 'i' int or bool, 'u' uint. */
  scalar: 'f' | 'i' | 'u';
  /** Byte offset of element 0. */
  offset: number;
  /** Array elements (1 for a plain member). */
  count: number;
  /** Bytes from one element to the next (std140: a multiple of 16 for arrays). */
  stride: number;
  /** Columns (1 for scalars and vectors) and the components of each. */
  columns: number;
  rows: number;
}

export interface FlatBlock {
  name: string;
  /** std140 size in bytes, rounded up to 16. */
  size: number;
  members: FlatMember[];
}

const SCALARS: Record<string, 'f' | 'i' | 'u'> = { float: 'f', int: 'i', uint: 'u', bool: 'i' };
const VECTORS: Record<string, 'f' | 'i' | 'u'> = { vec: 'f', ivec: 'i', uvec: 'u', bvec: 'i' };

/** Columns and rows of a GLSL ES 3.00 block member type; null for anything else (structs). */
function shapeOf(type: string): { scalar: 'f' | 'i' | 'u'; columns: number; rows: number } | null {
  if (SCALARS[type]) return { scalar: SCALARS[type]!, columns: 1, rows: 1 };
  const v = /^([iub]?vec)([234])$/.exec(type);
  if (v) return { scalar: VECTORS[v[1]!]!, columns: 1, rows: Number(v[2]) };
  const m = /^mat([234])(?:x([234]))?$/.exec(type);
  if (m) return { scalar: 'f', columns: Number(m[1]), rows: Number(m[2] ?? m[1]) };
  return null;
}

/** Comments as spaces, newlines kept, so offsets and line numbers stay where they were. */
function blankComments(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (c) => c.replace(/[^\n]/g, ' '));
}

/** `#define NAME value` lines of the assembled source, for array sizes such as `MAX_LIGHTS * 2`. */
function definesOf(text: string): Map<string, string> {
  const out = new Map<string, string>();
  for (const m of text.matchAll(/^[ \t]*#[ \t]*define[ \t]+(\w+)[ \t]+([^\n]*)$/gm)) out.set(m[1]!, m[2]!.trim());
  return out;
}

/** An array size: an integer expression of literals, defines, + - * / and parentheses. */
function arraySize(expr: string, defines: Map<string, string>, fail: (why: string) => never): number {
  let s = expr;
  for (let i = 0; i < 16 && /[A-Za-z_]/.test(s); i++)
    s = s.replace(/[A-Za-z_]\w*/g, (name) => {
      const d = defines.get(name);
      if (d === undefined) fail(`the array size ${expr} names ${name}, which is not a #define`);
      return `(${d})`;
    });
  const tokens = s.match(/\d+|[-+*/()]/g) ?? [];
  if (tokens.join('') !== s.replace(/\s+/g, '').replace(/[uU]/g, ''))
    fail(`the array size ${expr} is not an integer expression`);
  let at = 0;
  const primary = (): number => {
    const t = tokens[at++];
    if (t === '(') {
      const v = sum();
      at++;
      return v;
    }
    if (t === '-') return -primary();
    return Number(t);
  };
  const product = (): number => {
    let v = primary();
    while (tokens[at] === '*' || tokens[at] === '/')
      v = tokens[at++] === '*' ? v * primary() : Math.trunc(v / primary());
    return v;
  };
  const sum = (): number => {
    let v = product();
    while (tokens[at] === '+' || tokens[at] === '-') v = tokens[at++] === '+' ? v + product() : v - product();
    return v;
  };
  const n = sum();
  if (!Number.isInteger(n) || n < 1) fail(`the array size ${expr} is not a positive integer`);
  return n;
}

const BLOCK = /\b(?:layout\s*\(([^)]*)\)\s*)?uniform\s+(\w+)\s*\{([^{}]*)\}\s*(\w*)\s*;/g;

/**
 * Rewrites every uniform block of an assembled source as plain uniforms, keeping its lines,
 * and says where each member's values sit in the block's bytes. Throws a ShaderError at the
 * user's line for what has no plain-uniform form: instance names, structs, row_major.
 */
export function flattenBlocks(
  source: AssembledSource,
  fileName: string,
): { source: AssembledSource; blocks: FlatBlock[] } {
  const clean = blankComments(source.text);
  const defines = definesOf(clean);
  const blocks: FlatBlock[] = [];
  let text = '';
  let last = 0;
  for (const m of clean.matchAll(BLOCK)) {
    const at = m.index;
    const lineIndex = clean.slice(0, at).split('\n').length - 1;
    const fail = (why: string): never => {
      const where = source.lines[lineIndex];
      throw new ShaderError(
        'BLOCK_UNSUPPORTED',
        `${where?.file ?? fileName}:${where?.line ?? 0}: uniform block ${m[2]} cannot run on this context, which has no uniform blocks (headless-gl): ${why}. Render it with the chromium engine.`,
        { stage: 'link', file: where?.file ?? fileName, line: where?.line ?? 0, log: '', sourceLine: where?.text },
      );
    };
    const qualifiers = (m[1] ?? '').split(',').map((q) => q.trim());
    if (qualifiers.some((q) => /row_major|packed|shared/.test(q))) fail(`its layout (${m[1]}) is not std140`);
    if (m[4]) fail(`it has an instance name (${m[4]}), which plain uniforms cannot keep`);
    const members: FlatMember[] = [];
    let offset = 0;
    const body = m[3]!;
    const rewritten = body.split(';').map((decl, i, all) => {
      if (i === all.length - 1) return decl; // after the last ';': whitespace only
      const d = /^(\s*)(?:(?:lowp|mediump|highp)\s+)?(?:layout\s*\(([^)]*)\)\s*)?(\w+)\s+([\s\S]+)$/.exec(decl);
      if (!d) fail(`"${decl.trim()}" is not a member declaration`);
      if (d![2]) fail(`member layout (${d![2]}) is not std140's column_major default`);
      const shape = shapeOf(d![3]!);
      if (!shape) fail(`its member type ${d![3]} (a struct?) has no plain-uniform form here`);
      for (const one of d![4]!.split(',')) {
        const n = /^\s*(\w+)\s*(?:\[([^\]]+)\])?\s*$/.exec(one);
        if (!n) fail(`"${one.trim()}" is not a member name`);
        const count = n![2] ? arraySize(n![2], defines, fail) : 1;
        const { columns, rows } = shape!;
        // std140: vectors of 3 and 4, matrix columns and array elements sit on 16 bytes.
        const element = columns > 1 || rows > 2 ? 16 * columns : rows * 4;
        const align = count > 1 || columns > 1 || rows > 2 ? 16 : rows * 4;
        const stride = count > 1 ? Math.ceil(element / 16) * 16 : element;
        offset = Math.ceil(offset / align) * align;
        members.push({ name: n![1]!, scalar: shape!.scalar, offset, count, stride, columns, rows });
        offset += count > 1 ? stride * count : columns > 1 ? 16 * columns : rows === 3 ? 12 : element;
      }
      return `${d![1]}uniform ${decl.slice(d![1]!.length)}`;
    });
    blocks.push({ name: m[2]!, size: Math.ceil(offset / 16) * 16, members });
    // The block's own lines become blank ones: the members keep the lines they had.
    const header = m[0].slice(0, m[0].indexOf('{') + 1).replace(/[^\n]/g, ' ');
    const tail = m[0].slice(m[0].lastIndexOf('}')).replace(/[^\n]/g, ' ');
    text += source.text.slice(last, at) + header + rewritten.join(';') + tail;
    last = at + m[0].length;
  }
  if (!blocks.length) return { source, blocks };
  return { source: { text: text + source.text.slice(last), lines: source.lines }, blocks };
}

/** A member's values gathered from the block's bytes, as its uniform call takes them. */
export function memberValues(m: FlatMember, bytes: Uint8Array, count: number): Float32Array | Int32Array | Uint32Array {
  const n = Math.min(count, m.count) * m.columns * m.rows;
  const out = m.scalar === 'f' ? new Float32Array(n) : m.scalar === 'u' ? new Uint32Array(n) : new Int32Array(n);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let k = 0;
  for (let e = 0; e < n / (m.columns * m.rows); e++)
    for (let c = 0; c < m.columns; c++)
      for (let r = 0; r < m.rows; r++) {
        const at = m.offset + e * m.stride + c * 16 + r * 4;
        if (at + 4 > bytes.byteLength) return out;
        out[k++] =
          m.scalar === 'f'
            ? view.getFloat32(at, true)
            : m.scalar === 'u'
              ? view.getUint32(at, true)
              : view.getInt32(at, true);
      }
  return out;
}

/** A program's blocks as plain uniforms: its sources rewritten, its members found, and set before each draw. */
export interface FlatProgram {
  /** Rewrites one stage's source; its blocks join the program's. */
  flatten(source: AssembledSource, fileName: string): AssembledSource;
  /** After the link: gives each block its binding and lists it; returns the member names, which are not plain uniforms of the program. */
  reflect(
    handle: WebGLProgram,
    bindingFor: (block: string) => number,
    blocks: Map<string, UniformBlockInfo>,
  ): Set<string>;
  /** Before a draw: sends each member whose block's bound bytes changed since the last draw. */
  sync(send: (u: UniformInfo, values: Float32Array | Int32Array | Uint32Array) => void): void;
}

/** What a context without uniform blocks flattens them with (GLContext.blockFlattening). */
export interface BlockFlattening {
  program(ctx: GLContext): FlatProgram;
}

class FlatBlocks implements FlatProgram {
  private blocks = new Map<string, FlatBlock>();
  private bound: { binding: number; members: { m: FlatMember; u: UniformInfo }[]; from: unknown; version: number }[] =
    [];

  constructor(private readonly ctx: GLContext) {}

  flatten(source: AssembledSource, fileName: string): AssembledSource {
    const f = flattenBlocks(source, fileName);
    for (const b of f.blocks) this.blocks.set(b.name, b);
    return f.source;
  }

  reflect(handle: WebGLProgram, bindingFor: (block: string) => number, blocks: Map<string, UniformBlockInfo>) {
    const gl = this.ctx.gl;
    const byName = new Map<string, { block: number; m: FlatMember }>();
    this.bound = [...this.blocks.values()].map((b, i) => {
      const binding = bindingFor(b.name);
      const uniforms = b.members.map((m) => (m.count > 1 ? `${m.name}[0]` : m.name));
      blocks.set(b.name, { name: b.name, index: -1, binding, size: b.size, uniforms });
      for (const m of b.members) byName.set(m.name, { block: i, m });
      return { binding, members: [], from: null, version: -1 };
    });
    const count = gl.getProgramParameter(handle, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < count; i++) {
      const u = gl.getActiveUniform(handle, i)!;
      const name = u.name.endsWith('[0]') ? u.name.slice(0, -3) : u.name;
      const member = byName.get(name);
      const location = member && gl.getUniformLocation(handle, u.name);
      if (member && location)
        this.bound[member.block]!.members.push({ m: member.m, u: { name, location, type: u.type, size: u.size } });
    }
    return new Set(byName.keys());
  }

  sync(send: (u: UniformInfo, values: Float32Array | Int32Array | Uint32Array) => void): void {
    for (const b of this.bound) {
      const from = this.ctx.blockBytes.get(b.binding);
      if (!from || (from === b.from && from.version === b.version)) continue;
      b.from = from;
      b.version = from.version;
      for (const { m, u } of b.members) send(u, memberValues(m, from.bytes, u.size));
    }
  }
}

export const blockFlattening: BlockFlattening = { program: (ctx) => new FlatBlocks(ctx) };

// What a parsed stage declares: its varyings, layout qualifiers and main(), read from the
// tree. The declarations are turned into plain globals on the way, since an emulated
// stage is a vertex shader whose inputs come from textures and whose outputs go to
// transform feedback.
import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import { blankLines, newlinesIn, unsupported, type ParsedStage } from './glsl.js';

type Node<T extends AstNode['type']> = Extract<AstNode, { type: T }>;

/** Varying types the emulation carries: scalars and vectors, each in one RGBA32F texel. */
export const VARYING_TYPES = {
  float: { n: 1, kind: 'float' },
  vec2: { n: 2, kind: 'float' },
  vec3: { n: 3, kind: 'float' },
  vec4: { n: 4, kind: 'float' },
  int: { n: 1, kind: 'int' },
  ivec2: { n: 2, kind: 'int' },
  ivec3: { n: 3, kind: 'int' },
  ivec4: { n: 4, kind: 'int' },
  uint: { n: 1, kind: 'uint' },
  uvec2: { n: 2, kind: 'uint' },
  uvec3: { n: 3, kind: 'uint' },
  uvec4: { n: 4, kind: 'uint' },
} as const;
export type VaryingType = keyof typeof VARYING_TYPES;

export interface Varying {
  name: string;
  type: VaryingType;
  direction: 'in' | 'out';
  /** `patch in` / `patch out`: one value per patch. */
  patch: boolean;
  /** Declared as an array (`[]` or `[n]`): one value per vertex of the patch or primitive. */
  perVertex: boolean;
  /** `flat`, `smooth` or `noperspective`, kept where the value reaches the rasteriser. */
  interpolation: string;
  node: AstNode;
}

export interface StageInterface {
  inputs: Varying[];
  outputs: Varying[];
  /** `layout(…) in;` and `layout(…) out;` identifiers, with their values (true when bare). */
  layoutIn: Map<string, string | true>;
  layoutOut: Map<string, string | true>;
  layoutNodes: { in: AstNode[]; out: AstNode[] };
  main: Node<'function'>;
}

const STORAGE = new Set(['in', 'out', 'patch', 'centroid', 'sample', 'invariant', 'precise']);
const INTERPOLATION = new Set(['flat', 'smooth', 'noperspective']);

/** A vector or scalar of the same kind packed into a vec4, for a texel. */
export function pack(expr: string, type: VaryingType): string {
  const n = VARYING_TYPES[type].n;
  return n === 4 ? `vec4(${expr})` : `vec4(${expr}${', 0.0'.repeat(4 - n)})`;
}

/** A texel unpacked to the varying's type. */
export function unpack(texel: string, type: VaryingType): string {
  const swizzle = ['x', 'xy', 'xyz', 'xyzw'][VARYING_TYPES[type].n - 1]!;
  return `${type}((${texel}).${swizzle})`;
}

function keyword(q: AstNode): string | undefined {
  return q.type === 'keyword' ? (q.token as string) : undefined;
}

function layoutIds(parsed: ParsedStage, q: Node<'layout_qualifier'>): [string, string | true][] {
  return q.qualifiers.map((id) => {
    const name = id.identifier.identifier;
    if (!id.expression) return [name, true];
    const e = id.expression as AstNode;
    if (e.type !== 'int_constant')
      throw unsupported(
        parsed,
        e,
        `layout(${name} = …) with a value other than an integer literal`,
        'Write the number itself.',
      );
    return [name, e.token];
  });
}

/**
 * Reads and strips the stage's interface. `keepOutputs` leaves `out` declarations alone
 * (a stage whose outputs go straight to the fragment shader).
 */
export function readInterface(
  parsed: ParsedStage,
  options: { keepOutputs?: boolean; keepInputs?: boolean } = {},
): StageInterface {
  const inputs: Varying[] = [];
  const outputs: Varying[] = [];
  const layoutIn = new Map<string, string | true>();
  const layoutOut = new Map<string, string | true>();
  const layoutNodes: { in: AstNode[]; out: AstNode[] } = { in: [], out: [] };
  let main: Node<'function'> | undefined;
  const program = parsed.ast.program;
  program.forEach((node, index) => {
    if (node.type === 'function' && node.prototype.header.name.identifier === 'main') main = node;
    if (node.type !== 'declaration_statement') return;
    const decl = node.declaration;
    if (decl.type === 'interface_declarator') {
      const q = decl.qualifiers.map(keyword).find((k) => k === 'in' || k === 'out');
      if (q)
        throw unsupported(
          parsed,
          node,
          `the interface block "${decl.interface_type.identifier}"`,
          'Declare each varying on its own instead (`out vec3 vNormal;`).',
        );
      return;
    }
    if (decl.type === 'qualifier_declarator') {
      // `layout(triangles, ccw) in;` and the like.
      const words = decl.qualifiers.map(keyword);
      const dir = words.includes('in') ? 'in' : words.includes('out') ? 'out' : undefined;
      if (!dir || decl.declarations.length) return;
      const target = dir === 'in' ? layoutIn : layoutOut;
      for (const q of decl.qualifiers)
        if (q.type === 'layout_qualifier') for (const [k, v] of layoutIds(parsed, q)) target.set(k, v);
      layoutNodes[dir].push(node);
      program[index] = blankLines(newlinesIn(node)) as never;
      return;
    }
    if (decl.type !== 'declarator_list') return;
    const qualifiers = decl.specified_type.qualifiers ?? [];
    const words = qualifiers.map(keyword);
    const dir = words.includes('in') ? 'in' : words.includes('out') ? 'out' : undefined;
    if (!dir) return;
    const keep = dir === 'out' ? options.keepOutputs : options.keepInputs;
    const spec = decl.specified_type.specifier;
    const typeName =
      spec.specifier.type === 'keyword'
        ? (spec.specifier.token as string)
        : spec.specifier.type === 'identifier' || spec.specifier.type === 'type_name'
          ? spec.specifier.identifier
          : 'struct';
    if (!(typeName in VARYING_TYPES)) {
      throw unsupported(
        parsed,
        node,
        `a varying of type ${typeName}`,
        'Pass floats, vectors or integer vectors; split matrices into vec4 columns.',
      );
    }
    if (spec.quantifier?.length)
      throw unsupported(
        parsed,
        node,
        'an array type specifier on a varying',
        'Put the brackets after the name (`in vec3 vNormal[];`).',
      );
    const interpolation = words.find((w) => w && INTERPOLATION.has(w)) ?? '';
    // GLSL ES 3.00 reserves the word; WebGL2 interpolates with perspective only.
    if (interpolation === 'noperspective')
      throw unsupported(
        parsed,
        node,
        'noperspective interpolation',
        'WebGL2 has none; use smooth (the default) or flat.',
      );
    for (const d of decl.declarations) {
      const dims = d.quantifier ?? [];
      if (dims.length > 1)
        throw unsupported(
          parsed,
          node,
          `the array of arrays ${d.identifier.identifier}`,
          'Use one dimension, the per-vertex one.',
        );
      (dir === 'in' ? inputs : outputs).push({
        name: d.identifier.identifier,
        type: typeName as VaryingType,
        direction: dir,
        patch: words.includes('patch'),
        perVertex: dims.length === 1,
        interpolation,
        node,
      });
    }
    if (keep) {
      // Integer outputs that reach the fragment shader must be flat in GLSL ES.
      if (dir === 'out' && !interpolation && VARYING_TYPES[typeName as VaryingType].kind !== 'float') {
        decl.specified_type.qualifiers = [
          { type: 'keyword', token: 'flat', whitespace: ' ' } as AstNode as never,
          ...qualifiers,
        ];
      }
      return;
    }
    // The varying becomes a plain global of the same type; sizes of per-vertex arrays are
    // set by the stage's rewriter.
    const rest = qualifiers.filter((q) => {
      const k = keyword(q);
      return q.type !== 'layout_qualifier' && !(k && (STORAGE.has(k) || INTERPOLATION.has(k)));
    });
    decl.specified_type.qualifiers = rest.length ? rest : null!;
  });
  if (!main) throw unsupported(parsed, undefined, 'a stage without main()', 'Add `void main()`.');
  return { inputs, outputs, layoutIn, layoutOut, layoutNodes, main };
}

/** Sets the size of a global per-vertex array that was `in T name[]`. */
export function sizeArray(v: Varying, size: number): void {
  const decl = (v.node as Node<'declaration_statement'>).declaration as Node<'declarator_list'>;
  for (const d of decl.declarations) {
    if (d.identifier.identifier !== v.name || !d.quantifier?.length) continue;
    d.quantifier[0]!.expression = { type: 'int_constant', token: String(size), whitespace: '' } as AstNode as never;
  }
}

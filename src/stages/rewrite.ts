// The stage emulation's shader rewriting. Each user stage becomes a WebGL2 vertex shader:
// its inputs are fetched from RGBA32F textures that hold the previous stage's records (one
// texel per varying), and its outputs are written, one texel each, to transform feedback.
// The rewriting works on the parsed tree: renamed built-ins, declarations turned into
// globals, main() renamed and called from a generated main(). Generated code goes on one
// line before the user's text and after it, so the user's lines keep their numbers.
import type { AstNode } from '@shaderfrog/glsl-parser/ast/index.js';
import { ShaderError, type ShaderStage } from '../errors.js';
import type { AssembledSource, SourceLine } from '../gl/shader-source.js';
// Its index file by name: the package has no main or exports field, and Node warns (DEP0151) on the bare name.
import { generate } from '@shaderfrog/glsl-parser/index.js';
import {
  blankLines,
  emitStage,
  newlinesIn,
  parseExpression,
  parseStatements,
  unsupported,
  walk,
  type ParsedStage,
} from './glsl.js';
import {
  pack,
  readInterface,
  sizeArray,
  unpack,
  type StageInterface,
  type Varying,
  type VaryingType,
} from './interface.js';
import type { TessMode, TessOrder, TessSpacing } from './tessellator.js';

type Node<T extends AstNode['type']> = Extract<AstNode, { type: T }>;

/** Width of the record textures; a record's texel i sits at (i % W, i / W). */
export const RECORD_TEXTURE_WIDTH = 1024;

/** Where each value sits in a stage's records, one texel per value. */
export interface RecordLayout {
  texels: number;
  slots: Map<string, { texel: number; type: VaryingType }>;
}

/** A generated vertex shader for one pass, split into programs by what one transform feedback can hold. */
export interface PassSource {
  /** The user's stage it emulates. */
  stage: ShaderStage;
  file: string;
  /** One source per chunk of captured texels; a draw pass has one and captures none. */
  chunks: { source: AssembledSource; varyings: string[] }[];
  /** Samplers and uniforms the pass itself feeds. */
  layout?: RecordLayout;
}

const COMMON =
  'vec4 _valo_texel(highp sampler2D t, int i) { return texelFetch(t, ivec2(i & 1023, i >> 10), 0); } ' +
  'int _valo_index(highp usampler2D t, int i) { return int(texelFetch(t, ivec2(i & 1023, i >> 10), 0).r); }';

const PROLOGUE = [
  '#version 300 es',
  'precision highp float;',
  'precision highp int;',
  'precision highp sampler2D;',
  'precision highp usampler2D;',
];

/** Reads texel `texel` of record `record` from the textures named `prefix0…` of a layout split in chunks of `perChunk`. */
export function fetchCode(
  prefix: string,
  layout: RecordLayout,
  perChunk: number,
  record: string,
  texel: number,
): string {
  const chunk = Math.floor(texel / perChunk);
  const size = Math.min(perChunk, layout.texels - chunk * perChunk);
  return `_valo_texel(${prefix}${chunk}, (${record}) * ${size} + ${texel - chunk * perChunk})`;
}

export function chunkCount(layout: RecordLayout, perChunk: number): number {
  return Math.max(1, Math.ceil(layout.texels / perChunk));
}

function samplerDecls(prefix: string, layout: RecordLayout, perChunk: number): string {
  let s = '';
  for (let c = 0; c < chunkCount(layout, perChunk); c++) s += `uniform highp sampler2D ${prefix}${c}; `;
  return s;
}

function layoutOf(entries: [string, VaryingType][]): RecordLayout {
  const slots = new Map<string, { texel: number; type: VaryingType }>();
  entries.forEach(([name, type], texel) => slots.set(name, { texel, type }));
  return { texels: entries.length, slots };
}

/** Splits `texels` (vec4 expressions) into chunks and builds each chunk's outputs and stores. */
function captureChunks(
  texels: string[],
  perChunk: number,
  build: (outs: string, stores: string, varyings: string[]) => AssembledSource,
): PassSource['chunks'] {
  const chunks: PassSource['chunks'] = [];
  for (let start = 0; start < Math.max(texels.length, 1); start += perChunk) {
    const range = texels.slice(start, start + perChunk);
    const varyings = range.map((_, i) => `_valo_o${start + i}`);
    const outs = varyings.map((v) => `out vec4 ${v};`).join(' ');
    const stores = range.map((e, i) => `${varyings[i]} = ${e};`).join(' ');
    chunks.push({ source: build(outs, stores, varyings), varyings });
  }
  return chunks;
}

interface Renames {
  identifiers: Record<string, string>;
  fields?: Record<string, string>;
  /** Built-ins (or functions) with no emulation, with what to do instead. */
  unsupported?: Record<string, string>;
}

/** Built-ins a WebGL2 vertex shader has, which every emulated stage may use as they are. */
const VERTEX_BUILTINS = new Set([
  'gl_Position',
  'gl_PointSize',
  'gl_VertexID',
  'gl_InstanceID',
  'gl_MaxVertexAttribs',
  'gl_MaxVertexUniformVectors',
  'gl_MaxTextureImageUnits',
  'gl_MaxVertexTextureImageUnits',
  'gl_MaxCombinedTextureImageUnits',
  'gl_MaxDrawBuffers',
  'gl_DepthRange',
]);

/** Renames built-ins in the tree and rejects those the emulation has not got. */
function renameBuiltins(parsed: ParsedStage, r: Renames): void {
  walk(parsed.ast, {
    field_selection: {
      enter(path) {
        const sel = path.node.selection as unknown as Node<'identifier'>;
        const to = r.fields?.[sel.identifier];
        if (to) sel.identifier = to;
        else if (sel.identifier.startsWith('gl_'))
          throw unsupported(
            parsed,
            path.node,
            `the member ${sel.identifier}`,
            'gl_in[] and gl_out[] carry gl_Position and gl_PointSize here.',
          );
        path.skip();
      },
    },
    identifier: {
      enter(path) {
        const id = path.node.identifier;
        const advice = r.unsupported?.[id];
        if (advice !== undefined) throw unsupported(parsed, path.node, id, advice);
        const to = r.identifiers[id];
        if (to) path.node.identifier = to;
        else if (id.startsWith('gl_') && !VERTEX_BUILTINS.has(id))
          throw unsupported(
            parsed,
            path.node,
            `the built-in ${id}`,
            'See shaders/README.md for the built-ins each emulated stage has.',
          );
      },
    },
  });
}

function renameMain(i: StageInterface, to: string): void {
  i.main.prototype.header.name.identifier = to;
}

function layoutNumber(
  parsed: ParsedStage,
  map: Map<string, string | true>,
  key: string,
  nodes: AstNode[],
): number | undefined {
  const v = map.get(key);
  if (v === undefined) return undefined;
  const n = v === true ? NaN : Number(v);
  if (!Number.isInteger(n) || n < 1)
    throw unsupported(parsed, nodes[0], `layout(${key} = ${String(v)})`, `Give ${key} a positive integer.`);
  return n;
}

function linkError(file: string, message: string): ShaderError {
  return new ShaderError('SHADER_LINK', `${file}: link error: ${message}`, {
    stage: 'link',
    file,
    line: 0,
    log: message,
  });
}

/** The previous stage's output a per-vertex or patch input reads, by name and type, as GL links them. */
function match(
  parsed: ParsedStage,
  input: Varying,
  from: RecordLayout,
  key: string,
  fromFile: string,
): { texel: number; type: VaryingType } {
  const slot = from.slots.get(key);
  if (!slot) throw linkError(parsed.file.name, `the input ${input.name} has no matching output in ${fromFile}.`);
  if (slot.type !== input.type)
    throw linkError(
      parsed.file.name,
      `the input ${input.name} is ${input.type} but ${fromFile} writes it as ${slot.type}.`,
    );
  return slot;
}

const PER_VERTEX_STRUCT = 'struct _valo_PerVertex { vec4 position; float pointSize; };';

// ---------------------------------------------------------------------------------------
// Vertex stage, captured

export interface VertexCapture extends PassSource {
  layout: RecordLayout;
}

/** The user's vertex shader run over the mesh's vertices, every output captured. */
export function rewriteVertex(parsed: ParsedStage, perChunk: number): VertexCapture {
  const iface = readInterface(parsed, { keepInputs: true });
  for (const o of iface.outputs)
    if (o.perVertex)
      throw unsupported(parsed, o.node, `the array output ${o.name}`, 'Vertex outputs are one value each.');
  renameMain(iface, '_valo_user_main');
  const layout = layoutOf([
    ['gl_Position', 'vec4'],
    ...iface.outputs.map((o): [string, VaryingType] => [o.name, o.type]),
  ]);
  const texels = ['gl_Position', ...iface.outputs.map((o) => pack(o.name, o.type))];
  const chunks = captureChunks(texels, perChunk, (outs, stores) =>
    emitStage(parsed, PROLOGUE, '', `${outs}\nvoid main() { _valo_user_main(); ${stores} }`),
  );
  return { stage: 'vertex', file: parsed.file.name, chunks, layout };
}

// ---------------------------------------------------------------------------------------
// Tessellation control: one invocation of the pass per patch runs every invocation of the
// user's shader in turn, phase by phase between barrier() calls.

export interface ControlCapture extends PassSource {
  layout: RecordLayout;
  /** Output vertices per patch (`layout(vertices = N) out`). */
  vertices: number;
  outputs: Varying[];
}

const CONTROL_RENAMES: Renames = {
  identifiers: {
    gl_in: '_valo_in',
    gl_out: '_valo_out',
    gl_InvocationID: '_valo_invocation',
    gl_PatchVerticesIn: '_valo_patchVerticesIn',
    gl_PrimitiveID: '_valo_primitive',
    gl_TessLevelOuter: '_valo_levelOuter',
    gl_TessLevelInner: '_valo_levelInner',
    gl_MaxPatchVertices: '_valo_maxPatchVertices',
    barrier: '_valo_barrier',
  },
  fields: { gl_Position: 'position', gl_PointSize: 'pointSize' },
  unsupported: {
    gl_Position: 'Write gl_out[gl_InvocationID].gl_Position.',
    gl_ClipDistance: 'Clip distances are not emulated.',
  },
};

/** Splits main's statements at top-level barrier() calls; locals that live across one become per-invocation arrays. */
function splitPhases(
  parsed: ParsedStage,
  main: Node<'function'>,
  invocations: number,
): { phases: number; hoisted: { text: string; line: number }[] } {
  const statements = main.body.statements;
  const isBarrier = (s: AstNode) =>
    s.type === 'expression_statement' &&
    s.expression?.type === 'function_call' &&
    (s.expression.identifier as Node<'identifier'>).identifier === '_valo_barrier';
  // barrier() anywhere else is not allowed by GLSL either.
  walk(main.body, {
    function_call: {
      enter(path) {
        const id = path.node.identifier as Node<'identifier'>;
        if (id.identifier !== '_valo_barrier') return;
        const parent = path.parentPath?.node as AstNode | undefined;
        if (!parent || !statements.includes(parent))
          throw unsupported(
            parsed,
            path.node,
            'barrier() inside control flow',
            'Call barrier() only at the top level of main(), as GLSL requires.',
          );
      },
    },
  });
  const barriers = statements.filter(isBarrier);
  if (!barriers.length) return { phases: 1, hoisted: [] };
  // A return before the last barrier would end only its phase here; GLSL forbids it.
  const lastBarrier = statements.lastIndexOf(barriers[barriers.length - 1]!);
  for (const st of statements.slice(0, lastBarrier)) {
    walk(st, {
      return_statement: {
        enter(path) {
          throw unsupported(
            parsed,
            path.node,
            'a return before barrier()',
            'GLSL allows barrier() only before any return in main().',
          );
        },
      },
    });
  }
  // Locals declared at the top of main() outlive a barrier: give each invocation its own,
  // as a global array under a name of ours. Only the uses the parser bound to that
  // declaration are renamed, so locals of inner blocks that shadow it keep their own.
  const scope = parsed.ast.scopes.find((sc) => sc.name === 'main');
  const hoisted: { text: string; line: number }[] = [];
  const uses = new Map<AstNode, string>();
  const declared: { index: number; list: Node<'declarator_list'>; node: AstNode }[] = [];
  statements.forEach((st, index) => {
    if (st.type !== 'declaration_statement' || st.declaration.type !== 'declarator_list') return;
    const list = st.declaration;
    const spec = list.specified_type.specifier.specifier;
    const type =
      spec.type === 'keyword'
        ? String(spec.token)
        : spec.type === 'identifier' || spec.type === 'type_name'
          ? spec.identifier
          : '';
    if (!type || list.specified_type.qualifiers?.length)
      throw unsupported(
        parsed,
        st,
        'this local declaration in a tessellation control main() with barrier()',
        'Move it to the global scope.',
      );
    for (const d of list.declarations) {
      if (d.quantifier?.length)
        throw unsupported(
          parsed,
          st,
          `the local array ${d.identifier.identifier} in a main() with barrier()`,
          'Declare it in a function that main() calls, or as a global.',
        );
      const name = d.identifier.identifier;
      hoisted.push({ text: `${type} _valo_l_${name}[${invocations}];`, line: st.location?.start.line ?? 1 });
      for (const ref of scope?.bindings[name]?.references ?? []) if (ref !== d.identifier) uses.set(ref, name);
    }
    declared.push({ index, list, node: st });
  });
  walk(main.body, {
    identifier: {
      enter(path) {
        const name = uses.get(path.node);
        if (name === undefined) return;
        const replacement = parseExpression(`_valo_l_${name}[_valo_invocation]`) as Node<'postfix'>;
        ((replacement.postfix as Node<'quantifier'>).rb as Node<'literal'>).whitespace = path.node.whitespace;
        path.replaceWith(replacement);
        path.skip();
      },
    },
  });
  // `T a = x, b;` becomes `_valo_l_a[_valo_invocation] = x;`, on the lines the declaration
  // had (its initialisers already renamed above).
  for (const { index, list, node } of declared.reverse()) {
    const assigns = list.declarations
      .filter((d) => d.initializer)
      .map((d) => `_valo_l_${d.identifier.identifier}[_valo_invocation] = ${generate(d.initializer!)};`);
    const nl = newlinesIn(node);
    const replacement = assigns.length ? parseStatements(assigns.join(' ')) : [blankLines(0)];
    const last = replacement[replacement.length - 1]! as Node<'expression_statement'>;
    if (last.type === 'expression_statement') {
      last.semi.whitespace = '';
      const inside = replacement.reduce((n, r) => n + (generate(r).match(/\n/g) ?? []).length, 0);
      last.semi.whitespace = '\n'.repeat(Math.max(0, nl - inside)) + ' ';
    } else (last as unknown as Node<'literal'>).whitespace = '\n'.repeat(nl);
    statements.splice(index, 1, ...replacement);
  }
  // Each barrier ends one phase function and starts the next.
  let phase = 0;
  for (let i = 0; i < statements.length; i++) {
    const s = statements[i]!;
    if (!isBarrier(s)) continue;
    phase++;
    statements[i] = {
      type: 'literal',
      literal: `} void _valo_phase${phase}() {`,
      whitespace: '\n'.repeat(newlinesIn(s)) + ' ',
    } as AstNode;
  }
  return { phases: phase + 1, hoisted };
}

export function rewriteControl(
  parsed: ParsedStage,
  from: RecordLayout,
  fromFile: string,
  patchVertices: number,
  perChunk: number,
): ControlCapture {
  const iface = readInterface(parsed);
  const vertices = layoutNumber(parsed, iface.layoutOut, 'vertices', iface.layoutNodes.out);
  if (vertices === undefined)
    throw unsupported(
      parsed,
      iface.main,
      'a tessellation control shader without layout(vertices = N) out',
      'Declare the number of output vertices.',
    );
  if (vertices > 32)
    throw unsupported(
      parsed,
      iface.layoutNodes.out[0],
      `layout(vertices = ${vertices})`,
      'Use at most 32 output vertices.',
    );
  renameBuiltins(parsed, CONTROL_RENAMES);
  for (const v of iface.inputs) {
    if (!v.perVertex)
      throw unsupported(
        parsed,
        v.node,
        `the input ${v.name} without []`,
        'Control-shader inputs are per-vertex arrays.',
      );
    sizeArray(v, patchVertices);
  }
  for (const v of iface.outputs) {
    if (v.patch && v.perVertex)
      throw unsupported(parsed, v.node, `the patch array ${v.name}`, 'Use separate patch outputs.');
    if (!v.patch && !v.perVertex)
      throw unsupported(
        parsed,
        v.node,
        `the output ${v.name} without []`,
        'Per-vertex outputs are arrays; per-patch ones are `patch out`.',
      );
    if (v.perVertex) sizeArray(v, vertices);
  }
  const { phases, hoisted } = splitPhases(parsed, iface.main, vertices);
  renameMain(iface, '_valo_phase0');

  const entries: [string, VaryingType][] = [
    ['gl_TessLevelOuter', 'vec4'],
    ['gl_TessLevelInner', 'vec4'],
  ];
  const texels = [
    'vec4(_valo_levelOuter[0], _valo_levelOuter[1], _valo_levelOuter[2], _valo_levelOuter[3])',
    'vec4(_valo_levelInner[0], _valo_levelInner[1], 0.0, 0.0)',
  ];
  for (let i = 0; i < vertices; i++) {
    entries.push([`gl_Position#${i}`, 'vec4']);
    texels.push(`_valo_out[${i}].position`);
    for (const v of iface.outputs.filter((o) => o.perVertex)) {
      entries.push([`${v.name}#${i}`, v.type]);
      texels.push(pack(`${v.name}[${i}]`, v.type));
    }
  }
  for (const v of iface.outputs.filter((o) => o.patch)) {
    entries.push([v.name, v.type]);
    texels.push(pack(v.name, v.type));
  }
  const layout = layoutOf(entries);

  let loads = `_valo_in[_valo_c].position = ${fetchCode('_valo_v', from, perChunk, '_valo_v', from.slots.get('gl_Position')!.texel)}; _valo_in[_valo_c].pointSize = 1.0; `;
  for (const v of iface.inputs) {
    const slot = match(parsed, v, from, v.name, fromFile);
    loads += `${v.name}[_valo_c] = ${unpack(fetchCode('_valo_v', from, perChunk, '_valo_v', slot.texel), v.type)}; `;
  }
  let calls = '';
  for (let p = 0; p < phases; p++)
    calls += `for (int _valo_i = 0; _valo_i < ${vertices}; _valo_i++) { _valo_invocation = _valo_i; _valo_phase${p}(); } `;
  const prelude =
    `${COMMON} ${PER_VERTEX_STRUCT} _valo_PerVertex _valo_in[${patchVertices}]; _valo_PerVertex _valo_out[${vertices}]; ` +
    `int _valo_invocation; int _valo_primitive; const int _valo_patchVerticesIn = ${patchVertices}; const int _valo_maxPatchVertices = 32; ` +
    `float _valo_levelOuter[4]; float _valo_levelInner[2]; ${samplerDecls('_valo_v', from, perChunk)}uniform highp usampler2D _valo_indices; uniform int _valo_first; ` +
    [...Array(phases - 1).keys()].map((p) => `void _valo_phase${p + 1}();`).join(' ');
  const chunks = captureChunks(texels, perChunk, (outs, stores) =>
    emitStage(
      parsed,
      PROLOGUE,
      prelude,
      `${outs}\nvoid main() { _valo_primitive = gl_VertexID; ` +
        `for (int _valo_i = 0; _valo_i < 4; _valo_i++) _valo_levelOuter[_valo_i] = 1.0; _valo_levelInner[0] = 1.0; _valo_levelInner[1] = 1.0; ` +
        `for (int _valo_i = 0; _valo_i < ${vertices}; _valo_i++) { _valo_out[_valo_i].position = vec4(0.0); _valo_out[_valo_i].pointSize = 1.0; } ` +
        `for (int _valo_c = 0; _valo_c < ${patchVertices}; _valo_c++) { int _valo_v = _valo_index(_valo_indices, _valo_first + gl_VertexID * ${patchVertices} + _valo_c); ${loads}} ` +
        `${calls}${stores} }`,
      { before: iface.main.location?.start.line ?? 1, globals: hoisted },
    ),
  );
  return { stage: 'tess-control', file: parsed.file.name, chunks, layout, vertices, outputs: iface.outputs };
}

// ---------------------------------------------------------------------------------------
// Tessellation evaluation: a vertex shader over the generated domain points.

export interface EvaluationPass extends PassSource {
  mode: TessMode;
  spacing: TessSpacing;
  order: TessOrder;
  pointMode: boolean;
  /** Set when a geometry stage follows and the outputs are captured. */
  layout?: RecordLayout;
  outputs: Varying[];
}

const EVALUATION_RENAMES: Renames = {
  identifiers: {
    gl_in: '_valo_in',
    gl_TessCoord: '_valo_tessCoord',
    gl_PatchVerticesIn: '_valo_patchVerticesIn',
    gl_PrimitiveID: '_valo_primitive',
    gl_TessLevelOuter: '_valo_levelOuter',
    gl_TessLevelInner: '_valo_levelInner',
    gl_MaxPatchVertices: '_valo_maxPatchVertices',
  },
  fields: { gl_Position: 'position', gl_PointSize: 'pointSize' },
  unsupported: { gl_ClipDistance: 'Clip distances are not emulated.' },
};

const MODES = new Set<string>(['triangles', 'quads', 'isolines']);
const SPACINGS = new Set<string>(['equal_spacing', 'fractional_even_spacing', 'fractional_odd_spacing']);

export function rewriteEvaluation(
  parsed: ParsedStage,
  control: ControlCapture,
  controlFile: string,
  perChunk: number,
  capture: boolean,
): EvaluationPass {
  const iface = readInterface(parsed, { keepOutputs: !capture });
  let mode: TessMode | undefined;
  let spacing: TessSpacing = 'equal_spacing';
  let order: TessOrder = 'ccw';
  let pointMode = false;
  for (const [k] of iface.layoutIn) {
    if (MODES.has(k)) mode = k as TessMode;
    else if (SPACINGS.has(k)) spacing = k as TessSpacing;
    else if (k === 'cw' || k === 'ccw') order = k;
    else if (k === 'point_mode') pointMode = true;
    else
      throw unsupported(
        parsed,
        iface.layoutNodes.in[0],
        `layout(${k}) in`,
        'The evaluation layout takes a mode, a spacing, cw/ccw and point_mode.',
      );
  }
  if (!mode)
    throw unsupported(
      parsed,
      iface.main,
      'an evaluation shader without layout(triangles | quads | isolines) in',
      'Declare the primitive mode.',
    );
  renameBuiltins(parsed, EVALUATION_RENAMES);
  const n = control.vertices;
  for (const v of iface.inputs) {
    if (v.patch) continue;
    if (!v.perVertex)
      throw unsupported(
        parsed,
        v.node,
        `the input ${v.name} without []`,
        'Per-vertex inputs are arrays; per-patch ones are `patch in`.',
      );
    sizeArray(v, n);
  }
  for (const o of iface.outputs)
    if (o.perVertex || o.patch)
      throw unsupported(parsed, o.node, `the output ${o.name}`, 'Evaluation outputs are one value each.');
  renameMain(iface, '_valo_user_main');
  const c = control.layout;
  const fetch = (texel: number) => fetchCode('_valo_c', c, perChunk, '_valo_primitive', texel);
  let loads = '';
  for (let i = 0; i < n; i++) {
    loads += `_valo_in[${i}].position = ${fetch(c.slots.get(`gl_Position#${i}`)!.texel)}; _valo_in[${i}].pointSize = 1.0; `;
    for (const v of iface.inputs.filter((x) => !x.patch))
      loads += `${v.name}[${i}] = ${unpack(fetch(match(parsed, v, c, `${v.name}#${i}`, controlFile).texel), v.type)}; `;
  }
  for (const v of iface.inputs.filter((x) => x.patch))
    loads += `${v.name} = ${unpack(fetch(match(parsed, v, c, v.name, controlFile).texel), v.type)}; `;
  loads +=
    `{ vec4 _valo_o = ${fetch(0)}; vec4 _valo_n = ${fetch(1)}; _valo_levelOuter[0] = _valo_o.x; _valo_levelOuter[1] = _valo_o.y; _valo_levelOuter[2] = _valo_o.z; _valo_levelOuter[3] = _valo_o.w; ` +
    `_valo_levelInner[0] = _valo_n.x; _valo_levelInner[1] = _valo_n.y; } `;
  const prelude =
    `${COMMON} ${PER_VERTEX_STRUCT} _valo_PerVertex _valo_in[${n}]; vec3 _valo_tessCoord; int _valo_primitive; ` +
    `const int _valo_patchVerticesIn = ${n}; const int _valo_maxPatchVertices = 32; float _valo_levelOuter[4]; float _valo_levelInner[2]; ` +
    `${samplerDecls('_valo_c', c, perChunk)}in vec4 _valo_domain;`;
  const start = `void main() { _valo_tessCoord = _valo_domain.xyz; _valo_primitive = int(_valo_domain.w); ${loads}_valo_user_main(); `;
  const base = {
    stage: 'tess-evaluation' as const,
    file: parsed.file.name,
    mode,
    spacing,
    order,
    pointMode,
    outputs: iface.outputs,
  };
  if (!capture)
    return { ...base, chunks: [{ source: emitStage(parsed, PROLOGUE, prelude, `${start}}`), varyings: [] }] };
  const layout = layoutOf([
    ['gl_Position', 'vec4'],
    ...iface.outputs.map((o): [string, VaryingType] => [o.name, o.type]),
  ]);
  const texels = ['gl_Position', ...iface.outputs.map((o) => pack(o.name, o.type))];
  const chunks = captureChunks(texels, perChunk, (outs, stores) =>
    emitStage(parsed, PROLOGUE, prelude, `${outs}\n${start}${stores} }`),
  );
  return { ...base, chunks, layout };
}

// ---------------------------------------------------------------------------------------
// Geometry: one invocation of the pass per output slot (primitive × max_vertices). Each
// runs the whole shader and keeps the slot-th vertex it emits, with its strip number.

export type GeometryInput = 'points' | 'lines' | 'triangles';
export type GeometryOutput = 'points' | 'line_strip' | 'triangle_strip';

export interface GeometryCapture extends PassSource {
  layout: RecordLayout;
  input: GeometryInput;
  output: GeometryOutput;
  maxVertices: number;
  outputs: Varying[];
}

export const GEOMETRY_INPUT_VERTICES: Record<GeometryInput, number> = { points: 1, lines: 2, triangles: 3 };

const GEOMETRY_RENAMES: Renames = {
  identifiers: {
    gl_in: '_valo_in',
    gl_PrimitiveIDIn: '_valo_primitive',
    gl_Position: '_valo_position',
    gl_PointSize: '_valo_pointSize',
    gl_PrimitiveID: '_valo_primitiveOut',
    EmitVertex: '_valo_emit',
    EndPrimitive: '_valo_end',
  },
  fields: { gl_Position: 'position', gl_PointSize: 'pointSize' },
  unsupported: {
    EmitStreamVertex: 'Vertex streams are not emulated; use EmitVertex().',
    EndStreamPrimitive: 'Vertex streams are not emulated; use EndPrimitive().',
    gl_Layer: 'Layered rendering is not emulated.',
    gl_ViewportIndex: 'Multiple viewports are not emulated.',
    gl_InvocationID: 'Geometry shader instancing is not emulated; drop layout(invocations = N).',
    gl_ClipDistance: 'Clip distances are not emulated.',
  },
};

/**
 * `from` is the previous stage's record layout (vertex or evaluation outputs), `input`
 * the primitive the draw gives (triangles from a mesh, or what the tessellator makes).
 */
export function rewriteGeometry(
  parsed: ParsedStage,
  from: RecordLayout,
  fromFile: string,
  drawn: GeometryInput,
  perChunk: number,
): GeometryCapture {
  const iface = readInterface(parsed);
  let input: GeometryInput | undefined;
  for (const [k] of iface.layoutIn) {
    if (k === 'points' || k === 'lines' || k === 'triangles') input = k;
    else if (k === 'lines_adjacency' || k === 'triangles_adjacency')
      throw unsupported(
        parsed,
        iface.layoutNodes.in[0],
        `layout(${k}) in`,
        'Adjacency input is not emulated; use points, lines or triangles.',
      );
    else if (k === 'invocations')
      throw unsupported(
        parsed,
        iface.layoutNodes.in[0],
        'layout(invocations = N)',
        'Geometry shader instancing is not emulated.',
      );
    else
      throw unsupported(
        parsed,
        iface.layoutNodes.in[0],
        `layout(${k}) in`,
        'The geometry input layout takes points, lines or triangles.',
      );
  }
  let output: GeometryOutput | undefined;
  for (const [k] of iface.layoutOut) {
    if (k === 'points' || k === 'line_strip' || k === 'triangle_strip') output = k;
    else if (k === 'stream')
      throw unsupported(parsed, iface.layoutNodes.out[0], 'layout(stream = N)', 'Vertex streams are not emulated.');
    else if (k !== 'max_vertices')
      throw unsupported(
        parsed,
        iface.layoutNodes.out[0],
        `layout(${k}) out`,
        'The geometry output layout takes points, line_strip or triangle_strip and max_vertices.',
      );
  }
  const maxVertices = layoutNumber(parsed, iface.layoutOut, 'max_vertices', iface.layoutNodes.out);
  if (!input)
    throw unsupported(
      parsed,
      iface.main,
      'a geometry shader without an input layout',
      'Declare layout(points | lines | triangles) in.',
    );
  if (!output || maxVertices === undefined)
    throw unsupported(
      parsed,
      iface.main,
      'a geometry shader without an output layout',
      'Declare layout(points | line_strip | triangle_strip, max_vertices = N) out.',
    );
  if (maxVertices > 256)
    throw unsupported(parsed, iface.layoutNodes.out[0], `max_vertices = ${maxVertices}`, 'Use at most 256.');
  // What the emulation cannot compile is reported before what GL would refuse to link.
  renameBuiltins(parsed, GEOMETRY_RENAMES);
  if (input !== drawn)
    throw linkError(parsed.file.name, `the geometry shader takes ${input} but the draw gives ${drawn}.`);
  const n = GEOMETRY_INPUT_VERTICES[input];
  for (const v of iface.inputs) {
    if (!v.perVertex)
      throw unsupported(parsed, v.node, `the input ${v.name} without []`, 'Geometry inputs are per-vertex arrays.');
    sizeArray(v, n);
  }
  for (const o of iface.outputs)
    if (o.perVertex || o.patch)
      throw unsupported(parsed, o.node, `the output ${o.name}`, 'Geometry outputs are one value each.');
  renameMain(iface, '_valo_user_main');

  const layout = layoutOf([
    ['_valo_flags', 'vec4'],
    ['gl_Position', 'vec4'],
    ...iface.outputs.map((o): [string, VaryingType] => [o.name, o.type]),
  ]);
  const texels = [
    'vec4(1.0, float(_valo_strip), _valo_pointSize, 0.0)',
    '_valo_position',
    ...iface.outputs.map((o) => pack(o.name, o.type)),
  ];
  let loads = `_valo_in[_valo_k].position = ${fetchCode('_valo_v', from, perChunk, '_valo_v', from.slots.get('gl_Position')!.texel)}; _valo_in[_valo_k].pointSize = 1.0; `;
  for (const v of iface.inputs)
    loads += `${v.name}[_valo_k] = ${unpack(fetchCode('_valo_v', from, perChunk, '_valo_v', match(parsed, v, from, v.name, fromFile).texel), v.type)}; `;
  const prelude =
    `${COMMON} ${PER_VERTEX_STRUCT} _valo_PerVertex _valo_in[${n}]; vec4 _valo_position; float _valo_pointSize = 1.0; int _valo_primitive; int _valo_primitiveOut; ` +
    `${samplerDecls('_valo_v', from, perChunk)}uniform highp usampler2D _valo_indices; uniform int _valo_first; void _valo_emit(); void _valo_end();`;
  const chunks = captureChunks(texels, perChunk, (outs, stores, varyings) =>
    emitStage(
      parsed,
      PROLOGUE,
      prelude,
      `${outs}\nint _valo_slot; int _valo_count = 0; int _valo_strip = 0; ` +
        `void _valo_emit() { if (_valo_count == _valo_slot) { ${stores} } _valo_count++; } ` +
        `void _valo_end() { _valo_strip++; } ` +
        `void main() { int _valo_p = gl_VertexID / ${maxVertices}; _valo_slot = gl_VertexID - _valo_p * ${maxVertices}; _valo_primitive = _valo_p; ` +
        `${varyings.map((v) => `${v} = vec4(0.0);`).join(' ')} ` +
        `for (int _valo_k = 0; _valo_k < ${n}; _valo_k++) { int _valo_v = _valo_index(_valo_indices, _valo_first + _valo_p * ${n} + _valo_k); ${loads}} ` +
        `_valo_user_main(); }`,
    ),
  );
  return {
    stage: 'geometry',
    file: parsed.file.name,
    chunks,
    layout,
    input,
    output,
    maxVertices,
    outputs: iface.outputs,
  };
}

/** The vertex shader that hands the geometry stage's assembled vertices to the fragment shader. */
export function geometryDrawSource(g: GeometryCapture, perChunk: number): AssembledSource {
  const outs = g.outputs
    .map(
      (o) =>
        `${o.interpolation ? `${o.interpolation} ` : o.type.startsWith('i') || o.type.startsWith('u') ? 'flat ' : ''}out ${o.type} ${o.name};`,
    )
    .join('\n');
  const fetch = (texel: number) => fetchCode('_valo_g', g.layout, perChunk, 'gl_VertexID', texel);
  const stores = g.outputs
    .map((o) => `  ${o.name} = ${unpack(fetch(g.layout.slots.get(o.name)!.texel), o.type)};`)
    .join('\n');
  const text = [
    ...PROLOGUE,
    `// Generated by valo for ${g.file}: draws its emitted vertices.`,
    COMMON,
    samplerDecls('_valo_g', g.layout, perChunk),
    outs,
    'void main() {',
    `  vec4 flags = ${fetch(0)};`,
    `  gl_Position = ${fetch(1)};`,
    '  gl_PointSize = flags.z;',
    stores,
    '}',
  ].join('\n');
  const lines: SourceLine[] = text.split('\n').map((t) => ({ file: '<valo>', line: 0, text: t }));
  return { text, lines };
}

/** Samplers a capture pass reads its input records from. */
export function recordSamplers(prefix: string, layout: RecordLayout, perChunk: number): string[] {
  return Array.from({ length: chunkCount(layout, perChunk) }, (_, c) => `${prefix}${c}`);
}

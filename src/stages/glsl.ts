// GLSL as a tree, for the stage emulation: preprocess a stage file, parse it with
// @shaderfrog/glsl-parser, let the rewriters change the tree, and print it back, keeping a
// table from every printed line to the user's file and line so that both our errors and
// the driver's point into the file the user wrote.
// Its index file by name: the package has no main or exports field, and Node warns (DEP0151) on the bare name.
import { generate, parse } from '@shaderfrog/glsl-parser/index.js';
import type { AstNode, Program as GlslProgram } from '@shaderfrog/glsl-parser/ast/index.js';
import { visit, type NodeVisitors, type Path } from '@shaderfrog/glsl-parser/ast/index.js';
import { preprocess, preprocessComments } from '@shaderfrog/glsl-parser/preprocessor/index.js';
import { ShaderError, type ShaderStage } from '../errors.js';
import { assembleSource, type AssembledSource, type ShaderFile, type SourceLine } from '../gl/shader-source.js';

export type { AstNode, GlslProgram, Path };
export { visit };

/** A stage file, preprocessed and parsed, with the source of each of its lines. */
export interface ParsedStage {
  file: ShaderFile;
  stage: ShaderStage;
  ast: GlslProgram;
  /** Source of each line of the preprocessed text (index 0 is line 1). */
  lines: SourceLine[];
}

export interface StageSourceOptions {
  defines?: Readonly<Record<string, string | number | boolean>>;
  includes?: Readonly<Record<string, string>>;
}

const MARKER = /^\s*#\s*line\s+(\d+)\s*$/;

/**
 * Expands includes, defines and conditionals, then parses. Each line is tagged with a
 * `#line` marker before preprocessing, so the lines that survive it still know where they
 * came from.
 */
export function parseStage(file: ShaderFile, stage: ShaderStage, options: StageSourceOptions): ParsedStage {
  const assembled = assembleSource(file, { prologue: [], defines: options.defines, includes: options.includes });
  // Comments go first (newlines kept), so no marker lands inside one; a line continued
  // with a backslash is joined to the next (which is left empty), for the same reason.
  const uncommented = preprocessComments(assembled.text).split('\n');
  for (let i = 0; i < uncommented.length; i++) {
    let j = i;
    while (uncommented[i]!.endsWith('\\') && j + 1 < uncommented.length) {
      j++;
      uncommented[i] = uncommented[i]!.slice(0, -1) + uncommented[j]!;
      uncommented[j] = '';
    }
    i = j;
  }
  const marked = uncommented.map((text, i) => `#line ${i + 1}\n${text}`).join('\n');
  let expanded: string;
  try {
    expanded = preprocess(marked, { preserve: { line: () => true, error: () => true } });
  } catch (e) {
    // The error's line counts the marked text: the marker above it names the source line.
    const markedLines = marked.split('\n');
    const at = (e as { location?: { start?: { line?: number } } }).location?.start?.line ?? 0;
    const source = markerBefore(markedLines, Math.min(at, markedLines.length));
    throw syntaxError(
      file,
      stage,
      assembled.lines,
      { message: (e as Error).message, location: { start: { line: source } } },
      'preprocessor',
    );
  }
  // #error stops the compile, as a driver's preprocessor would.
  const stop = expanded.split('\n').findIndex((l) => /^\s*#\s*error\b/.test(l));
  if (stop >= 0) {
    const before = expanded.split('\n').slice(0, stop);
    const source = markerBefore(before, before.length);
    const text = expanded.split('\n')[stop]!.trim();
    throw syntaxError(
      file,
      stage,
      assembled.lines,
      { message: text, location: { start: { line: source } } },
      'preprocessor',
    );
  }
  const lines: SourceLine[] = [];
  const text: string[] = [];
  let current = 0;
  for (const l of expanded.split('\n')) {
    const m = MARKER.exec(l);
    if (m) {
      current = Number(m[1]);
      continue;
    }
    text.push(l);
    lines.push(assembled.lines[current - 1] ?? { file: file.name, line: 0, text: l });
  }
  let ast: GlslProgram;
  try {
    ast = parse(text.join('\n'), { quiet: true, includeLocation: true, grammarSource: file.name });
  } catch (e) {
    throw syntaxError(file, stage, lines, e, 'syntax');
  }
  return { file, stage, ast, lines };
}

/** The source line the last `#line` marker before line `end` (exclusive, 0-based) names; 0 for none. */
function markerBefore(lines: readonly string[], end: number): number {
  for (let k = end - 1; k >= 0; k--) {
    const m = MARKER.exec(lines[k]!);
    if (m) return Number(m[1]);
  }
  return 0;
}

function syntaxError(file: ShaderFile, stage: ShaderStage, lines: SourceLine[], e: unknown, kind: string): ShaderError {
  const err = e as { message?: string; location?: { start?: { line?: number } } };
  const at = err.location?.start?.line ?? 0;
  // Lines valo put there (defines) are no place to send the user.
  const found = lines[at - 1];
  const src = found && found.file !== '<prologue>' ? found : undefined;
  const first = (err.message ?? String(e)).split('\n')[0]!;
  const where = src && src.line > 0 ? `${src.file}:${src.line}` : file.name;
  return new ShaderError(
    'SHADER_COMPILE',
    `${where}: ${stage} shader ${kind} error: ${first}` + (src ? `\n  ${src.line} | ${src.text}` : ''),
    {
      stage,
      file: src?.file ?? file.name,
      line: src?.line ?? 0,
      log: err.message ?? String(e),
      sourceLine: src?.text,
    },
  );
}

/** The user's file and line a node came from. */
export function sourceOf(parsed: ParsedStage, node: AstNode): SourceLine | undefined {
  const line = node.location?.start.line;
  return line ? parsed.lines[line - 1] : undefined;
}

/** A construct outside the emulated subset, reported at its line. */
export function unsupported(parsed: ParsedStage, node: AstNode | undefined, what: string, advice: string): ShaderError {
  const src = node ? sourceOf(parsed, node) : undefined;
  const where = src && src.line > 0 ? `${src.file}:${src.line}` : parsed.file.name;
  return new ShaderError(
    'STAGE_UNSUPPORTED',
    `${where}: ${what} is outside what valo's WebGL2 ${parsed.stage} stage emulation supports (see shaders/README.md). ${advice}` +
      (src ? `\n  ${src.line} | ${src.text}` : ''),
    { stage: parsed.stage, file: src?.file ?? parsed.file.name, line: src?.line ?? 0, log: '', sourceLine: src?.text },
  );
}

/**
 * Prints the rewritten tree for the driver. The prelude goes on one line before the user's
 * text and the epilogue after it, so every user line keeps its number in the table.
 * `anchored` globals are declared before line `before` of the text (both 1-based in the
 * preprocessed text) but numbered, by `#line`, as the user's line they came from, so the
 * driver's errors in them point there too.
 */
export function emitStage(
  parsed: ParsedStage,
  prologue: readonly string[],
  prelude: string,
  epilogue: string,
  anchored: { before: number; globals: readonly { text: string; line: number }[] } = { before: 1, globals: [] },
): AssembledSource {
  const body = generate(parsed.ast).split('\n');
  const tail = epilogue.split('\n');
  const head = [...prologue, prelude.replace(/\n/g, ' ')];
  const printed = [...head, ...body, ...tail];
  // The table keeps the user's own text for their lines (errors quote it), and is numbered
  // as the driver will count: anchored lines borrow their source's number, and the text
  // after them is numbered on from the prelude as if they were not there.
  const lines: SourceLine[] = [
    ...prologue.map((text) => ({ file: '<prologue>', line: 0, text })),
    { file: '<valo>', line: 0, text: head[head.length - 1]! },
    ...body.map((text, i) => parsed.lines[i] ?? { file: '<valo>', line: 0, text }),
    ...tail.map((text) => ({ file: '<valo>', line: 0, text })),
  ];
  const bodyStart = head.length + 1;
  if (anchored.globals.length) {
    const at = bodyStart + anchored.before - 1;
    const extra = anchored.globals.flatMap((a) => [`#line ${bodyStart + a.line - 1}`, a.text]);
    printed.splice(at - 1, 0, ...extra, `#line ${at}`);
  }
  return { text: printed.join('\n'), lines };
}

/** Parses a snippet of generated GLSL into nodes to splice into a user's tree. */
export function parseSnippet(source: string): AstNode[] {
  return parse(source, { quiet: true }).program;
}

/** The statements of `void f() { … }` parsed from `body`. */
export function parseStatements(body: string): AstNode[] {
  const fn = parseSnippet(`void _valo_snippet() {\n${body}\n}`)[0] as Extract<AstNode, { type: 'function' }>;
  return fn.body.statements;
}

/** One expression parsed from `source`. */
export function parseExpression(source: string): AstNode {
  // In parentheses, so `a[i];` cannot read as a declaration of an array of type a.
  const st = parseStatements(`(${source});`)[0] as Extract<AstNode, { type: 'expression_statement' }>;
  return (st.expression as Extract<AstNode, { type: 'group' }>).expression;
}

/** Visits every node of a tree (or part of one). */
export function walk(root: GlslProgram | AstNode, visitors: NodeVisitors): void {
  visit(root, visitors);
}

/** Newlines a node prints with, so a replacement can keep the lines below where they were. */
export function newlinesIn(node: AstNode): number {
  return (generate(node).match(/\n/g) ?? []).length;
}

/** A node that prints as nothing but `n` newlines. */
export function blankLines(n: number): AstNode {
  return { type: 'literal', literal: '', whitespace: '\n'.repeat(n) } as AstNode;
}

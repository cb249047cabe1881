import { ShaderError, ValoError, type ShaderStage } from '../errors.js';

/** One shader file: its name (the extension picks the stage) and its text. */
export interface ShaderFile {
  name: string;
  source: string;
  /**
   * Set by the stage emulation (src/stages/): the file's stage rewritten as a vertex
   * shader, already assembled, with its lines mapped to the user's file.
   */
  emulated?: { stage: ShaderStage; assembled: AssembledSource };
}

const STAGE_BY_EXTENSION: Record<string, ShaderStage> = {
  vert: 'vertex',
  vs: 'vertex',
  frag: 'fragment',
  fs: 'fragment',
  tesc: 'tess-control',
  tcs: 'tess-control',
  tese: 'tess-evaluation',
  tes: 'tess-evaluation',
  geom: 'geometry',
  gs: 'geometry',
};

/** The stage a file belongs to, from its extension, as in the original engine. */
export function stageFromFileName(name: string): ShaderStage {
  const ext = /\.([A-Za-z]+)$/.exec(name)?.[1]?.toLowerCase();
  const stage = ext ? STAGE_BY_EXTENSION[ext] : undefined;
  if (!stage) {
    throw new ValoError(
      'SHADER_EXTENSION',
      `${name}: cannot tell the shader stage from the file extension. ` +
        `Use .vert, .frag, .tesc/.tcs, .tese/.tes or .geom.`,
    );
  }
  return stage;
}

/** Where one line of the assembled source came from. */
export interface SourceLine {
  file: string;
  /** 1-based; 0 for lines the core injected. */
  line: number;
  text: string;
}

export interface AssembledSource {
  text: string;
  lines: SourceLine[];
}

export interface AssembleOptions {
  /** Lines put first, e.g. `#version 300 es` and precision. */
  prologue: readonly string[];
  /** `#define NAME VALUE` lines after the prologue. */
  defines?: Readonly<Record<string, string | number | boolean>>;
  /** Files that `#include "name"` may pull in. */
  includes?: Readonly<Record<string, string>>;
}

const INCLUDE = /^\s*#\s*include\s+"([^"]+)"\s*$/;
const MAX_INCLUDE_DEPTH = 16;

/**
 * Builds the text handed to the driver and a table that maps each of its lines back to a
 * file and line, so errors point into the user's file rather than into our prologue.
 */
export function assembleSource(file: ShaderFile, options: AssembleOptions): AssembledSource {
  const lines: SourceLine[] = [];
  for (const text of options.prologue) lines.push({ file: '<prologue>', line: 0, text });
  for (const [name, value] of Object.entries(options.defines ?? {})) {
    const v = typeof value === 'boolean' ? (value ? '1' : '0') : String(value);
    lines.push({ file: '<prologue>', line: 0, text: `#define ${name} ${v}` });
  }
  const stack: string[] = [];
  const append = (name: string, source: string): void => {
    if (stack.includes(name) || stack.length > MAX_INCLUDE_DEPTH) {
      throw new ValoError('SHADER_INCLUDE', `${stack.join(' -> ')} -> ${name}: circular or too deep #include.`);
    }
    stack.push(name);
    const own = source.replace(/\r\n?/g, '\n').split('\n');
    own.forEach((text, i) => {
      const m = INCLUDE.exec(text);
      if (!m) {
        lines.push({ file: name, line: i + 1, text });
        return;
      }
      const target = m[1]!;
      const included = options.includes?.[target];
      if (included === undefined) {
        throw new ShaderError('SHADER_INCLUDE', `${name}:${i + 1}: #include "${target}" not found.`, {
          stage: stageFromFileNameOrVertex(file.name),
          file: name,
          line: i + 1,
          log: '',
          sourceLine: text,
        });
      }
      append(target, included);
    });
    stack.pop();
  };
  append(file.name, file.source);
  if (/^\s*#\s*version\b/m.test(file.source)) {
    const at = lines.findIndex((l) => l.file !== '<prologue>' && /^\s*#\s*version\b/.test(l.text));
    const l = lines[at]!;
    throw new ShaderError(
      'SHADER_VERSION',
      `${l.file}:${l.line}: remove the #version line; each core adds its own prologue.`,
      { stage: stageFromFileNameOrVertex(file.name), file: l.file, line: l.line, log: '', sourceLine: l.text },
    );
  }
  return { text: lines.map((l) => l.text).join('\n'), lines };
}

function stageFromFileNameOrVertex(name: string): ShaderStage {
  try {
    return stageFromFileName(name);
  } catch {
    return 'vertex';
  }
}

export interface LogEntry {
  /** 1-based line in the assembled source; 0 when the log named none. */
  line: number;
  message: string;
}

/**
 * Reads driver logs of the common shapes: ANGLE/Mesa `ERROR: 0:12: msg`,
 * Mesa `0:12(5): error: msg`, NVIDIA `0(12) : error C0000: msg`.
 */
export function parseShaderLog(log: string): LogEntry[] {
  const entries: LogEntry[] = [];
  for (const raw of log.split('\n')) {
    const text = raw.trim();
    if (!text || text === '\0') continue;
    const m =
      /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/i.exec(text) ??
      /^\d+:(\d+)\(\d+\):\s*(?:error|warning):?\s*(.*)$/i.exec(text) ??
      /^\d+\((\d+)\)\s*:\s*(?:error|warning)\s*\w*:?\s*(.*)$/i.exec(text);
    if (m) entries.push({ line: Number(m[1]), message: m[2]!.trim() });
    else if (!/^\d+ compilation errors?/i.test(text)) entries.push({ line: 0, message: text });
  }
  return entries;
}

/** Turns a driver log into a ShaderError that names the user's file, stage and line. */
export function shaderErrorFromLog(
  code: string,
  stage: ShaderStage | 'link',
  assembled: AssembledSource | undefined,
  fallbackFile: string,
  log: string,
): ShaderError {
  const entries = parseShaderLog(log);
  const first = entries.find((e) => e.line > 0) ?? entries[0];
  const src = first && first.line > 0 && assembled ? assembled.lines[first.line - 1] : undefined;
  const file = src?.file ?? fallbackFile;
  const line = src?.line ?? 0;
  const what = stage === 'link' ? 'link error' : `${stage} shader error`;
  const where = line > 0 ? `${file}:${line}` : file;
  const message =
    `${where}: ${what}: ${first?.message ?? (log.trim() || 'no log from the driver')}` +
    (src ? `\n  ${line} | ${src.text}` : '');
  return new ShaderError(code, message, { stage, file, line, log, sourceLine: src?.text });
}

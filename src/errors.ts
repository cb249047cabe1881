/** Every error valo throws on purpose is a ValoError, so callers can catch ours apart from bugs. */
export class ValoError extends Error {
  /** Stable machine-readable code, e.g. `SHADER_COMPILE`. */
  readonly code: string;
  constructor(code: string, message: string, options?: { cause?: unknown }) {
    super(message, options);
    this.name = 'ValoError';
    this.code = code;
  }
}

/**
 * Whether `e` is a ValoError with this code, from this copy of valo or another: the package's
 * parser (dist/fbx-parser.js) holds its own classes, and a resolver or decoder from valo/node
 * throws the entry's, so `instanceof` alone misses them.
 */
export function hasCode(e: unknown, code: string): e is ValoError {
  return e instanceof Error && (e as { code?: unknown }).code === code;
}

export type ShaderStage = 'vertex' | 'fragment' | 'tess-control' | 'tess-evaluation' | 'geometry';

export interface ShaderErrorDetails {
  stage: ShaderStage | 'link';
  /** File the error is in, after mapping through the prologue and includes. */
  file: string;
  /** 1-based line in `file`; 0 when the driver gave none. */
  line: number;
  /** The driver's log, unmodified. */
  log: string;
  /** The offending line of the user's source, when known. */
  sourceLine?: string;
}

/** A shader failed to compile or link; says where, in the user's own file and line numbers. */
export class ShaderError extends ValoError implements ShaderErrorDetails {
  readonly stage: ShaderStage | 'link';
  readonly file: string;
  readonly line: number;
  readonly log: string;
  readonly sourceLine?: string;
  constructor(code: string, message: string, details: ShaderErrorDetails) {
    super(code, message);
    this.name = 'ShaderError';
    this.stage = details.stage;
    this.file = details.file;
    this.line = details.line;
    this.log = details.log;
    this.sourceLine = details.sourceLine;
  }
}

import { ValoError } from '../errors.js';

export type DiagnosticLevel = 'info' | 'warning' | 'error';

/** One finding about a loaded file. `code` is stable; `message` is for people. */
export interface Diagnostic {
  level: DiagnosticLevel;
  code: string;
  message: string;
  file: string;
  /** The mesh, material or texture it is about, when there is one. */
  subject?: string;
}

/** The bridge's report: what it found in each file, and what it did about it. */
export class Diagnostics {
  readonly entries: Diagnostic[] = [];

  add(level: DiagnosticLevel, code: string, file: string, message: string, subject?: string): void {
    this.entries.push(subject === undefined ? { level, code, message, file } : { level, code, message, file, subject });
  }
  info(code: string, file: string, message: string, subject?: string): void {
    this.add('info', code, file, message, subject);
  }
  warn(code: string, file: string, message: string, subject?: string): void {
    this.add('warning', code, file, message, subject);
  }
  error(code: string, file: string, message: string, subject?: string): void {
    this.add('error', code, file, message, subject);
  }

  byLevel(level: DiagnosticLevel): Diagnostic[] {
    return this.entries.filter((d) => d.level === level);
  }

  has(code: string): boolean {
    return this.entries.some((d) => d.code === code);
  }

  merge(other: Diagnostics): void {
    this.entries.push(...other.entries);
  }
}

/** A file that cannot be loaded. The message names the file, the cause and what to do. */
export class FBXLoadError extends ValoError {
  readonly file: string;
  readonly diagnostics: Diagnostic[];
  constructor(
    code: string,
    file: string,
    message: string,
    diagnostics: Diagnostic[] = [],
    options?: { cause?: unknown },
  ) {
    super(code, `${file}: ${message}`, options);
    this.name = 'FBXLoadError';
    this.file = file;
    this.diagnostics = diagnostics;
  }
}

// The bench's `--markdown FILE`: the figures a run prints replace the region of FILE between
// `<!-- bench:start -->` and `<!-- bench:end -->` (docs/benchmarks.md), and nothing else in it,
// so the documented table is always one the bench wrote.
import { readFileSync, writeFileSync } from 'node:fs';

export const BENCH_START = '<!-- bench:start -->';
export const BENCH_END = '<!-- bench:end -->';

/** Why `text` has no single region to rewrite, or undefined when it has one. */
export function regionProblem(text: string): string | undefined {
  const starts = text.split(BENCH_START).length - 1;
  const ends = text.split(BENCH_END).length - 1;
  if (starts !== 1 || ends !== 1)
    return `it needs exactly one ${BENCH_START} and one ${BENCH_END} (found ${starts} and ${ends})`;
  if (text.indexOf(BENCH_END) < text.indexOf(BENCH_START)) return `${BENCH_END} comes before ${BENCH_START}`;
  return undefined;
}

/** `text` with the region between the markers replaced by `content`; the markers and everything outside them stay. */
export function replaceBenchRegion(text: string, content: string): string {
  const problem = regionProblem(text);
  if (problem) throw new Error(problem);
  const start = text.indexOf(BENCH_START) + BENCH_START.length;
  const end = text.indexOf(BENCH_END);
  const newline = text.includes('\r\n') ? '\r\n' : '\n';
  const body = content.replace(/\r?\n/g, newline).replace(/^\s+|\s+$/g, '');
  return `${text.slice(0, start)}${newline}${newline}${body}${newline}${newline}${text.slice(end)}`;
}

/** Rewrites the bench region of the Markdown file at `path` in place. */
export function writeBenchRegion(path: string, content: string): void {
  writeFileSync(path, replaceBenchRegion(readFileSync(path, 'utf8'), content));
}

/** Checks before a run that `path` can take the table, so a long run does not fail at its end. */
export function checkBenchFile(path: string): string | undefined {
  let text: string;
  try {
    text = readFileSync(path, 'utf8');
  } catch (e) {
    return `cannot read ${path}: ${(e as Error).message}`;
  }
  const problem = regionProblem(text);
  return problem ? `${path}: ${problem}` : undefined;
}

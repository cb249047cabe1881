import { describe, expect, test } from 'vitest';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  BENCH_END,
  BENCH_START,
  checkBenchFile,
  regionProblem,
  replaceBenchRegion,
  writeBenchRegion,
} from '../bench/markdown.ts';

// `npm run bench -- --markdown FILE` rewrites the region between the markers and nothing else.
const TABLE =
  'valo vs three.js, 1280x720\n\n| scene | figure | valo | three.js | ratio |\n|---|---|---|---|---|\n| default scene | frameMs (1.0–2.0 \\| 3.0–4.0) | 1.5 ms | 3.5 ms | 0.43 |';

describe('the bench region of a Markdown page', () => {
  test('a temporary file: the region takes the new table, the rest stays byte for byte', () => {
    const dir = mkdtempSync(join(tmpdir(), 'valo-bench-md-'));
    try {
      const file = join(dir, 'benchmarks.md');
      const before = '# Benchmarks\n\nHow it runs.\n\n';
      const after = '\n\n## Against the targets\n\n- prose that stays\n';
      writeFileSync(file, `${before}${BENCH_START}\n\n| old | table |\n|---|---|\n| 1 | 2 |\n\n${BENCH_END}${after}`);
      expect(checkBenchFile(file)).toBeUndefined();
      writeBenchRegion(file, TABLE);
      const text = readFileSync(file, 'utf8');
      expect(text).toBe(`${before}${BENCH_START}\n\n${TABLE}\n\n${BENCH_END}${after}`);
      expect(text).not.toContain('| old | table |');
      // A second run replaces the first run's table, and does not stack up blank lines.
      writeBenchRegion(file, `\n${TABLE.replace('0.43', '0.44')}\n\n`);
      expect(readFileSync(file, 'utf8')).toBe(
        `${before}${BENCH_START}\n\n${TABLE.replace('0.43', '0.44')}\n\n${BENCH_END}${after}`,
      );
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  test('an empty region is filled; Windows line ends are kept', () => {
    expect(replaceBenchRegion(`a\n${BENCH_START}${BENCH_END}\nb\n`, 'x\ny')).toBe(
      `a\n${BENCH_START}\n\nx\ny\n\n${BENCH_END}\nb\n`,
    );
    expect(replaceBenchRegion(`a\r\n${BENCH_START}\r\nold\r\n${BENCH_END}\r\n`, 'x\ny')).toBe(
      `a\r\n${BENCH_START}\r\n\r\nx\r\ny\r\n\r\n${BENCH_END}\r\n`,
    );
  });

  test('a page without exactly one region in order is refused before a run, and left alone', () => {
    expect(regionProblem('no markers')).toMatch(/exactly one/);
    expect(regionProblem(`${BENCH_START}${BENCH_START}${BENCH_END}`)).toMatch(/exactly one/);
    expect(regionProblem(`${BENCH_END}${BENCH_START}`)).toMatch(/before/);
    expect(() => replaceBenchRegion('no markers', TABLE)).toThrow(/exactly one/);
    expect(checkBenchFile(join(tmpdir(), 'valo-no-such-file.md'))).toMatch(/cannot read/);
  });

  test('docs/benchmarks.md has the region the bench writes', () => {
    const page = fileURLToPath(new URL('../../docs/benchmarks.md', import.meta.url));
    expect(checkBenchFile(page)).toBeUndefined();
    const text = readFileSync(page, 'utf8');
    const region = text.slice(text.indexOf(BENCH_START), text.indexOf(BENCH_END));
    expect(region).toMatch(/^\| default scene \| frameMs /m);
  });
});

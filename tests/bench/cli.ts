// The command line's throughput: the same renders as one `valo render` process each (as
// before --out-dir), and as one process with one browser for them all; and the two engines
// side by side: Chromium's and headless-gl's in the command's own process (--engine gl).
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export interface CliFigure {
  renders: number;
  /** One process a render: each process's wall time, median. */
  perProcessMs: number;
  /** One session: its first render (the browser's start not included), and those after it. */
  firstMs: number;
  afterFirstMedianMs: number;
  afterFirstMaxMs: number;
  sessionStartMs: number;
  sessionTotalMs: number;
}

const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)]!;

function valo(root: string, args: string[]): void {
  // The environment's DISPLAY: run.ts starts Xvfb for the gl engine where none is set.
  const r = spawnSync(process.execPath, [join(root, 'dist/cli.js'), ...args], { cwd: root, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`valo ${args.join(' ')}: ${r.stderr}`);
}

/** `renders` copies of the default scene at 640×480, each with its texture beside it. */
export function measureCli(root: string, renders: number, engine: 'chromium' | 'gl' = 'chromium'): CliFigure {
  const with_ = (args: string[]) => [...args, '--engine', engine];
  const dir = mkdtempSync(join(tmpdir(), 'valo-bench-cli-'));
  copyFileSync(join(root, 'public/default/crate.tga'), join(dir, 'crate.tga'));
  const files = Array.from({ length: renders }, (_, i) => {
    const f = join(dir, `scene-${i + 1}.fbx`);
    copyFileSync(join(root, 'public/default/valo-default.fbx'), f);
    return f;
  });
  const perProcess = files.map((f) => {
    const t = performance.now();
    valo(root, with_(['render', f, '-o', join(dir, 'one.png'), '--size', '640x480']));
    return performance.now() - t;
  });
  valo(root, with_(['render', ...files, '--out-dir', join(dir, 'shots'), '--size', '640x480']));
  const s = JSON.parse(readFileSync(join(dir, 'shots/summary.json'), 'utf8')) as {
    renders: { ms: number }[];
    startMs: number;
    totalMs: number;
  };
  const after = s.renders.slice(1).map((r) => r.ms);
  return {
    renders,
    perProcessMs: median(perProcess),
    firstMs: s.renders[0]!.ms,
    afterFirstMedianMs: after.length ? median(after) : 0,
    afterFirstMaxMs: after.length ? Math.max(...after) : 0,
    sessionStartMs: s.startMs,
    sessionTotalMs: s.totalMs,
  };
}

export function cliTable(c: CliFigure): string {
  const ms = (n: number) => `${Math.round(n)} ms`;
  return [
    '| way | a render | ratio (to one process each) |',
    '|---|---|---|',
    `| one \`valo render -o\` process each (browser started each time) | ${ms(c.perProcessMs)} (median) | 1.00 |`,
    `| one \`valo render --out-dir\`: the first render, after the browser's ${ms(c.sessionStartMs)} start | ${ms(c.firstMs)} | ${(c.firstMs / c.perProcessMs).toFixed(2)} |`,
    `| one \`valo render --out-dir\`: each render after the first | ${ms(c.afterFirstMedianMs)} median, ${ms(c.afterFirstMaxMs)} most | ${(c.afterFirstMedianMs / c.perProcessMs).toFixed(2)} |`,
    `| one \`valo render --out-dir\`: all ${c.renders}, start included | ${ms(c.sessionTotalMs)} | ${(c.sessionTotalMs / (c.perProcessMs * c.renders)).toFixed(2)} of ${c.renders} processes |`,
    '',
    `Target: each render after the first at most 300 ms: ${c.afterFirstMaxMs <= 300 ? 'met' : 'MISSED'} (most ${ms(c.afterFirstMaxMs)}).`,
  ].join('\n');
}

/** The gl engine against Chromium: a process from start to file, and a further frame in a warm one. */
export function engineTable(chromium: CliFigure, gl: CliFigure): string {
  const ms = (n: number) => `${Math.round(n)} ms`;
  return [
    '| engine | one process, start to PNG file (median) | ratio | each further render in a warm process (median) | ratio |',
    '|---|---|---|---|---|',
    `| \`valo render\` (Chromium) | ${ms(chromium.perProcessMs)} | 1.00 | ${ms(chromium.afterFirstMedianMs)} | 1.00 |`,
    `| \`valo render --engine gl\` (headless-gl) | ${ms(gl.perProcessMs)} | ${(gl.perProcessMs / chromium.perProcessMs).toFixed(2)} | ${ms(gl.afterFirstMedianMs)} | ${(gl.afterFirstMedianMs / chromium.afterFirstMedianMs).toFixed(2)} |`,
  ].join('\n');
}

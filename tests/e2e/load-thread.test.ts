// A load in Node runs in a worker thread (src/node/load-file.ts), so its time-out and a cancel
// stop it while it parses, not at its next checkpoint (issue #32): loadFile, and through it
// convert, inspect and the gl engine. Each stopped load is compared with the same file's
// whole load in the same run, so no figure of this machine's speed is written down here.
import { beforeAll, describe, expect, test } from 'vitest';
import { execFile } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { loadFile } from '../../src/node/load-file';
import { ROOT } from './screenshot-harness.ts';
import { gridModel } from '../fuzz/bombs';

const run = promisify(execFile);
const dir = mkdtempSync(join(tmpdir(), 'valo-thread-'));
const grid = join(dir, 'grid.fbx');
/** The whole load of grid.fbx, in ms, measured here. */
let whole = 0;

async function valo(...args: string[]): Promise<{ code: number; stderr: string; ms: number }> {
  const t = performance.now();
  try {
    const r = await run(process.execPath, [join(ROOT, 'dist/cli.js'), ...args], { cwd: dir, timeout: 120_000 });
    return { code: 0, stderr: r.stderr, ms: performance.now() - t };
  } catch (e) {
    const err = e as { code: number; stderr: string };
    return { code: err.code, stderr: err.stderr, ms: performance.now() - t };
  }
}

beforeAll(async () => {
  writeFileSync(grid, gridModel());
  await loadFile(grid); // the thread's first start, out of the measurement
  const t = performance.now();
  const r = await loadFile(grid);
  whole = performance.now() - t;
  expect(r.files[0]!.triangles).toBe(2 * 600 * 600);
}, 120_000);

describe('loadFile runs in a thread that a time-out or a cancel stops', () => {
  test('a time-out stops the parse while it runs, and the next load works', async () => {
    const t = performance.now();
    const err = await loadFile(grid, { timeoutMs: whole / 10 }).catch((e: unknown) => e);
    const ms = performance.now() - t;
    expect(err).toMatchObject({ code: 'FBX_TIMEOUT' });
    expect((err as Error).message).toMatch(/^grid\.fbx: loading took longer than .* s and was stopped\..*--timeout/);
    expect(ms).toBeLessThan(whole / 2);
    expect((await loadFile(grid)).files[0]!.triangles).toBe(720_000);
  });

  test('a cancel stops it too', async () => {
    const abort = new AbortController();
    setTimeout(() => abort.abort(), whole / 10);
    const t = performance.now();
    const err = await loadFile(grid, { signal: abort.signal }).catch((e: unknown) => e);
    expect(err).toMatchObject({ code: 'ABORTED' });
    expect(performance.now() - t).toBeLessThan(whole / 2);
  });

  test('in this thread (worker: false) the same load runs to its end before the time-out is seen', async () => {
    const t = performance.now();
    const err = await loadFile(grid, { worker: false, timeoutMs: whole / 10 }).catch((e: unknown) => e);
    expect(err).toMatchObject({ code: 'FBX_TIMEOUT' });
    // What the thread is for: here the parse itself cannot be interrupted.
    expect(performance.now() - t).toBeGreaterThan(whole / 2);
  });

  test('a path that is no regular file is a typed error naming it', async () => {
    mkdirSync(join(dir, 'folder.fbx'));
    await expect(loadFile(join(dir, 'folder.fbx'))).rejects.toMatchObject({ code: 'FBX_READ', file: 'folder.fbx' });
    await expect(loadFile(join(dir, 'missing.fbx'))).rejects.toMatchObject({ code: 'FBX_READ', file: 'missing.fbx' });
  });
});

describe('--timeout on the command line stops convert, inspect and the gl engine', () => {
  const seconds = () => String(Math.max(0.05, whole / 10 / 1000));
  const timedOut = /^valo: grid\.fbx: loading took longer than .* s and was stopped/m;

  test('inspect', async () => {
    const r = await valo('inspect', 'grid.fbx', '--timeout', seconds());
    expect(r.code, r.stderr).toBe(1);
    expect(r.stderr).toMatch(timedOut);
  });

  test('convert, which writes nothing', async () => {
    const r = await valo('convert', 'grid.fbx', '-o', 'grid.valo', '--timeout', seconds());
    expect(r.code, r.stderr).toBe(1);
    expect(r.stderr).toMatch(timedOut);
    expect(existsSync(join(dir, 'grid.valo'))).toBe(false);
  });

  test('render --engine gl', async () => {
    const r = await valo('render', 'grid.fbx', '-o', 'grid.png', '--engine', 'gl', '--timeout', seconds());
    expect(r.code, r.stderr).toBe(1);
    expect(r.stderr).toMatch(/grid\.fbx: loading took longer than .* s and was stopped/);
  });

  test('--timeout takes seconds above 0', async () => {
    const r = await valo('inspect', 'grid.fbx', '--timeout', '0');
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/--timeout is the seconds a load may take/);
  });
});

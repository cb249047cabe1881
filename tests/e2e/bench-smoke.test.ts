import { expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './screenshot-harness.ts';

// The benchmark's figures are its own output (npm run bench); here it only runs one frame
// of each side so that it cannot rot.
test('the benchmark runs a one-frame smoke pass and reports every figure', () => {
  const out = join(mkdtempSync(join(tmpdir(), 'valo-bench-')), 'bench.json');
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'tests/bench/run.ts', '--smoke', '--json', out], {
    cwd: ROOT,
    encoding: 'utf8',
    timeout: 280_000,
  });
  expect(r.status, r.stderr).toBe(0);
  expect(r.stdout).toMatch(/\| default scene \| frameMs/);
  expect(r.stdout).toMatch(/\| default scene \| frameMs, 4× MSAA and shadows/);
  const report = JSON.parse(readFileSync(out, 'utf8'));
  expect(report.scenes.map((s: { name: string }) => s.name)).toEqual(['default scene', 'stress (default scene x4)']);
  for (const s of report.scenes) {
    for (const side of [s.figures, s.three]) {
      for (const k of ['frameMs', 'orbitMs', 'loadMs', 'gpuBytes', 'drawCalls', 'longestTaskMs'])
        expect(side[k], k).toBeGreaterThanOrEqual(0);
    }
    expect(s.figures.floorMs).toBeGreaterThan(0);
    // The picture: antialiased and shadowed, both libraries.
    expect(s.figures.pictureMs).toBeGreaterThan(0);
    expect(s.three.pictureMs).toBeGreaterThan(0);
    // The crate's 64×64 map as BC1: 21,845 bytes as RGBA8 with mips, 2,744 compressed.
    expect(s.figures.gpuBytes - s.figures.gpuBytesCompressed).toBe(21845 - 2744);
    // valo draws each material once per mesh; three.js draws each group.
    expect(s.figures.drawCalls).toBeLessThanOrEqual(s.three.drawCalls);
  }
  // Emulated tessellation throughput, both web paths beside the desktop twin's hardware path.
  expect(r.stdout).toMatch(/tessellation throughput: 16 triangle patches at level 2/);
  const t = report.tessellation;
  for (const path of [t.cpu, t.transformFeedback, t.hardware]) {
    expect(path.trianglesPerFrame).toBe(16 * 6);
    expect(path.trianglesPerSecond).toBeGreaterThan(0);
  }
  // Bundle sizes are not timings: the budgets hold on every machine (docs/benchmarks.md).
  const size = Object.fromEntries(report.bundles.map((b: { app: string }) => [b.app, b]));
  expect(Object.keys(size)).toEqual(['valo-box', 'three-box', 'valo-fbx', 'three-fbx']);
  expect(size['valo-box'].gzip).toBeLessThanOrEqual(40 * 1024);
  expect(size['valo-box'].fbxLoaderCopies).toBe(0);
  expect(size['valo-fbx'].gzip).toBeLessThanOrEqual(200 * 1024);
  expect(size['valo-fbx'].fbxLoaderCopies).toBe(1);
  // The command line's renders, one process each and one session for all.
  expect(r.stdout).toMatch(/command line: 2 renders of the default scene/);
  expect(report.cli.renders).toBe(2);
  expect(report.cli.afterFirstMedianMs).toBeGreaterThan(0);
  // The gl engine beside Chromium: a process from start to file, and a warm render.
  expect(r.stdout).toMatch(/\| `valo render --engine gl` \(headless-gl\) \| \d+ ms/);
  expect(report.engines.gl.perProcessMs).toBeGreaterThan(0);
  expect(report.engines.gl.afterFirstMedianMs).toBeGreaterThan(0);
}, 300_000);

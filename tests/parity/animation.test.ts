// Animation parity: the C++ twin poses a clip as the TS core does. Both read the same .valo
// (version 2: skins, rigs and clips, written by the TS bridge), pose it at a time from a
// clip's start and deform the skin on the CPU; valo-native-render on llvmpipe must match the
// TS core in Chromium within 1 per channel on at least 99.5% of pixels, with every pixel
// off by more lying on a triangle edge, at two times of two skinned corpus files (and of
// valo's own animated scene, which needs no corpus). The twin's web build, posed by the
// page's player, must draw the TS core's pixels in the same Chromium, as parity.test.ts asks.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { PNG } from 'pngjs';
import { convertFile } from '../../src/cli/convert';
import { writeValo } from '../../src/format/valo-file';
import { animatedScene } from '../fuzz/animated-scene';
import { CORPUS, Harness, ROOT } from '../e2e/screenshot-harness';
import { NATIVE_RENDER, buildNative, run } from '../native-build';
import { NATIVE_WITHIN1, WASM_IDENTICAL, compareImages, fixedCamera, percent, type Parity } from './compare';

const WIDTH = 320;
const HEIGHT = 240;
/** Skinned characters with a clip each: a Mixamo dance and a Mixamo walk, each at two times. */
const FILES = [
  { file: 'threejs-via-cx20/Samba Dancing.fbx', clip: 'mixamo.com', times: [1.0, 2.5] },
  { file: 'threejs-via-cx20/mixamo.fbx', clip: 'mixamo.com', times: [0.5, 1.3] },
];

const work = mkdtempSync(join(tmpdir(), 'valo-animation-parity-'));
const failures = join(ROOT, 'tests/__failures__/animation-parity');
const h = new Harness();
const rows: { scene: string; core: 'native' | 'wasm'; p: Parity }[] = [];
const cases: { name: string; valo: string; camera: string; clip: string; times: number[] }[] = [];

beforeAll(async () => {
  buildNative();
  const wasm = run('bash', ['scripts/build-wasm.sh']);
  if (wasm.status !== 0) throw new Error(`npm run build:wasm failed:\n${wasm.stderr}${wasm.stdout}`);
  // valo's own skinned, blend-shaped scene: rigs of every inherit type, every kind of key.
  const own = join(work, 'animated.valo');
  writeFileSync(own, new Uint8Array(writeValo(animatedScene(), { source: 'animated.fbx' })));
  cases.push({
    name: 'animated scene (tests/fuzz)',
    valo: own,
    camera: fixedCamera(own, WIDTH, HEIGHT, 40),
    clip: 'wave',
    times: [0.7, 1.6],
  });
  for (const f of existsSync(CORPUS) ? FILES : []) {
    const valo = join(work, `${cases.length}.valo`);
    await convertFile(join(CORPUS, f.file), valo);
    cases.push({ name: f.file, valo, camera: fixedCamera(valo, WIDTH, HEIGHT, 40), clip: f.clip, times: f.times });
  }
  await h.start({ '/__parity/': work });
}, 300_000);

afterAll(async () => {
  await h.stop();
  if (!rows.length) return;
  process.stdout.write(
    [
      '',
      `animation parity against the TS core in Chromium, ${WIDTH}x${HEIGHT}`,
      `${'scene'.padEnd(52)} ${'core'.padEnd(7)} identical  within 1  max  off-edge`,
      ...rows.map(
        (r) =>
          `${r.scene.padEnd(52)} ${r.core.padEnd(7)} ${percent(r.p.identical, r.p.pixels)} ${percent(r.p.within1, r.p.pixels)} ${String(r.p.maxDiff).padStart(4)} ${String(r.p.offEdge).padStart(9)}`,
      ),
      '',
    ].join('\n') + '\n',
  );
});

/** The page's render of a case at a time, drawn by the TS core or the web build of the twin. */
async function shoot(c: (typeof cases)[number], time: number, core: 'ts' | 'wasm'): Promise<Buffer> {
  const q = `model=${encodeURIComponent(`/__parity/${basename(c.valo)}`)}&clip=${encodeURIComponent(c.clip)}&time=${time}&camera=${c.camera}&size=${WIDTH}x${HEIGHT}&grid=0&ui=0&shadows=0${core === 'wasm' ? '&core=wasm' : ''}`;
  const page = await h.open(q, WIDTH, HEIGHT);
  try {
    const state = await page.evaluate(() => [
      document.body.dataset.state,
      document.body.dataset.core,
      document.getElementById('error-message')?.textContent,
    ]);
    expect(state.slice(0, 2), `${c.name} (${core}): ${state[2]}`).toEqual(['ready', core]);
    return await Harness.capture(page);
  } finally {
    await page.close();
  }
}

describe('the C++ twin poses clips as the TS core does', () => {
  test("valo's animated scene and two skinned corpus files, at two times each: native within 1 on 99.5% of pixels, wasm 99.9% identical, and the pose moves", async () => {
    if (existsSync(CORPUS)) expect(cases.length).toBe(1 + FILES.length);
    const problems: string[] = [];
    for (const [i, c] of cases.entries()) {
      const shots: PNG[] = [];
      for (const time of c.times) {
        const reference = await shoot(c, time, 'ts');
        const out = join(work, `${i}-${time}-native.png`);
        const ids = join(work, `${i}-${time}-ids.png`);
        const r = run(
          NATIVE_RENDER,
          [
            c.valo,
            '-o',
            out,
            '--size',
            `${WIDTH}x${HEIGHT}`,
            '--camera',
            c.camera,
            '--clip',
            c.clip,
            '--time',
            String(time),
            '--triangle-ids',
            ids,
          ],
          120_000,
        );
        expect(r.status, `${c.name}: valo-native-render failed: ${r.stderr}`).toBe(0);
        const ref = PNG.sync.read(reference);
        shots.push(ref);
        const p = compareImages(ref, PNG.sync.read(readFileSync(out)), PNG.sync.read(readFileSync(ids)));
        const scene = `${c.name} at ${time} s`;
        rows.push({ scene, core: 'native', p });
        // The web build in the same Chromium, posed by the page's player (valo_pose).
        const wasm = await shoot(c, time, 'wasm');
        const w = compareImages(ref, PNG.sync.read(wasm));
        rows.push({ scene, core: 'wasm', p: w });
        if (w.identical / w.pixels < WASM_IDENTICAL || w.maxDiff > 1) {
          problems.push(
            `${scene}, wasm: ${((w.identical / w.pixels) * 100).toFixed(3)}% identical, largest difference ${w.maxDiff}`,
          );
          mkdirSync(failures, { recursive: true });
          writeFileSync(join(failures, `${scene.replace(/[^\w.-]+/g, '_')}.wasm.png`), wasm);
        }
        if (p.within1 / p.pixels < NATIVE_WITHIN1 || p.offEdge) {
          problems.push(
            `${scene}: ${((p.within1 / p.pixels) * 100).toFixed(3)}% within 1, ${p.offEdge} pixel(s) off an edge by up to ${p.offEdgeMax}`,
          );
          mkdirSync(failures, { recursive: true });
          const base = join(failures, scene.replace(/[^\w.-]+/g, '_'));
          writeFileSync(`${base}.reference.png`, reference);
          writeFileSync(`${base}.native.png`, readFileSync(out));
        }
      }
      // The two times are different poses: the clip really moves the character.
      const moved = compareImages(shots[0]!, shots[1]!);
      expect(moved.identical / moved.pixels, `${c.name}: the two times give the same picture`).toBeLessThan(0.99);
    }
    expect(problems, `images in ${failures}`).toEqual([]);
  }, 600_000);
});

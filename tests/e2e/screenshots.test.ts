// valo's own screenshot suite, written with valo/testing as a user's would be: one browser
// for the file, each render compared with its PNG golden. VALO_UPDATE_GOLDENS=1 rewrites them.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { GoldenMismatchError, createScreenshotter, expectToMatchGolden, type Screenshotter } from 'valo/testing';
import { writeValo } from '../../src/format/valo-file.ts';
import { animatedScene } from '../fuzz/animated-scene.ts';
import { CORPUS, ROOT } from './screenshot-harness.ts';
import { CAMERA, CORPUS_SCREENSHOTS, MODES, SAMBA_CAMERA, goldenName } from './golden-cases.ts';

/** pixelmatch's per-pixel colour threshold, and the share of pixels allowed to differ beyond it. */
const THRESHOLD = 0.01;
const maxDiff = (w: number, h: number) => ({ threshold: THRESHOLD, maxDiffPixels: Math.floor(w * h * 0.0001) });
const DEFAULT = join(ROOT, 'public/default/valo-default.fbx');

let shots: Screenshotter;
beforeAll(async () => {
  shots = await createScreenshotter({ size: [480, 360] });
}, 60_000);
afterAll(() => shots?.close());

describe('screenshots of the default scene', () => {
  for (const mode of MODES) {
    test(mode, async () => {
      const png = await shots.render(DEFAULT, { mode, camera: CAMERA });
      await expectToMatchGolden(png, join(ROOT, `tests/goldens/default/${mode}.png`), maxDiff(480, 360));
    }, 120_000);
  }

  test('the comparison fails when the picture is 3% brighter, and writes the actual and the diff', async () => {
    if (process.env.VALO_UPDATE_GOLDENS === '1') return;
    const png = await shots.render(DEFAULT, { mode: 'phong', camera: CAMERA });
    // The golden with the lit surfaces 3% brighter, as a 3% nudge of the diffuse term draws them.
    const golden = PNG.sync.read(readFileSync(join(ROOT, 'tests/goldens/default/phong.png')));
    const bg = Array.from(golden.data.subarray(0, 3));
    for (let i = 0; i < golden.data.length; i += 4) {
      if (golden.data[i] === bg[0] && golden.data[i + 1] === bg[1] && golden.data[i + 2] === bg[2]) continue;
      for (let c = 0; c < 3; c++) golden.data[i + c] = Math.min(255, Math.round(golden.data[i + c]! * 1.03));
    }
    const nudged = join(mkdtempSync(join(tmpdir(), 'valo-nudge-')), 'phong.png');
    writeFileSync(nudged, PNG.sync.write(golden));
    const e = await expectToMatchGolden(png, nudged, maxDiff(480, 360)).catch((x: unknown) => x);
    expect(e).toBeInstanceOf(GoldenMismatchError);
    const m = e as GoldenMismatchError;
    expect(m.comparison.differing).toBeGreaterThan(20);
    expect(m.message).toContain(m.actual);
    expect(existsSync(m.actual) && existsSync(m.diff!)).toBe(true);
  }, 120_000);
});

describe.skipIf(!existsSync(CORPUS))('screenshots of corpus files', () => {
  for (const file of CORPUS_SCREENSHOTS) {
    test(file, async () => {
      const png = await shots.render(join(CORPUS, file), { size: [320, 240] });
      await expectToMatchGolden(png, join(ROOT, `tests/goldens/corpus/${goldenName(file)}`), maxDiff(320, 240));
    }, 120_000);
  }
});

describe.skipIf(!existsSync(CORPUS))('screenshots of animation', () => {
  const SAMBA = join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx');
  const camera = SAMBA_CAMERA;
  const at = (time: number) => shots.render(SAMBA, { size: [320, 240], camera, clip: 'mixamo.com', time });
  const pixels = (png: Buffer) => PNG.sync.read(png).data;

  test('Samba Dancing posed by the player at two times: each its golden, the two poses apart, the first again exactly', async () => {
    const first = await at(1);
    const second = await at(2.5);
    await expectToMatchGolden(first, join(ROOT, 'tests/goldens/animation/samba-1.0s.png'), maxDiff(320, 240));
    await expectToMatchGolden(second, join(ROOT, 'tests/goldens/animation/samba-2.5s.png'), maxDiff(320, 240));
    const [a, b] = [pixels(first), pixels(second)];
    let differing = 0;
    for (let i = 0; i < a.length; i += 4)
      if (Math.abs(a[i]! - b[i]!) + Math.abs(a[i + 1]! - b[i + 1]!) + Math.abs(a[i + 2]! - b[i + 2]!) > 24) differing++;
    // The dancer moves: well over a few hundred pixels change between the two poses.
    expect(differing).toBeGreaterThan(1500);
    // Reached from another pose, 1 s gives the same frame to the byte.
    expect(Buffer.compare(await at(1), first)).toBe(0);
  }, 180_000);

  test('the vertex shader skins to the same pixels as the CPU reference path', async () => {
    for (const time of [1, 2.5]) {
      const gpu = PNG.sync.read(
        await shots.render(SAMBA, { size: [320, 240], camera, clip: 'mixamo.com', time, skinning: 'gpu' }),
      );
      const cpu = PNG.sync.read(
        await shots.render(SAMBA, { size: [320, 240], camera, clip: 'mixamo.com', time, skinning: 'cpu' }),
      );
      let within = 0;
      for (let i = 0; i < gpu.data.length; i += 4) {
        let d = 0;
        for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(gpu.data[i + c]! - cpu.data[i + c]!));
        if (d <= 1) within++;
      }
      // Float rounding of the blended matrices moves an edge pixel here and there, no more.
      expect(within / (gpu.width * gpu.height), `at ${time} s`).toBeGreaterThan(0.999);
    }
  }, 180_000);

  test('the vertex shader applies blend shapes, their normals too, to the same pixels as the CPU path', async () => {
    // valo's own skinned, blend-shaped strip, and a Blender file whose shape weights are animated.
    const own = join(mkdtempSync(join(tmpdir(), 'valo-morph-')), 'animated.valo');
    writeFileSync(own, new Uint8Array(writeValo(animatedScene())));
    const cases = [
      { file: own, clip: 'wave', times: [0.9, 1.5] },
      { file: join(CORPUS, 'ufbx/blender440_shape_weight_anim_7400_binary.fbx'), clip: undefined, times: [0.5, 1] },
    ];
    for (const c of cases)
      for (const time of c.times) {
        const o = { size: [320, 240] as [number, number], ...(c.clip ? { clip: c.clip } : {}), time };
        const gpu = PNG.sync.read(await shots.render(c.file, { ...o, skinning: 'gpu' }));
        const cpu = PNG.sync.read(await shots.render(c.file, { ...o, skinning: 'cpu' }));
        const still = PNG.sync.read(await shots.render(c.file, { ...o, time: 0, skinning: 'gpu' }));
        let within = 0,
          moved = 0;
        for (let i = 0; i < gpu.data.length; i += 4) {
          let d = 0,
            m = 0;
          for (let k = 0; k < 3; k++) {
            d = Math.max(d, Math.abs(gpu.data[i + k]! - cpu.data[i + k]!));
            m = Math.max(m, Math.abs(gpu.data[i + k]! - still.data[i + k]!));
          }
          if (d <= 1) within++;
          if (m > 8) moved++;
        }
        const what = `${c.file} at ${time} s`;
        expect(within / (gpu.width * gpu.height), what).toBeGreaterThan(0.999);
        // The shapes really moved on the GPU path: the picture is not the one at the start.
        expect(moved, what).toBeGreaterThan(200);
      }
  }, 240_000);

  test('the vertex shader blends dual-quaternion skins to the same pixels as the CPU path', async () => {
    // Maya's dual-quaternion skins, bent in the pose the files store, with and without scale.
    for (const f of ['maya_dual_quaternion_7500_ascii.fbx', 'maya_dual_quaternion_scale_7500_ascii.fbx']) {
      const file = join(CORPUS, 'ufbx', f);
      const gpu = PNG.sync.read(await shots.render(file, { size: [320, 240], skinning: 'gpu' }));
      const cpu = PNG.sync.read(await shots.render(file, { size: [320, 240], skinning: 'cpu' }));
      let within = 0;
      for (let i = 0; i < gpu.data.length; i += 4) {
        let d = 0;
        for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(gpu.data[i + k]! - cpu.data[i + k]!));
        if (d <= 1) within++;
      }
      expect(within / (gpu.width * gpu.height), f).toBeGreaterThan(0.999);
    }
  }, 120_000);

  test('a clip the file lacks is refused with the clips it has', async () => {
    const e = await shots.render(SAMBA, { size: [160, 120], clip: 'Walk', time: 0 }).catch((x: unknown) => x as Error);
    expect(String((e as Error).message)).toMatch(/no clip named "Walk".*"mixamo\.com"/);
  }, 120_000);
});

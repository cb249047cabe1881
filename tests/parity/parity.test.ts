// The parity suite: the TS core in Chromium is the reference. The C++ twin draws the same
// .valo scenes, written by the TS bridge, at the same camera, size and mode, two ways:
// - its web build (?core=wasm) in the same Chromium: at least 99.9% of pixels identical and
//   none off by more than 1;
// - valo-native-render on llvmpipe: within 1 per channel on at least 99.5% of the pixels,
//   and every other pixel on a triangle edge, judged from the twin's coverage pass.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { PNG } from 'pngjs';
import { convertFile } from '../../src/cli/convert';
import { CORPUS, Harness, ROOT } from '../e2e/screenshot-harness';
import { NATIVE_RENDER, buildNative, run } from '../native-build';
import {
  NATIVE_WITHIN1,
  WASM_IDENTICAL,
  compareImages,
  edgeMask,
  fixedCamera,
  percent,
  shadowEdgeMask,
  type Parity,
} from './compare';

const WIDTH = 320;
const HEIGHT = 240;
const FOV = 40;
const MODES = ['three', 'gouraud'] as const;

/** Textures, many materials, vertex colours, mirroring, transparency, Z-up, big meshes. */
export const PARITY_CORPUS = [
  'threejs-via-cx20/Head_69.fbx',
  'threejs-via-cx20/monkey_embedded_texture.fbx',
  'assimp/models-nonbsd/FBX/2013_BINARY/duck.fbx',
  'assimp/models-nonbsd/FBX/2013_BINARY/kwxport_test_vcolors.fbx',
  'assimp/models/FBX/cubes_with_mirroring_and_pivot.fbx',
  'assimp/models/FBX/spider.fbx',
  'magnum-plugins/UfbxImporter/Test/instanced-material.fbx',
  'magnum-plugins/UfbxImporter/Test/texture-wrap-modes.fbx',
  'ufbx/maya_color_sets_7500_binary.fbx',
  'ufbx/blender_340_z_up_7400_binary.fbx',
  'misc-lukediamond-TranslucentTest/shape.fbx',
];

interface SceneCase {
  name: string;
  valo: string;
  camera: string;
}

const work = mkdtempSync(join(tmpdir(), 'valo-parity-'));
const failures = join(ROOT, 'tests/__failures__/parity');
const h = new Harness();
const rows: { scene: string; mode: string; core: string; p: Parity }[] = [];

const cameraFor = (valo: string) => fixedCamera(valo, WIDTH, HEIGHT, FOV);

const cases: SceneCase[] = [];

beforeAll(async () => {
  buildNative();
  const wasm = run('bash', ['scripts/build-wasm.sh']);
  if (wasm.status !== 0) throw new Error(`npm run build:wasm failed:\n${wasm.stderr}${wasm.stdout}`);
  const sources = [
    join(ROOT, 'public/default/valo-default.fbx'),
    ...(existsSync(CORPUS) ? PARITY_CORPUS.map((f) => join(CORPUS, f)) : []),
  ];
  for (const src of sources) {
    const name = src.startsWith(CORPUS) ? src.slice(CORPUS.length + 1) : 'default scene';
    const valo = join(work, `${cases.length}.valo`);
    await convertFile(src, valo);
    cases.push({ name, valo, camera: cameraFor(valo) });
  }
  await h.start({ '/__parity/': work });
}, 300_000);

afterAll(async () => {
  await h.stop();
  if (!rows.length) return;
  const lines = [
    '',
    'parity against the TS core in Chromium (reference), ' + `${WIDTH}x${HEIGHT}`,
    `${'scene'.padEnd(58)} ${'mode'.padEnd(8)} ${'core'.padEnd(7)} identical  within 1  max  off-edge`,
    ...rows.map(
      (r) =>
        `${r.scene.slice(0, 58).padEnd(58)} ${r.mode.padEnd(8)} ${r.core.padEnd(7)} ${percent(r.p.identical, r.p.pixels)} ${percent(r.p.within1, r.p.pixels)} ${String(r.p.maxDiff).padStart(4)} ${String(r.p.offEdge).padStart(9)}`,
    ),
    rows.some((r) => r.p.offEdge)
      ? 'native: some pixels off by more than 1 lie away from triangle edges (see off-edge)'
      : 'native: every pixel off by more than 1 lies on a triangle edge',
    '',
  ];
  process.stdout.write(lines.join('\n') + '\n');
});

async function renderInPage(
  c: SceneCase,
  mode: string,
  core: 'ts' | 'wasm',
  extra = '',
  shadows = false,
): Promise<Buffer> {
  const q = `model=${encodeURIComponent(`/__parity/${basename(c.valo)}`)}&mode=${mode}&camera=${c.camera}&size=${WIDTH}x${HEIGHT}&grid=0&ui=0&shadows=${shadows ? 1 : 0}${core === 'wasm' ? '&core=wasm' : ''}${extra}`;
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

const references = new Map<string, Buffer>();

describe('parity of the C++ twin with the TS core', () => {
  test('the suite covers the default scene and at least 10 corpus scenes (when ../shared/corpus is there)', () => {
    expect(cases[0]!.name).toBe('default scene');
    if (existsSync(CORPUS)) expect(cases.length).toBeGreaterThanOrEqual(11);
  });

  for (const mode of MODES) {
    test(`${mode}: native on llvmpipe matches within 1 on 99.5% of pixels, and off by more only on triangle edges`, async () => {
      const problems: string[] = [];
      for (const [i, c] of cases.entries()) {
        const reference = await renderInPage(c, mode, 'ts');
        references.set(`${i}/${mode}`, reference);
        const out = join(work, `${i}-${mode}-native.png`);
        const ids = join(work, `${i}-${mode}-ids.png`);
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
            '--mode',
            mode,
            '--triangle-ids',
            ids,
          ],
          120_000,
        );
        expect(r.status, `${c.name}: valo-native-render failed: ${r.stderr}`).toBe(0);
        const p = compareImages(
          PNG.sync.read(reference),
          PNG.sync.read(readFileSync(out)),
          PNG.sync.read(readFileSync(ids)),
        );
        rows.push({ scene: c.name, mode, core: 'native', p });
        const ok = p.within1 / p.pixels >= NATIVE_WITHIN1 && p.offEdge === 0;
        if (!ok) {
          mkdirSync(failures, { recursive: true });
          const base = join(failures, `${c.name.replace(/[^\w.-]+/g, '_')}-${mode}`);
          writeFileSync(`${base}.reference.png`, reference);
          writeFileSync(`${base}.native.png`, readFileSync(out));
        }
        if (p.within1 / p.pixels < NATIVE_WITHIN1)
          problems.push(`${c.name}: ${((p.within1 / p.pixels) * 100).toFixed(3)}% of pixels within 1`);
        if (p.offEdge) {
          problems.push(
            `${c.name}: ${p.offEdge} pixel(s) away from triangle edges are off by up to ${p.offEdgeMax}, first at ${JSON.stringify(p.offEdgeAt)}`,
          );
        }
      }
      expect(problems, `images in ${failures}`).toEqual([]);
    }, 600_000);
  }

  for (const mode of MODES) {
    test(`${mode}: the wasm build in the same Chromium has 99.9% of pixels identical and none off by more than 1`, async () => {
      const problems: string[] = [];
      for (const [i, c] of cases.entries()) {
        const reference = references.get(`${i}/${mode}`) ?? (await renderInPage(c, mode, 'ts'));
        const wasm = await renderInPage(c, mode, 'wasm');
        const p = compareImages(PNG.sync.read(reference), PNG.sync.read(wasm));
        rows.push({ scene: c.name, mode, core: 'wasm', p });
        if (p.identical / p.pixels < WASM_IDENTICAL || p.maxDiff > 1) {
          problems.push(
            `${c.name}: ${((p.identical / p.pixels) * 100).toFixed(3)}% identical, largest difference ${p.maxDiff}`,
          );
          mkdirSync(failures, { recursive: true });
          const base = join(failures, `${c.name.replace(/[^\w.-]+/g, '_')}-${mode}`);
          writeFileSync(`${base}.reference.png`, reference);
          writeFileSync(`${base}.wasm.png`, wasm);
        }
      }
      expect(problems, `images in ${failures}`).toEqual([]);
    }, 600_000);
  }

  /** The scenes drawn shadowed too: the default scene, and two corpus files whose shadows fall on the catcher. */
  const SHADOWED = ['default scene', 'assimp/models-nonbsd/FBX/2013_BINARY/duck.fbx', 'assimp/models/FBX/spider.fbx'];

  test("shadows: the key light's shadows on the model and the ground, in both builds of the twin", async () => {
    const problems: string[] = [];
    for (const [i, c] of cases.entries()) {
      if (!SHADOWED.includes(c.name)) continue;
      const lit = PNG.sync.read(references.get(`${i}/three`) ?? (await renderInPage(c, 'three', 'ts')));
      const shadowed = PNG.sync.read(await renderInPage(c, 'three', 'ts', '', true));
      // The shadows are there (the default scene's are small at this size: about 240 pixels).
      const drawn = compareImages(lit, shadowed);
      expect(drawn.pixels - drawn.within1, c.name).toBeGreaterThan(WIDTH * HEIGHT * 0.002);
      const out = join(work, `${i}-shadows-native.png`);
      const ids = join(work, `${i}-shadows-ids.png`);
      const args = [c.valo, '-o', out, '--size', `${WIDTH}x${HEIGHT}`, '--camera', c.camera, '--shadows'];
      const r = run(NATIVE_RENDER, [...args, '--triangle-ids', ids], 120_000);
      expect(r.status, r.stderr).toBe(0);
      // Off by more than 1 only on a triangle's edge or a shadow's.
      const triangles = edgeMask(PNG.sync.read(readFileSync(ids)));
      const shadowEdges = shadowEdgeMask(lit, shadowed);
      const edges = triangles.map((t, k) => t | shadowEdges[k]!);
      const native = compareImages(shadowed, PNG.sync.read(readFileSync(out)), edges);
      rows.push({ scene: `${c.name}, shadows`, mode: 'three', core: 'native', p: native });
      const wasm = compareImages(shadowed, PNG.sync.read(await renderInPage(c, 'three', 'wasm', '', true)));
      rows.push({ scene: `${c.name}, shadows`, mode: 'three', core: 'wasm', p: wasm });
      if (native.within1 / native.pixels < NATIVE_WITHIN1 || native.offEdge)
        problems.push(
          `${c.name}: native ${percent(native.within1, native.pixels)} within 1, ${native.offEdge} off the edges, first at ${JSON.stringify(native.offEdgeAt)}`,
        );
      if (wasm.identical / wasm.pixels < WASM_IDENTICAL || wasm.maxDiff > 1)
        problems.push(
          `${c.name}: wasm ${percent(wasm.identical, wasm.pixels)} identical, largest difference ${wasm.maxDiff}`,
        );
    }
    expect(problems).toEqual([]);
  }, 300_000);

  test('compressed colour maps (S3TC): the three cores encode and draw them alike', async () => {
    const c = cases[0]!; // the default scene: the crate's 64×64 map
    const reference = await renderInPage(c, 'phong', 'ts', '&compressTextures=1');
    const plain = references.get('0/phong') ?? (await renderInPage(c, 'phong', 'ts'));
    // The crates change, and nothing else.
    const change = compareImages(PNG.sync.read(plain), PNG.sync.read(reference));
    expect(change.identical).toBeLessThan(change.pixels);
    expect(change.identical / change.pixels).toBeGreaterThan(0.9);
    const out = join(work, 'compressed-native.png');
    const ids = join(work, 'compressed-ids.png');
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
        '--mode',
        'phong',
        '--compress-textures',
        '--triangle-ids',
        ids,
      ],
      120_000,
    );
    expect(r.status, r.stderr).toBe(0);
    const native = compareImages(
      PNG.sync.read(reference),
      PNG.sync.read(readFileSync(out)),
      PNG.sync.read(readFileSync(ids)),
    );
    rows.push({ scene: 'default scene, compressTextures', mode: 'phong', core: 'native', p: native });
    expect(native.within1 / native.pixels).toBeGreaterThanOrEqual(NATIVE_WITHIN1);
    expect(native.offEdge).toBe(0);
    const wasm = compareImages(
      PNG.sync.read(reference),
      PNG.sync.read(await renderInPage(c, 'phong', 'wasm', '&compressTextures=1')),
    );
    rows.push({ scene: 'default scene, compressTextures', mode: 'phong', core: 'wasm', p: wasm });
    expect(wasm.identical / wasm.pixels).toBeGreaterThanOrEqual(WASM_IDENTICAL);
    expect(wasm.maxDiff).toBeLessThanOrEqual(1);
  }, 180_000);

  test('the wasm core follows the page: file lights off and a brighter ambient change both cores alike', async () => {
    const c = cases[0]!;
    const shot = async (core: 'ts' | 'wasm', change: boolean) => {
      const q = `model=${encodeURIComponent(`/__parity/${basename(c.valo)}`)}&camera=${c.camera}&size=${WIDTH}x${HEIGHT}&grid=0&ui=0&shadows=0${core === 'wasm' ? '&core=wasm' : ''}`;
      const page = await h.open(q, WIDTH, HEIGHT);
      if (change) {
        await page.evaluate(() => {
          const box = document.getElementById('file-lights') as HTMLInputElement;
          box.checked = false;
          box.dispatchEvent(new Event('change'));
          const ambient = document.getElementById('ambient') as HTMLInputElement;
          ambient.value = '0.4';
          ambient.dispatchEvent(new Event('input'));
        });
      }
      const png = PNG.sync.read(await Harness.capture(page));
      await page.close();
      return png;
    };
    const [ts, wasm, before] = [await shot('ts', true), await shot('wasm', true), await shot('ts', false)];
    const p = compareImages(ts, wasm);
    expect(p.identical).toBe(p.pixels);
    expect(compareImages(ts, before).identical / p.pixels).toBeLessThan(0.9);
  }, 120_000);

  test.skipIf(!existsSync(CORPUS))(
    'the wasm core draws an FBX the page loaded itself, its browser-decoded texture read back into the .valo bytes',
    async () => {
      const shot = async (core: 'ts' | 'wasm') => {
        const q = `model=${encodeURIComponent('/__corpus/assimp/models-nonbsd/FBX/2013_BINARY/duck.fbx')}&size=${WIDTH}x${HEIGHT}&grid=0&ui=0&shadows=0${core === 'wasm' ? '&core=wasm' : ''}`;
        const page = await h.open(q, WIDTH, HEIGHT);
        expect(await page.evaluate(() => [document.body.dataset.state, document.body.dataset.core])).toEqual([
          'ready',
          core,
        ]);
        const png = PNG.sync.read(await Harness.capture(page));
        await page.close();
        return png;
      };
      const p = compareImages(await shot('ts'), await shot('wasm'));
      expect(p.identical / p.pixels).toBeGreaterThanOrEqual(WASM_IDENTICAL);
      expect(p.maxDiff).toBeLessThanOrEqual(1);
    },
    120_000,
  );
});

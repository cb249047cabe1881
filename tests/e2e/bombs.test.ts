// Bombs (issue #32, acceptance 1): a deflate bomb, a compressed gigabyte index, an image
// that declares 20000×20000 and a zip whose entries all point at one stream each end in a
// typed error (or, for a texture, a checker with its FBX_LIMIT warning), in Node and in the
// twin, each run in a process capped at 2 GiB of address space (prlimit --as), so running
// out of memory would be a crash here, not a pass.
import { beforeAll, describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './screenshot-harness.ts';
import { NATIVE_RENDER, buildNative } from '../native-build';
import { deflateBomb, indexBomb, pngBomb, texturedBox, zipBomb } from '../fuzz/bombs';

const CAP = String(2 * 1024 ** 3);
const dir = mkdtempSync(join(tmpdir(), 'valo-bombs-'));
const file = (name: string) => join(dir, name);
/** Prints the process's peak resident memory, in KiB, as it exits. */
const PEAK = join(dir, 'peak.cjs');

const capped = (cmd: string, args: string[]) =>
  spawnSync('prlimit', [`--as=${CAP}`, cmd, ...args], { cwd: dir, encoding: 'utf8', timeout: 300_000 });
const valo = (...args: string[]) => capped(process.execPath, ['--require', PEAK, join(ROOT, 'dist/cli.js'), ...args]);
const peakKiB = (stderr: string) => Number(/peak (\d+)/.exec(stderr)?.[1] ?? NaN);

beforeAll(async () => {
  writeFileSync(PEAK, "process.on('exit', () => process.stderr.write(`peak ${process.resourceUsage().maxRSS}\\n`));\n");
  writeFileSync(file('deflate.fbx'), await deflateBomb());
  writeFileSync(file('index.fbx'), await indexBomb());
  writeFileSync(file('wide.png'), pngBomb());
  writeFileSync(file('wide.fbx'), texturedBox('wide.png'));
  // Under stb_image's own ceiling, which refuses 20000×20000 by itself: the twin's limit is the one that speaks.
  writeFileSync(file('tall.png'), pngBomb(12000, 12000));
  writeFileSync(file('tall.fbx'), texturedBox('tall.png'));
  writeFileSync(file('bomb.zip'), zipBomb());
}, 120_000);

describe('bombs in Node end in typed errors, under 2 GiB', () => {
  test('a deflate bomb: an array declaring one element whose stream inflates to a gigabyte', () => {
    const r = valo('inspect', 'deflate.fbx');
    expect(r.status, r.stderr).toBe(1);
    expect(r.stderr).toMatch(
      /^valo: deflate\.fbx: the binary FBX 7400 file is damaged: .*compressed array at byte \d+ is damaged \(it inflates to more than 4 bytes\)/,
    );
    expect(peakKiB(r.stderr)).toBeLessThan(2 * 1024 ** 2);
  });

  test('a compressed gigabyte index: refused from what it declares, before it is inflated', () => {
    const r = valo('inspect', 'index.fbx');
    expect(r.status, r.stderr).toBe(1);
    expect(r.stderr).toMatch(
      /^valo: index\.fbx: the polygon corners its geometry declares \(each gives at most one triangle\) \(268435456\) is past the triangles limit of 20000000.*--limit triangles=/,
    );
    expect(peakKiB(r.stderr)).toBeLessThan(512 * 1024);
  });

  test('an image declaring 20000×20000: a checker and an FBX_LIMIT warning, before a pixel is decoded', () => {
    const r = valo('convert', 'wide.fbx', '-o', 'wide.valo');
    expect(r.status, r.stderr).toBe(0);
    expect(r.stderr).toMatch(
      /warning: wide\.png's pixels \(20000×20000, as its header declares\) \(400000000\) is past the texturePixels limit/,
    );
    expect(peakKiB(r.stderr)).toBeLessThan(512 * 1024);
  });

  test('a zip bomb: entries that all point at one stream are refused before anything inflates', () => {
    const r = valo('inspect', 'bomb.zip');
    expect(r.status, r.stderr).toBe(1);
    expect(r.stderr).toMatch(
      /bomb\.zip: the zip archive could not be read: bomb\/\d+\.fbx and bomb\/\d+\.fbx share their data/,
    );
    expect(peakKiB(r.stderr)).toBeLessThan(512 * 1024);
  });
});

test('--limit sets a budget on the command line, for a trusted file or a stricter service', () => {
  const model = join(ROOT, 'public/default/valo-default.fbx');
  const strict = valo('inspect', model, '--limit', 'triangles=10,vertices=1000000');
  expect(strict.status).toBe(1);
  expect(strict.stderr).toMatch(/is past the triangles limit of 10/);
  expect(valo('inspect', model, '--limit', 'triangles=100000').status).toBe(0);
  expect(valo('inspect', model, '--limit', 'polygons=3').status).toBe(2);
});

describe('bombs in the twin end in typed errors, under 2 GiB', () => {
  beforeAll(() => buildNative(), 600_000);
  const render = (model: string) => capped(NATIVE_RENDER, [model, '-o', 'out.png', '--size', '64x64']);

  test('the deflate bomb and the gigabyte index', () => {
    for (const model of ['deflate.fbx', 'index.fbx']) {
      const r = render(model);
      expect(r.status, `${model}: ${r.stderr}`).toBe(1);
      expect(r.stderr, model).toMatch(new RegExp(`^valo-native-render: ${model.replace('.', '\\.')}: `));
    }
  }, 300_000);

  test('images declaring 20000×20000 and 12000×12000: checkers, each with its refusal named', () => {
    const wide = render('wide.fbx');
    expect(wide.status, wide.stderr).toBe(0);
    expect(wide.stderr).toMatch(/warning: wide\.fbx: wide\.png: the image could not be decoded \(too large\)/);
    const tall = render('tall.fbx');
    expect(tall.status, tall.stderr).toBe(0);
    expect(tall.stderr).toMatch(
      /tall\.png's pixels \(12000x12000, as its header declares\) \(144000000\) is past the texturePixels limit/,
    );
  }, 300_000);

  test('--limit sets the same budgets on the twin', () => {
    const model = join(ROOT, 'public/default/valo-default.fbx');
    const strict = capped(NATIVE_RENDER, [model, '-o', 'out.png', '--size', '64x64', '--limit', 'triangles=10']);
    expect(strict.status, strict.stderr).toBe(1);
    expect(strict.stderr).toMatch(/is past the triangles limit of 10, .*--limit triangles=/);
    const texture = capped(NATIVE_RENDER, [model, '-o', 'out.png', '--size', '64x64', '--limit', 'texturePixels=100']);
    expect(texture.status, texture.stderr).toBe(0);
    expect(texture.stderr).toMatch(
      /crate\.tga's pixels \(64x64, as its header declares\) \(4096\) is past the texturePixels limit of 100/,
    );
    const wrong = capped(NATIVE_RENDER, [model, '-o', 'out.png', '--limit', 'polygons=3']);
    expect(wrong.status).toBe(2);
    expect(wrong.stderr).toMatch(/--limit takes name=value/);
  }, 300_000);
});

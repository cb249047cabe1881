// The twin's headless renderer against `npx valo render`, with the flags and framing they
// share, and its `valo convert` input. Issue #5, acceptance 2: the default scene rendered by
// both agrees within the parity bounds.
import { beforeAll, describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { NATIVE_RENDER, ROOT, buildNative, run } from '../native-build';
import { writeValo } from '../../src/format/valo-file';
import { animatedScene } from '../fuzz/animated-scene';
import { NATIVE_WITHIN1, compareImages } from '../parity/compare';

const valo = (...args: string[]) =>
  spawnSync(process.execPath, [join(ROOT, 'dist/cli.js'), ...args], {
    cwd: ROOT,
    encoding: 'utf8',
    timeout: 180_000,
  });
const tmp = mkdtempSync(join(tmpdir(), 'valo-native-'));

beforeAll(() => buildNative(), 600_000);

/** `input` through valo-native-render beside the default .fbx through `npx valo render`, compared with the twin's coverage pass. */
function againstCli(input: string, name: string) {
  const n = join(tmp, `${name}.png`);
  const ids = join(tmp, `${name}-ids.png`);
  const t = join(tmp, `${name}-cli.png`);
  const r = run(NATIVE_RENDER, [input, '-o', n, '--triangle-ids', ids]);
  expect(r.status, r.stderr).toBe(0);
  const v = valo('render', 'public/default/valo-default.fbx', '-o', t);
  expect(v.status, v.stderr).toBe(0);
  const p = compareImages(
    PNG.sync.read(readFileSync(t)),
    PNG.sync.read(readFileSync(n)),
    PNG.sync.read(readFileSync(ids)),
  );
  return { p, stderr: r.stderr };
}

describe('valo-native-render', () => {
  test('draws the default scene as `npx valo render` does, with the same default size and framing', () => {
    const { p } = againstCli('public/default/valo-default.valo', 'n');
    expect([p.pixels]).toEqual([800 * 600]);
    expect(p.within1 / p.pixels).toBeGreaterThanOrEqual(NATIVE_WITHIN1);
    expect(
      p.offEdge,
      `pixels off by more than 1 away from triangle edges, first at ${JSON.stringify(p.offEdgeAt)}`,
    ).toBe(0);
  }, 180_000);

  test('draws the default scene from its .fbx (read by ufbx) as `npx valo render` draws the .fbx (issue #22)', () => {
    const { p, stderr } = againstCli('public/default/valo-default.fbx', 'nf');
    expect(stderr, 'no texture or other warning').not.toMatch(/warning/);
    process.stdout.write(
      `default .fbx, native (ufbx) against npx valo render: ${((100 * p.within1) / p.pixels).toFixed(3)}% within 1\n`,
    );
    // The bound of issue #22. Edges are not compared: ufbx may split a quad along the other
    // diagonal from FBXLoader's, so an edge of one core's triangles lies inside the other's.
    expect(p.within1 / p.pixels).toBeGreaterThanOrEqual(NATIVE_WITHIN1);
  }, 180_000);

  test('a fixed camera, a mode and a background, from a file that `valo convert` wrote', () => {
    const file = join(tmp, 'd.valo');
    const c = valo('convert', 'public/default/valo-default.fbx', '-o', file);
    expect(c.status, c.stderr).toBe(0);
    expect(c.stdout).toMatch(/d\.valo: \d+\.\d\d MiB/);
    const out = join(tmp, 'g.png');
    const r = run(NATIVE_RENDER, [
      file,
      '-o',
      out,
      '--size',
      '320x240',
      '--camera',
      '7.4,5.6,8.8,0,0.4,0,40',
      '--mode',
      'gouraud',
      '--background',
      '#203040',
    ]);
    expect(r.status, r.stderr).toBe(0);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([320, 240]);
    expect(Array.from(png.data.subarray(0, 4))).toEqual([0x20, 0x30, 0x40, 255]);
    let lit = 0;
    for (let i = 0; i < png.data.length; i += 4) if (png.data[i]! > 100) lit++;
    // The file's own Sun and Lamp are as bright as three.js draws them (a third of their old valo units).
    expect(lit).toBeGreaterThan(4000);
  }, 180_000);

  test('bad flags exit 2 with the usage; a damaged file exits 1 with a message that names it', () => {
    for (const args of [
      [],
      ['public/default/valo-default.valo'],
      ['x.valo', '-o', 'x.png', '--size', 'big'],
      ['x.valo', '-o', 'x.png', '--mode', 'toon'],
      ['x.valo', '-o', 'x.png', '--camera', '1,2'],
    ]) {
      const r = run(NATIVE_RENDER, args);
      expect(r.status, args.join(' ')).toBe(2);
      expect(r.stderr).toMatch(/^valo-native-render: .*\nusage: /);
    }
    const bad = join(tmp, 'bad.valo');
    const good = readFileSync('public/default/valo-default.valo');
    writeFileSync(bad, good.subarray(0, good.byteLength - 64));
    const r = run(NATIVE_RENDER, [bad, '-o', join(tmp, 'bad.png')]);
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(
      /^valo-native-render: bad\.valo: the header's chunk sizes do not fit .* truncated or damaged/,
    );
    const text = join(tmp, 'text.valo');
    writeFileSync(text, 'not a scene at all, just some text');
    expect(run(NATIVE_RENDER, [text, '-o', join(tmp, 't.png')]).stderr).toMatch(/text\.valo: not a \.valo file/);
  });

  test('--shaders links stage files on the real stages; a missing file or a compile error exits 1 naming it', () => {
    const S = 'shaders/stages';
    const scene = 'public/default/valo-default.valo';
    const ok = run(NATIVE_RENDER, [
      scene,
      '-o',
      join(tmp, 'quad.png'),
      '--size',
      '160x120',
      '--shaders',
      `${S}/world.vert,${S}/quad-patch.tesc,${S}/quad-patch.tese,${S}/quad-patch.frag`,
    ]);
    expect(ok.status, ok.stderr).toBe(0);
    const missing = run(NATIVE_RENDER, [
      scene,
      '-o',
      join(tmp, 'm.png'),
      '--shaders',
      `${S}/world.vert,${join(tmp, 'gone.frag')}`,
    ]);
    expect(missing.status).toBe(1);
    expect(missing.stderr).toMatch(/gone\.frag: cannot be read/);
    const typo = join(tmp, 'typo.geom');
    writeFileSync(typo, 'layout(triangles) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {\n  vec5 p;\n}\n');
    const bad = run(NATIVE_RENDER, [
      scene,
      '-o',
      join(tmp, 'b.png'),
      '--shaders',
      `${S}/to-geometry.vert,${typo},shaders/mesh.frag`,
    ]);
    expect(bad.status).toBe(1);
    expect(bad.stderr).toMatch(/typo\.geom:4: geometry shader error/);
  });
});

describe('valo-native', () => {
  test('opens an OpenGL 4.5 window through SDL2 and draws what valo-native-render draws', () => {
    const shot = join(tmp, 'window.png');
    const env = { ...process.env, SDL_VIDEODRIVER: 'offscreen' };
    const r = spawnSync(
      join(ROOT, 'build/native/valo-native'),
      ['public/default/valo-default.valo', '--size', '320x240', '--frames', '3', '--screenshot', shot],
      {
        cwd: ROOT,
        encoding: 'utf8',
        timeout: 60_000,
        env,
      },
    );
    expect(r.status, r.stderr).toBe(0);
    // The window shows the key light's shadows by default, as the viewer page does.
    const headless = join(tmp, 'headless.png');
    expect(
      run(NATIVE_RENDER, ['public/default/valo-default.valo', '-o', headless, '--size', '320x240', '--shadows']).status,
    ).toBe(0);
    const p = compareImages(PNG.sync.read(readFileSync(headless)), PNG.sync.read(readFileSync(shot)));
    expect(p.identical / p.pixels).toBeGreaterThan(0.999);
    const fbx = spawnSync(
      join(ROOT, 'build/native/valo-native'),
      ['public/default/valo-default.fbx', '--frames', '2'],
      { cwd: ROOT, encoding: 'utf8', timeout: 60_000, env },
    );
    expect(fbx.status, `through Assimp: ${fbx.stderr}`).toBe(0);
    const bad = spawnSync(join(ROOT, 'build/native/valo-native'), ['--frames'], { cwd: ROOT, encoding: 'utf8', env });
    expect(bad.status).toBe(2);
  }, 120_000);

  test("plays a .valo file's clip: --clip and --time hold the pose valo-native-render draws; a clip it lacks exits 1 naming its clips", () => {
    const file = join(tmp, 'animated.valo');
    writeFileSync(file, new Uint8Array(writeValo(animatedScene())));
    const env = { ...process.env, SDL_VIDEODRIVER: 'offscreen' };
    const native = (args: string[]) =>
      spawnSync(join(ROOT, 'build/native/valo-native'), [file, '--size', '320x240', ...args], {
        cwd: ROOT,
        encoding: 'utf8',
        timeout: 60_000,
        env,
      });
    const shot = join(tmp, 'held.png');
    const held = native(['--clip', 'wave', '--time', '1.2', '--frames', '3', '--screenshot', shot]);
    expect(held.status, held.stderr).toBe(0);
    const headless = join(tmp, 'pose.png');
    const r = run(NATIVE_RENDER, [
      file,
      '-o',
      headless,
      '--size',
      '320x240',
      '--clip',
      'wave',
      '--time',
      '1.2',
      '--shadows',
    ]);
    expect(r.status, r.stderr).toBe(0);
    const rest = join(tmp, 'rest.png');
    expect(run(NATIVE_RENDER, [file, '-o', rest, '--size', '320x240']).status).toBe(0);
    const p = compareImages(PNG.sync.read(readFileSync(headless)), PNG.sync.read(readFileSync(shot)));
    expect(p.identical / p.pixels).toBeGreaterThan(0.999);
    // The pose is not the stored one.
    const moved = compareImages(PNG.sync.read(readFileSync(headless)), PNG.sync.read(readFileSync(rest)));
    expect(moved.identical / moved.pixels).toBeLessThan(0.99);
    expect(native(['--frames', '5']).status).toBe(0);
    const missing = run(NATIVE_RENDER, [file, '-o', join(tmp, 'x.png'), '--clip', 'Walk', '--time', '0']);
    expect(missing.status).toBe(1);
    expect(missing.stderr).toMatch(/no clip named "Walk"; its clips are "wave", "still"/);
    const usage = run(NATIVE_RENDER, [file, '-o', join(tmp, 'x.png'), '--time', 'soon']);
    expect(usage.status).toBe(2);
  }, 120_000);
});

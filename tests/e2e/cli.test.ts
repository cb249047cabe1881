import { describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { CORPUS, ROOT } from './screenshot-harness.ts';

// The compiled command, as the package runs it (npm test builds dist/ first).
const valo = (...args: string[]) => valoIn(process.env, ...args);
const valoIn = (env: NodeJS.ProcessEnv, ...args: string[]) =>
  spawnSync(process.execPath, [join(ROOT, 'dist/cli.js'), ...args], {
    cwd: ROOT,
    encoding: 'utf8',
    timeout: 180_000,
    env,
  });
const tmp = mkdtempSync(join(tmpdir(), 'valo-cli-'));
const DEFAULT = 'public/default/valo-default.fbx';

describe('valo command line', () => {
  test('--help prints the usage', () => {
    const r = valo('--help');
    expect(r.status).toBe(0);
    expect(r.stdout).toContain('valo render <file.fbx…> -o out.png');
    expect(r.stdout).toContain('valo inspect <file.fbx> [--json]');
  });

  test('wrong arguments get a one-line message and exit code 2', () => {
    for (const args of [
      ['render', DEFAULT],
      ['render', DEFAULT, '-o', 'x.png', '--size', 'big'],
      ['render', DEFAULT, '-o', 'x.png', '--mode', 'toon'],
      ['inspect'],
      ['frobnicate'],
      ['render', 'missing.fbx', '-o', 'x.png'],
      ['render', DEFAULT, '-o', 'x.png', '--camera', '1,2,3'],
    ]) {
      const r = valo(...args);
      expect(r.status, args.join(' ')).toBe(2);
      expect(r.stderr.trim().split('\n')).toHaveLength(1);
      expect(r.stderr).toMatch(/^valo: /);
    }
  }, 120_000);

  test('inspect --json prints the summary in the documented shape', () => {
    const r = valo('inspect', DEFAULT, '--json');
    expect(r.status).toBe(0);
    const s = JSON.parse(r.stdout);
    expect(Object.keys(s)).toEqual([
      'file',
      'format',
      'version',
      'exporter',
      'upAxis',
      'unitScale',
      'nodes',
      'meshes',
      'triangles',
      'vertices',
      'materials',
      'textures',
      'clips',
      'bounds',
      'diagnostics',
    ]);
    expect(s).toMatchObject({
      format: 'binary',
      version: 7400,
      exporter: 'valo default scene',
      upAxis: '+Z',
      unitScale: 1,
    });
    // Walls and roof are one mesh with two materials: one range per material.
    expect(s.meshes.find((m: { name: string }) => m.name === 'House')).toMatchObject({ submeshes: 2 });
    expect(s.textures).toEqual([{ name: 'crate.tga', status: 'resolved' }]);
    expect(s.clips).toEqual([]); // the default scene does not move
    // Bounds are Y-up: the Z-up file's height is now Y.
    expect(s.bounds.max[1]).toBeGreaterThan(2);
    expect(s.diagnostics[0]).toEqual({
      level: 'info',
      code: 'FBX_FILE',
      message: expect.stringContaining('binary FBX 7400'),
    });
  });

  test('inspect finds the textures beside a model named without a folder', () => {
    const r = spawnSync(process.execPath, [join(ROOT, 'dist/cli.js'), 'inspect', 'valo-default.fbx', '--json'], {
      cwd: join(ROOT, 'public/default'),
      encoding: 'utf8',
    });
    expect(r.status, r.stderr).toBe(0);
    expect(JSON.parse(r.stdout).textures).toEqual([{ name: 'crate.tga', status: 'resolved' }]);
  });

  test('render writes a PNG of the requested size; a broken file exits 1 with its message', () => {
    const out = join(tmp, 'default.png');
    const r = valo('render', DEFAULT, '-o', out, '--size', '320x240', '--mode', 'gouraud', '--background', '#203040');
    expect(r.status, r.stderr).toBe(0);
    const png = PNG.sync.read(readFileSync(out));
    expect([png.width, png.height]).toEqual([320, 240]);
    expect(Array.from(png.data.subarray(0, 3))).toEqual([0x20, 0x30, 0x40]); // the background in a corner
    const broken = join(tmp, 'broken.fbx');
    writeFileSync(broken, 'this is not a model');
    const b = valo('render', broken, '-o', join(tmp, 'b.png'));
    expect(b.status).toBe(1);
    expect(b.stderr).toMatch(/^valo: broken\.fbx: this is not an FBX file/);
  }, 180_000);

  test('render --engine gl draws in this process what Chromium draws; without a display it says what to run', () => {
    const shot = (engine: string) => {
      const out = join(tmp, `engine-${engine}.png`);
      const r = valo('render', DEFAULT, '-o', out, '--size', '320x240', '--engine', engine);
      expect(r.status, r.stderr).toBe(0);
      return PNG.sync.read(readFileSync(out));
    };
    const [gl, chromium] = [shot('gl'), shot('chromium')];
    expect([gl.width, gl.height]).toEqual([320, 240]);
    let within = 0;
    for (let i = 0; i < gl.data.length; i += 4)
      if ([0, 1, 2, 3].every((c) => Math.abs(gl.data[i + c]! - chromium.data[i + c]!) <= 1)) within++;
    expect(within / (320 * 240)).toBeGreaterThan(0.99);
    // No X display: one line that names the fix, exit 1.
    const { DISPLAY: _, ...bare } = process.env;
    const nd = valoIn(bare, 'render', DEFAULT, '-o', join(tmp, 'nd.png'), '--engine', 'gl');
    expect(nd.status).toBe(1);
    expect(nd.stderr).toMatch(/^valo: valo\/node needs an X display .*xvfb-run -a/);
    // Stage files need transform feedback, which headless-gl lacks: refused at the file.
    const S = 'shaders/stages';
    const st = valo(
      'render',
      DEFAULT,
      '-o',
      join(tmp, 'st.png'),
      '--engine',
      'gl',
      '--shaders',
      `${S}/to-geometry.vert,${S}/explode.geom,shaders/mesh.frag`,
    );
    expect(st.status).toBe(1);
    expect(st.stderr).toMatch(
      /explode\.geom: geometry stages run by emulation through transform feedback.*--engine chromium/,
    );
    expect(valo('render', DEFAULT, '-o', join(tmp, 'x.png'), '--engine', 'webgpu').status).toBe(2);
    expect(valo('render', DEFAULT, '-o', join(tmp, 'x.png'), '--engine', 'gl', '--core', 'wasm').status).toBe(2);
  }, 180_000);

  test('render --out-dir renders many files in one browser and writes a summary; a broken one fails alone', () => {
    const dir = join(tmp, 'shots');
    const broken = join(tmp, 'broken2.fbx');
    writeFileSync(broken, 'this is not a model');
    const r = valo('render', DEFAULT, broken, DEFAULT, '--out-dir', dir, '--size', '160x120', '--mode', 'unlit');
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/^valo: broken2\.fbx: this is not an FBX file/);
    const summary = JSON.parse(readFileSync(join(dir, 'summary.json'), 'utf8'));
    expect(summary.renders.map((x: { ok: boolean }) => x.ok)).toEqual([true, false, true]);
    expect(summary).toMatchObject({ ok: 2, failed: 1 });
    const [a, b] = ['valo-default.png', 'valo-default-2.png'].map((f) => readFileSync(join(dir, f)));
    expect(PNG.sync.read(a!).width).toBe(160);
    expect(a!.equals(b!)).toBe(true); // the same render twice in one page gives the same pixels
    expect(existsSync(join(dir, 'broken2.png'))).toBe(false);
  }, 180_000);

  test('render --jobs takes a JSON list with its own size and mode per render; a bad list is a usage error', () => {
    const dir = join(tmp, 'jobs');
    const list = join(tmp, 'jobs.json');
    writeFileSync(
      list,
      JSON.stringify([
        { file: join(ROOT, DEFAULT), out: 'wide.png', size: '200x100', mode: 'normals' },
        { files: [join(ROOT, DEFAULT)], camera: '7.4,5.6,8.8,0,0.4,0,40', background: '#102030' },
      ]),
    );
    const r = valo('render', '--jobs', list, '--out-dir', dir, '--size', '120x90');
    expect(r.status, r.stderr).toBe(0);
    const wide = PNG.sync.read(readFileSync(join(dir, 'wide.png')));
    expect([wide.width, wide.height]).toEqual([200, 100]);
    const second = PNG.sync.read(readFileSync(join(dir, 'valo-default.png')));
    expect([second.width, second.height]).toEqual([120, 90]);
    expect(Array.from(second.data.subarray(0, 3))).toEqual([0x10, 0x20, 0x30]);
    for (const bad of ['{', '{}', '[{"file": 3}]', '[{"file": "nope.fbx"}]', '[{"file": "x", "zoom": 2}]']) {
      writeFileSync(list, bad);
      const u = valo('render', '--jobs', list, '--out-dir', dir);
      expect(u.status, bad).toBe(2);
      expect(u.stderr.trim().split('\n')).toHaveLength(1);
    }
  }, 180_000);

  test('render --compress-textures draws the colour maps from S3TC blocks: only the crates change, a little', () => {
    const plain = join(tmp, 'plain-bc.png');
    const out = join(tmp, 'compressed.png');
    expect(valo('render', DEFAULT, '-o', plain, '--size', '320x240').status).toBe(0);
    const r = valo('render', DEFAULT, '-o', out, '--size', '320x240', '--compress-textures');
    expect(r.status, r.stderr).toBe(0);
    const [a, b] = [PNG.sync.read(readFileSync(plain)), PNG.sync.read(readFileSync(out))];
    let differ = 0,
      largest = 0;
    for (let i = 0; i < a.data.length; i++) {
      const d = Math.abs(a.data[i]! - b.data[i]!);
      if (d) differ++;
      largest = Math.max(largest, d);
    }
    expect(differ).toBeGreaterThan(0);
    expect(differ).toBeLessThan(a.width * a.height * 0.1);
    expect(largest).toBeLessThan(40);
  }, 180_000);

  test('render --shaders links your stage files in place of the mode; their errors exit 1 at the file and line', () => {
    const S = 'shaders/stages';
    const plain = join(tmp, 'plain.png');
    const out = join(tmp, 'explode.png');
    expect(valo('render', DEFAULT, '-o', plain, '--size', '320x240').status).toBe(0);
    const r = valo(
      'render',
      DEFAULT,
      '-o',
      out,
      '--size',
      '320x240',
      '--shaders',
      `${S}/to-geometry.vert,${S}/explode.geom,shaders/mesh.frag`,
    );
    expect(r.status, r.stderr).toBe(0);
    const [a, b] = [PNG.sync.read(readFileSync(plain)), PNG.sync.read(readFileSync(out))];
    let differ = 0;
    for (let i = 0; i < a.data.length; i += 4)
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) differ++;
    expect(differ).toBeGreaterThan(500); // the triangles moved out
    const bad = join(tmp, 'bad.geom');
    writeFileSync(
      bad,
      'layout(triangles) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {\n  EmitStreamVertex(0);\n}\n',
    );
    const e = valo(
      'render',
      DEFAULT,
      '-o',
      join(tmp, 'bad.png'),
      '--shaders',
      `${S}/to-geometry.vert,${bad},shaders/mesh.frag`,
    );
    expect(e.status).toBe(1);
    expect(e.stderr).toMatch(
      /^valo: bad\.geom:4: EmitStreamVertex is outside what valo's WebGL2 geometry stage emulation supports/,
    );
    for (const args of [
      ['--shaders', 'nope.vert,shaders/mesh.frag'],
      ['--shaders', 'shaders/mesh.frag,,shaders/mesh.vert'],
      ['--shaders', 'README.md'],
      ['--shaders', 'shaders/mesh.vert,shaders/mesh.frag', '--core', 'wasm'],
    ]) {
      const u = valo('render', DEFAULT, '-o', join(tmp, 'u.png'), ...args);
      expect(u.status, args.join(' ')).toBe(2);
      expect(u.stderr.trim().split('\n')).toHaveLength(1);
    }
  }, 180_000);

  test.skipIf(!existsSync(CORPUS))(
    'inspect lists the clips of a Mixamo character',
    () => {
      const s = JSON.parse(valo('inspect', join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx'), '--json').stdout);
      // Mixamo's empty "Take 001" beside the dance: 52 bones' rotations and the hips' translation.
      expect(s.clips).toEqual([
        { name: 'Take 001', duration: 0.9583333, frameRate: 30, channels: 0 },
        { name: 'mixamo.com', duration: 18.2, frameRate: 30, channels: 53 },
      ]);
    },
    120_000,
  );

  test.skipIf(!existsSync(CORPUS))(
    'renders and inspects Head_69 with its 44 materials',
    () => {
      const file = join(CORPUS, 'threejs-via-cx20/Head_69.fbx');
      const out = join(tmp, 'head.png');
      const r = valo('render', file, '-o', out, '--size', '640x480');
      expect(r.status, r.stderr).toBe(0);
      const png = PNG.sync.read(readFileSync(out));
      expect([png.width, png.height]).toEqual([640, 480]);
      let lit = 0;
      for (let i = 0; i < png.data.length; i += 4) if (png.data[i]! > 120) lit++;
      expect(lit).toBeGreaterThan(10_000);
      const s = JSON.parse(valo('inspect', file, '--json').stdout);
      // Four short stacks, each 32 frames at 30 fps.
      expect(s.clips.map((c: { name: string; duration: number }) => [c.name, c.duration])).toEqual(
        ['_An', '_As', '_Wn', '_Ws'].map((n) => [n, 1.066667]),
      );
      expect(s.materials).toBe(44);
      expect(s.triangles).toBe(71977);
    },
    180_000,
  );
  test.skipIf(!existsSync(CORPUS))(
    'inspect --clip --time reports the posed bounds; render --clip --time and --frames render poses in one session',
    () => {
      const file = join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx');
      const stored = JSON.parse(valo('inspect', file, '--json').stdout);
      const posed = JSON.parse(valo('inspect', file, '--json', '--clip', 'mixamo.com', '--time', '1.5').stdout);
      expect(posed.pose).toEqual({ clip: 'mixamo.com', time: 1.5, frame: 45 });
      expect(posed.triangles).toBe(stored.triangles);
      // The stored pose is a T-pose, arms out: nearly two metres wide; dancing, far narrower.
      const width = (s: { bounds: { min: number[]; max: number[] } }) => s.bounds.max[0]! - s.bounds.min[0]!;
      expect(width(stored)).toBeGreaterThan(190);
      expect(width(posed)).toBeLessThan(110);
      const missing = valo('inspect', file, '--clip', 'Walk');
      expect(missing.status).toBe(1);
      expect(missing.stderr).toContain('no clip named "Walk"');

      const camera = '0,110,420,0,95,0,40';
      const one = join(tmp, 'samba-1.5.png');
      const r = valo(
        'render',
        file,
        '-o',
        one,
        '--size',
        '160x120',
        '--camera',
        camera,
        '--clip',
        'mixamo.com',
        '--time',
        '1.5',
      );
      expect(r.status, r.stderr).toBe(0);
      const seq = valo(
        'render',
        file,
        '--frames',
        '0:90:45',
        '-o',
        join(tmp, 'samba-%04d.png'),
        '--size',
        '160x120',
        '--camera',
        camera,
      );
      expect(seq.status, seq.stderr).toBe(0);
      expect(seq.stdout).toContain('3 of 3 rendered');
      const frames = ['0000', '0045', '0090'].map((n) => readFileSync(join(tmp, `samba-${n}.png`)));
      // Frame 45 at 30 fps is 1.5 s: the same picture as --time 1.5; the other frames differ.
      expect(Buffer.compare(frames[1]!, readFileSync(one))).toBe(0);
      expect(Buffer.compare(frames[0]!, frames[1]!)).not.toBe(0);
      expect(Buffer.compare(frames[1]!, frames[2]!)).not.toBe(0);
      const bad = valo('render', file, '--frames', '0:10', '-o', join(tmp, 'x.png'));
      expect([bad.status, bad.stderr.trim()]).toEqual([
        2,
        'valo: --frames writes a sequence: give -o a pattern such as out-%04d.png',
      ]);
    },
    240_000,
  );
});

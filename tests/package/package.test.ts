// What a user installs is what this tests: a fresh `npm pack`, installed into an empty project
// with its dependencies from the registry, then used there as docs/install.md says.
import { beforeAll, describe, expect, test } from 'vitest';
import { spawn, spawnSync, type SpawnSyncReturns } from 'node:child_process';
import { createServer, type Server } from 'node:http';
import { createServer as createNetServer } from 'node:net';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join } from 'node:path';
import type { AddressInfo } from 'node:net';
import { PNG } from 'pngjs';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium.ts';
import { CAMERA } from '../e2e/golden-cases.ts';
import { NATIVE_RENDER, buildNative } from '../native-build.ts';
import { BY_TWO, GAPS, ID_SCALE, compareImages, multisampleEdgeMask, texelGaps } from '../parity/compare.ts';

const ROOT = join(import.meta.dirname, '../..');
const DIR = mkdtempSync(join(tmpdir(), 'valo-package-'));
const APP = join(DIR, 'app');
const DEFAULT = join(ROOT, 'public/default');

function sh(cmd: string, args: string[], cwd: string, env: Record<string, string> = {}): SpawnSyncReturns<string> {
  return spawnSync(cmd, args, { cwd, encoding: 'utf8', timeout: 600_000, env: { ...process.env, ...env } });
}
function ok(r: SpawnSyncReturns<string>, what: string): string {
  if (r.status !== 0) throw new Error(`${what} exited ${r.status}:\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
}
const npx = (args: string[], env: Record<string, string> = {}) => sh('npx', ['--no-install', ...args], APP, env);

let tarball = '';

beforeAll(() => {
  // prepack builds dist/ first, as it does for a publish.
  const out = ok(sh('npm', ['pack', '--pack-destination', DIR, '--json'], ROOT), 'npm pack');
  // The prepack build prints to stdout too; npm's JSON is the array at the end.
  const info = JSON.parse(out.slice(out.search(/^\[\s*\{/m)))[0];
  tarball = join(DIR, info.filename);
  console.log(`valo tarball: ${info.filename}, ${(info.size / 1024).toFixed(0)} KiB packed, ${info.entryCount} files`);
  mkdirSync(join(APP, 'public'), { recursive: true });
  writeFileSync(join(APP, 'package.json'), JSON.stringify({ name: 'valo-user', private: true, type: 'module' }));
  const lock = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')).devDependencies;
  // The user's own tools, at the versions this repository tests with.
  ok(
    sh(
      'npm',
      [
        'install',
        '--no-audit',
        '--no-fund',
        '--prefer-offline',
        tarball,
        `vite@${lock.vite}`,
        `typescript@${lock.typescript}`,
        `vitest@${lock.vitest}`,
        // valo/node's optional peer, as docs/node.md installs it.
        `gl@${lock.gl}`,
      ],
      APP,
    ),
    'npm install',
  );
  for (const f of readdirSync(DEFAULT)) copyFileSync(join(DEFAULT, f), join(APP, 'public', f));
}, 900_000);

describe('the packed package, installed into an empty project', () => {
  test('holds the library, its types, the compiled command line and the built viewer, and no sources or tests', () => {
    const files = ok(sh('tar', ['-tzf', tarball], DIR), 'tar')
      .split('\n')
      .filter(Boolean);
    for (const f of [
      'dist/valo.js',
      'dist/fbx.js',
      'dist/fbx-parser.js',
      'dist/stages.js',
      'dist/format.js',
      'dist/testing.js',
      'dist/node.js',
      'dist/cli.js',
      'dist/web/index.html',
      'dist/web/wasm/valo-native.wasm',
      'dist/types/index.d.ts',
      'dist/types/testing/index.d.ts',
      'dist/types/node/index.d.ts',
    ])
      expect(files).toContain(`package/${f}`);
    expect(files.filter((f) => /^package\/(src|tests|web|native|scripts)\//.test(f))).toEqual([]);
    expect(files.filter((f) => f.endsWith('.map'))).toEqual([]);
    // Nothing the package does not run: no test runner, no bundler, no TypeScript runner.
    const deps = Object.keys(
      JSON.parse(readFileSync(join(APP, 'node_modules/valo/package.json'), 'utf8')).dependencies,
    );
    for (const dev of ['vite', 'vitest', 'playwright', 'tsx', 'typescript']) expect(deps).not.toContain(dev);
    expect(existsSync(join(APP, 'node_modules/playwright'))).toBe(false);
    // FBXLoader travels inside dist/fbx-parser.js: three.js is not installed at all.
    expect(deps).not.toContain('three');
    expect(existsSync(join(APP, 'node_modules/three'))).toBe(false);
  });

  test('a vite app importing valo and valo/fbx builds, ships FBXLoader once, and draws the default scene in Chromium', async () => {
    writeFileSync(
      join(APP, 'index.html'),
      '<!doctype html><canvas id="c" width="320" height="240"></canvas><script type="module" src="./main.ts"></script>',
    );
    writeFileSync(
      join(APP, 'main.ts'),
      `import { AmbientLight, Camera, DirectionalLight, Node, Renderer, Scene } from 'valo';
import { loadFBX } from 'valo/fbx';

const canvas = document.getElementById('c') as HTMLCanvasElement;
const renderer = new Renderer(canvas, { background: [0, 0, 0, 1] });
try {
  const { scene: model } = await loadFBX(await (await fetch('./valo-default.fbx')).arrayBuffer(), { baseUrl: location.href });
  const scene = new Scene();
  scene.add(model);
  scene.add(new Node({ light: new AmbientLight({ intensity: 0.2 }) }));
  scene.add(new Node({ light: new DirectionalLight({ intensity: 0.9 }) }));
  const camera = new Camera({ fov: 45 });
  camera.aspect = canvas.width / canvas.height;
  camera.fitToBounds(scene.bounds());
  renderer.render(scene, camera);
  const px = renderer.readPixels();
  let lit = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i]! + px[i + 1]! + px[i + 2]! > 30) lit++;
  document.body.dataset.lit = String(lit);
} catch (e) {
  document.body.dataset.error = String(e);
}
`,
    );
    ok(npx(['vite', 'build', '--logLevel', 'warn']), 'vite build');
    const assets = join(APP, 'dist/assets');
    const shipped = readdirSync(assets).filter((f) =>
      readFileSync(join(assets, f), 'utf8').includes('Kaydara FBX Binary'),
    );
    expect(shipped, 'files holding FBXLoader').toHaveLength(1);

    const server = await serve(join(APP, 'dist'));
    // And the same app on vite's dev server, as `npx vite` serves it while the user works.
    const dev = spawn('npx', ['--no-install', 'vite', '--host', '127.0.0.1', '--port', String(await freePort())], {
      cwd: APP,
    });
    const devUrl = await new Promise<string>((resolve, reject) => {
      let text = '';
      dev.stdout.on('data', (d: Buffer) => {
        text += d.toString();
        const m = /Local:\s+(http:\/\/\S+)/.exec(text.replace(/\x1b\[[0-9;]*m/g, ''));
        if (m) resolve(m[1]!);
      });
      dev.on('exit', (code) => reject(new Error(`vite dev exited ${code}: ${text}`)));
    });
    const { default: puppeteer } = await import(
      join(APP, 'node_modules/puppeteer-core/lib/esm/puppeteer/puppeteer-core.js')
    );
    const browser = await puppeteer.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS, headless: true });
    try {
      for (const url of [`http://127.0.0.1:${(server.address() as AddressInfo).port}/`, devUrl]) {
        const page = await browser.newPage();
        await page.goto(url);
        await page.waitForFunction(() => document.body.dataset.lit || document.body.dataset.error, {
          timeout: 120_000,
        });
        const { lit, error } = await page.evaluate(() => ({ ...document.body.dataset }));
        expect(error, url).toBeUndefined();
        expect(Number(lit), url).toBeGreaterThan(320 * 240 * 0.02); // the scene, not a blank canvas
        await page.close();
      }
    } finally {
      await browser.close();
      server.close();
      dev.kill();
    }
  }, 300_000);

  test('a TypeScript file using the public API type-checks under bundler and node16 resolution', () => {
    writeFileSync(
      join(APP, 'check.ts'),
      `import { Camera, Material, Mesh, Node, Renderer, Scene, createBox, type RendererOptions } from 'valo';
import { loadFBX, type LoadResult } from 'valo/fbx';
import { createProgram } from 'valo/stages';
import { readValo, writeValo } from 'valo/format';
import { createScreenshotter, expectToMatchGolden, type GoldenOptions } from 'valo/testing';

const options: RendererOptions = { mode: 'phong', createProgram };
export function build(canvas: HTMLCanvasElement): Renderer {
  const scene = new Scene();
  scene.add(new Node({ mesh: new Mesh(createBox(1, 1, 1), [new Material({ diffuse: [1, 0, 0] })]) }));
  const again = readValo(writeValo(scene)).scene;
  const r = new Renderer(canvas, options);
  r.render(again, new Camera());
  return r;
}
export const load = (b: ArrayBuffer): Promise<LoadResult> => loadFBX(b);
export async function shoot(): Promise<void> {
  const shots = await createScreenshotter({ size: [64, 64] });
  const png: Buffer = await shots.render(new Scene());
  const o: GoldenOptions = { maxDiffPixels: 3 };
  await expectToMatchGolden(png, 'g.png', o);
  await shots.close();
}
`,
    );
    for (const resolution of [
      ['--module', 'esnext', '--moduleResolution', 'bundler'],
      ['--module', 'node16', '--moduleResolution', 'node16'],
    ]) {
      const r = npx([
        'tsc',
        '--noEmit',
        '--strict',
        '--target',
        'es2022',
        '--lib',
        'es2023,dom',
        '--types',
        'node',
        ...resolution,
        'check.ts',
      ]);
      expect(r.status, `${resolution.join(' ')}\n${r.stdout}${r.stderr}`).toBe(0);
    }
  }, 120_000);

  test('npx valo inspect, render and convert work', () => {
    const fbx = join(APP, 'public/valo-default.fbx');
    const summary = JSON.parse(ok(npx(['valo', 'inspect', fbx, '--json']), 'valo inspect'));
    expect(summary).toMatchObject({ format: 'binary', version: 7400 });
    ok(npx(['valo', 'render', fbx, '-o', join(APP, 'shot.png'), '--size', '200x150']), 'valo render');
    const png = PNG.sync.read(readFileSync(join(APP, 'shot.png')));
    expect([png.width, png.height]).toEqual([200, 150]);
    ok(npx(['valo', 'convert', fbx, '-o', join(APP, 'scene.valo')]), 'valo convert');
    expect(readFileSync(join(APP, 'scene.valo')).subarray(0, 4).toString()).toBe('VALO');
    // The C++ twin's web build draws it too.
    ok(
      npx(['valo', 'render', fbx, '-o', join(APP, 'wasm.png'), '--size', '200x150', '--core', 'wasm']),
      'render --core wasm',
    );
    expect(PNG.sync.read(readFileSync(join(APP, 'wasm.png'))).width).toBe(200);
    // The .valo file renders too.
    ok(
      npx(['valo', 'render', join(APP, 'scene.valo'), '-o', join(APP, 'valo.png'), '--size', '200x150']),
      'render .valo',
    );
  }, 300_000);

  test('xvfb-run -a node -e "…renderToPNG…" draws the default scene as the Chromium golden shows it; so do the gl engine of valo render and of createScreenshotter', async () => {
    // The example of docs/node.md, with the golden's camera and size.
    const script = `
import { writeFileSync } from 'node:fs';
import { Camera, applyFixedView, parseFixedView, withViewerLights } from 'valo';
import { createNodeRenderer, loadFile } from 'valo/node';
const { scene } = await loadFile('public/valo-default.fbx');
const camera = new Camera();
applyFixedView(camera, parseFixedView('${CAMERA}'), scene.bounds());
const r = createNodeRenderer({ width: 480, height: 360 });
writeFileSync('node.png', r.renderToPNG(withViewerLights(scene), camera));
r.dispose();`;
    ok(sh('xvfb-run', ['-a', 'node', '--input-type=module', '-e', script], APP), 'xvfb-run -a node -e');
    ok(
      sh(
        'xvfb-run',
        [
          '-a',
          'npx',
          '--no-install',
          'valo',
          'render',
          'public/valo-default.fbx',
          '-o',
          'cli-gl.png',
          '--size',
          '480x360',
          '--camera',
          CAMERA,
          '--engine',
          'gl',
        ],
        APP,
      ),
      'valo render --engine gl',
    );
    const shots = `
import { writeFileSync } from 'node:fs';
import { createScreenshotter } from 'valo/testing';
const shots = await createScreenshotter({ engine: 'gl', size: [480, 360] });
writeFileSync('shots-gl.png', await shots.render('public/valo-default.fbx', { camera: '${CAMERA}' }));
await shots.close();`;
    ok(sh('xvfb-run', ['-a', 'node', '--input-type=module', '-e', shots], APP), 'createScreenshotter({ engine: gl })');
    // Held to the gl engine's bounds (docs/node.md), with triangle edges from the twin's coverage pass.
    buildNative();
    const valoFile = join(APP, 'scene-for-ids.valo');
    ok(npx(['valo', 'convert', 'public/valo-default.fbx', '-o', valoFile]), 'valo convert');
    const ids = join(APP, 'ids.png');
    // The coverage pass at ID_SCALE times the size: the frames are antialiased (tests/parity/compare.ts).
    const r = sh(
      NATIVE_RENDER,
      [
        valoFile,
        '-o',
        join(APP, 'native.png'),
        '--size',
        `${480 * ID_SCALE}x${360 * ID_SCALE}`,
        '--camera',
        CAMERA,
        '--no-antialias',
        '--triangle-ids',
        ids,
      ],
      APP,
    );
    expect(r.status, r.stderr).toBe(0);
    const golden = PNG.sync.read(readFileSync(join(ROOT, 'tests/goldens/default/three.png')));
    const triangles = multisampleEdgeMask(PNG.sync.read(readFileSync(ids)), 480, 360);
    const pictures = ['node.png', 'cli-gl.png', 'shots-gl.png'].map((f) => PNG.sync.read(readFileSync(join(APP, f))));
    for (const [i, drawn] of pictures.entries()) {
      const p = compareImages(golden, drawn, triangles);
      const t = texelGaps(golden, drawn, triangles);
      const what = ['renderToPNG', 'valo render --engine gl', 'createScreenshotter'][i];
      expect(p.within1 / p.pixels, what).toBeGreaterThanOrEqual(0.99);
      expect(t.unexplained, what).toBe(0);
      expect(t.texel, what).toBeLessThanOrEqual(p.pixels * GAPS);
      expect(t.byTwo, what).toBeLessThanOrEqual(p.pixels * BY_TWO);
    }
    // Without a display, one line that says what to run.
    const { DISPLAY: _, ...bare } = process.env;
    const nd = spawnSync('node', ['--input-type=module', '-e', script], { cwd: APP, encoding: 'utf8', env: bare });
    expect(nd.status).not.toBe(0);
    expect(nd.stderr).toMatch(/needs an X display .*xvfb-run -a/);
  }, 300_000);

  test('a vitest test written with valo/testing passes, then fails with the diff written once its golden is nudged', () => {
    writeFileSync(
      join(APP, 'shots.test.ts'),
      `import { afterAll, beforeAll, expect, test } from 'vitest';
import { createBox, Material, Mesh, Node, PointLight, Scene } from 'valo';
import { createScreenshotter, toMatchGolden, type GoldenMatchers, type Screenshotter } from 'valo/testing';

declare module 'vitest' {
  interface Assertion<T> extends GoldenMatchers<T> {}
}
expect.extend({ toMatchGolden });
let shots: Screenshotter;
beforeAll(async () => { shots = await createScreenshotter({ size: [160, 120] }); }, 60_000);
afterAll(() => shots.close());

test('the default scene', async () => {
  const png = await shots.render('public/valo-default.fbx', { mode: 'phong' });
  await expect(png).toMatchGolden('goldens/default.png', { threshold: 0.01, maxDiffPixels: 2 });
}, 60_000);

test('a scene built in code', async () => {
  const scene = new Scene();
  scene.add(new Node({ mesh: new Mesh(createBox(1, 1, 1), [new Material({ diffuse: [0.2, 0.5, 0.9] })]) }));
  scene.add(new Node({ light: new PointLight(), position: [2, 3, 4] }));
  const png = await shots.render(scene, { camera: '2,2,3,0,0,0,45' });
  await expect(png).toMatchGolden('goldens/box.png');
}, 60_000);
`,
    );
    const run = (env: Record<string, string> = {}) => npx(['vitest', 'run', 'shots.test.ts'], env);
    const made = run({ VALO_UPDATE_GOLDENS: '1' });
    expect(made.status, made.stdout + made.stderr).toBe(0);
    const again = run();
    expect(again.status, again.stdout + again.stderr).toBe(0);
    // Nudge the golden: one block of pixels 40 levels brighter.
    const golden = join(APP, 'goldens/default.png');
    const g = PNG.sync.read(readFileSync(golden));
    for (let y = 50; y < 70; y++)
      for (let x = 70; x < 90; x++)
        for (let c = 0; c < 3; c++) g.data[(y * 160 + x) * 4 + c] = Math.min(255, g.data[(y * 160 + x) * 4 + c]! + 40);
    writeFileSync(golden, PNG.sync.write(g));
    const failed = run();
    expect(failed.status).not.toBe(0);
    expect(failed.stdout + failed.stderr).toMatch(/goldens\/default\.png: \d+ of 19200 pixels differ/);
    expect(existsSync(join(APP, 'goldens/default.actual.png'))).toBe(true);
    expect(existsSync(join(APP, 'goldens/default.diff.png'))).toBe(true);
    expect(failed.stdout + failed.stderr).toContain('default.diff.png');
  }, 300_000);
});

/** The app's built files on a loopback address. */
function serve(dir: string): Promise<Server> {
  const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript' };
  const server = createServer((req, res) => {
    const path = join(dir, (req.url ?? '/').split('?')[0] === '/' ? 'index.html' : req.url!.split('?')[0]!);
    if (!path.startsWith(dir) || !existsSync(path)) return void res.writeHead(404).end();
    res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' });
    res.end(readFileSync(path));
  });
  return new Promise((r) => server.listen(0, '127.0.0.1', () => r(server)));
}

/** A port nothing listens on now. */
function freePort(): Promise<number> {
  return new Promise((r) => {
    const s = createNetServer().listen(0, '127.0.0.1', () => {
      const { port } = s.address() as AddressInfo;
      s.close(() => r(port));
    });
  });
}

// `npm run bench [-- --json FILE] [--markdown FILE] [--smoke] [--only TEXT] [--rounds N] [--frames N]`:
// valo against three.js in one Chromium page, on the same FBX bytes, alternating runs. Prints a
// table of figures and ratios (valo / three). --only keeps the scenes whose names start with
// TEXT (and skips the other sections; --only animation runs the animation one), for quick looks. --markdown FILE
// writes what the run printed between FILE's `<!-- bench:start -->` and `<!-- bench:end -->`
// (`npm run bench -- --markdown docs/benchmarks.md`, a full run: not with --smoke or --only).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, preview } from 'vite';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { chromium } from 'playwright';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium.ts';
import { stressScene } from './stress-scene.ts';
import type { BenchConfig, Figures, SceneSpec, TessBenchConfig, TessFigure } from './bench.ts';
import type { AnimationFigures as AnimFigures } from './animation.ts';
import type { PictureFigures } from './picture.ts';
import { NATIVE_BUILD, buildNative, run as runCommand } from '../native-build.ts';
import { checkBenchFile, writeBenchRegion } from './markdown.ts';
import { bundleTable, measureBundles } from './bundles.ts';
import { cliTable, engineTable, measureCli } from './cli.ts';
import { measureUpgrade, upgradeTable, type Load, type TreeLib } from './upgrade.ts';
import { setup as startXvfb, teardown as stopXvfb } from '../xvfb.ts';
import { VALO_ALIASES } from '../../aliases.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const CORPUS = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));
const args = process.argv.slice(2);
const smoke = args.includes('--smoke');
const jsonAt = args.indexOf('--json');
const jsonOut = jsonAt >= 0 ? args[jsonAt + 1] : undefined;
const option = (name: string) => (args.includes(name) ? args[args.indexOf(name) + 1] : undefined);
const count = (name: string): number | undefined => {
  const v = option(name);
  if (v === undefined) return undefined;
  const n = Number(v);
  if (!Number.isInteger(n) || n < 1) {
    console.error(`bench: ${name} takes a whole number of at least 1, not ${v}.`);
    process.exit(2);
  }
  return n;
};
const only = option('--only');
const rounds = count('--rounds');
const frames = count('--frames');
const markdownOut = option('--markdown');
if (args.includes('--markdown')) {
  if (!markdownOut || markdownOut.startsWith('--')) {
    console.error('bench: --markdown takes a file, for example docs/benchmarks.md.');
    process.exit(2);
  }
  if (smoke || only) {
    console.error('bench: --markdown writes the documented table, so it takes a full run: not with --smoke or --only.');
    process.exit(2);
  }
  const problem = checkBenchFile(markdownOut);
  if (problem) {
    console.error(`bench: --markdown ${problem}`);
    process.exit(2);
  }
}
/** The 124k-triangle scene, whose vertex work dominates on SwiftShader: its target is its own plain frame ratio. */
const VERTEX_BOUND = 'TranslucentTest';
/** valo's antialiased, shadowed frame against three.js's doing the same: at most this ratio. */
const PICTURE_TARGET = 0.6;

/** What the run prints: to the console, and kept for --markdown. */
const printed: string[] = [];
const say = (text: string) => {
  console.log(text);
  printed.push(text);
};

const config: BenchConfig = smoke
  ? { frames: 1, warmup: 0, rounds: 1, width: 320, height: 180 }
  : { frames: frames ?? 12, warmup: 3, rounds: rounds ?? 5, width: 1280, height: 720 };

let specs: SceneSpec[] = [{ name: 'default scene', url: '/__public/default/valo-default.fbx' }];
if (!smoke) {
  for (const [name, path] of [
    ['Samba Dancing', 'threejs-via-cx20/Samba Dancing.fbx'],
    ['Head_69 (44 materials)', 'threejs-via-cx20/Head_69.fbx'],
    ['TranslucentTest shape (124k triangles)', 'misc-lukediamond-TranslucentTest/shape.fbx'],
  ] as const) {
    if (existsSync(join(CORPUS, path)))
      specs.push({ name, url: `/__corpus/${path.split('/').map(encodeURIComponent).join('/')}` });
    else console.log(`bench: ${path} is not in ../shared/corpus; skipped.`);
  }
  specs.push({ name: 'stress (default scene x500)', base64: Buffer.from(stressScene(500)).toString('base64') });
} else {
  specs.push({ name: 'stress (default scene x4)', base64: Buffer.from(stressScene(4)).toString('base64') });
}
if (only) specs = specs.filter((s) => s.name.toLowerCase().startsWith(only.toLowerCase()));

// The bench page is built for production, as users get it: a dev server would hand the
// worker its modules one by one and load times would measure vite, not valo.
const outDir = mkdtempSync(join(tmpdir(), 'valo-bench-'));
const shared = {
  root: join(ROOT, 'tests/bench'),
  configFile: false as const,
  logLevel: 'silent' as const,
  resolve: { alias: VALO_ALIASES },
};
await build({ ...shared, build: { outDir, emptyOutDir: true } });
const files = (s: {
  middlewares: { use: (p: string, f: (req: IncomingMessage, res: ServerResponse, next: () => void) => void) => void };
}) => {
  for (const [prefix, dir] of [
    ['/__corpus/', CORPUS],
    ['/__public/', join(ROOT, 'public')],
  ] as const) {
    s.middlewares.use(prefix, (req, res, next) => {
      const path = join(dir, decodeURIComponent((req.url ?? '').split('?')[0]!));
      if (!path.startsWith(dir) || !existsSync(path)) return next();
      res.setHeader('content-type', 'application/octet-stream');
      res.end(readFileSync(path));
    });
  }
};
const server = await preview({
  ...shared,
  build: { outDir },
  preview: { host: '127.0.0.1', port: 0 },
  plugins: [{ name: 'bench-files', configurePreviewServer: files }],
});
// An X display for the gl engine's renders (headless-gl), where none is set.
await startXvfb();
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({
    viewport: { width: config.width, height: config.height },
    deviceScaleFactor: 1,
  });
  page.on('pageerror', (e) => console.error('bench page error:', e.message));
  await page.goto(server.resolvedUrls!.local[0]!);
  await page.waitForFunction(
    () => document.title === 'valo bench ready' && 'benchAnimation' in window && 'benchPicture' in window,
    undefined,
    {
      timeout: 60_000,
    },
  );
  const report = (await page.evaluate(
    ({ specs, config }) =>
      (window as unknown as { bench: { run: (s: unknown, c: unknown) => Promise<unknown> } }).bench.run(specs, config),
    { specs, config },
  )) as {
    scenes: { name: string; figures: Figures; three: Figures }[];
  };

  const rows: string[] = ['| scene | figure | valo | three.js | ratio |', '|---|---|---|---|---|'];
  const fmt = (k: keyof Figures, v: number | undefined) =>
    v === undefined
      ? ''
      : k.startsWith('gpuBytes')
        ? v < 1048576
          ? `${(v / 1024).toFixed(1)} KiB`
          : `${(v / 1048576).toFixed(2)} MiB`
        : k.endsWith('Ms')
          ? `${v.toFixed(1)} ms`
          : String(Math.round(v));
  for (const s of report.scenes) {
    const f = s.figures;
    const t = s.three;
    for (const k of [
      'frameMs',
      'orbitMs',
      'loadMs',
      'gpuBytes',
      'drawCalls',
      'stateChanges',
      'longestTaskMs',
    ] as const) {
      const extra =
        k === 'frameMs'
          ? ` (${f.frameMin.toFixed(1)}–${f.frameMax.toFixed(1)} \\| ${t.frameMin.toFixed(1)}–${t.frameMax.toFixed(1)})`
          : ''; // valo's min–max, then three's; \| keeps it one Markdown cell
      rows.push(
        `| ${s.name} | ${k}${extra} | ${fmt(k, f[k])} | ${fmt(k, t[k])} | ${t[k] ? (f[k] / t[k]).toFixed(2) : '–'} |`,
      );
      if (k === 'gpuBytes' && f.gpuBytesCompressed !== undefined) {
        rows.push(
          `| ${s.name} | gpuBytes with compressTextures (colour maps S3TC, lossy) | ${fmt(k, f.gpuBytesCompressed)} | ${fmt(k, t.gpuBytes)} | ${t.gpuBytes ? (f.gpuBytesCompressed / t.gpuBytes).toFixed(2) : '–'} |`,
        );
      }
    }
    rows.push(
      `| ${s.name} | floorMs (bare loop; ratio is valo / floor) | ${fmt('frameMs', f.frameMs)} | ${fmt('floorMs', f.floorMs)} | ${f.floorMs ? (f.frameMs / f.floorMs).toFixed(2) : '–'} |`,
    );
  }
  say(
    `valo vs three.js, ${config.width}x${config.height}, ${config.frames} frames x ${config.rounds} rounds after ${config.warmup} warm-up, Chromium on SwiftShader\n`,
  );
  say(rows.join('\n'));
  const picture = await pictureSection(page, report.scenes);

  // --only animation runs this section alone.
  const animation = only && only.toLowerCase() !== 'animation' ? undefined : await animationSection(page);
  const tess = only ? undefined : await tessellationSection(page);
  const bundles = only ? undefined : await measureBundles(ROOT);
  if (bundles) {
    say('\nbundles: small apps built by vite 8 for production against the package (dist/), all JavaScript shipped\n');
    say(bundleTable(bundles));
  }
  const cli = only ? undefined : measureCli(ROOT, smoke ? 2 : 8);
  if (cli) {
    say(`\ncommand line: ${cli.renders} renders of the default scene at 640x480, Chromium on SwiftShader\n`);
    say(cliTable(cli));
  }
  const gl = only ? undefined : measureCli(ROOT, smoke ? 2 : 8, 'gl');
  if (cli && gl) {
    say(
      `\nengines: the default scene at 640x480 to a PNG, Chromium (SwiftShader) against headless-gl in the command's process (--engine gl), ${gl.renders} renders each\n`,
    );
    say(engineTable(cli, gl));
  }
  const upgrade = only || !existsSync(join(CORPUS, 'MANIFEST.tsv')) ? undefined : await upgradeSection();
  if (jsonOut) {
    writeFileSync(
      jsonOut,
      JSON.stringify(
        {
          scenes: report.scenes.map((s, i) => ({
            name: s.name,
            figures: { ...pick(s.figures), ...picture[i]?.valo },
            three: { ...pick(s.three), ...picture[i]?.three },
          })),
          animation,
          tessellation: tess,
          bundles,
          cli,
          engines: gl ? { chromium: cli, gl } : undefined,
          upgrade,
        },
        null,
        2,
      ),
    );
    console.log(`\nwrote ${jsonOut}`);
  }
  if (markdownOut) {
    writeBenchRegion(markdownOut, printed.join('\n'));
    console.log(`\nwrote the bench region of ${markdownOut}`);
  }
} finally {
  await browser.close();
  await new Promise<void>((r) => server.httpServer.close(() => r()));
  await stopXvfb();
}

/**
 * What a viewer shows: each library 4× multisampled with the key light's shadows on the model
 * and the ground (tests/bench/picture.ts), frames alternating, against the target.
 */
async function pictureSection(
  page: import('playwright').Page,
  plain: { name: string; figures: Figures; three: Figures }[],
): Promise<{ name: string; valo: PictureFigures; three: PictureFigures }[]> {
  const out = (await page.evaluate(
    ({ specs, config }) =>
      (window as unknown as { benchPicture: { run: (s: unknown, c: unknown) => Promise<unknown> } }).benchPicture.run(
        specs,
        config,
      ),
    { specs, config },
  )) as { scenes: { name: string; valo: PictureFigures; three: PictureFigures }[] };
  const rows = ['| scene | figure | valo | three.js | ratio | target |', '|---|---|---|---|---|---|'];
  for (const [i, s] of out.scenes.entries()) {
    const ratio = s.valo.pictureMs / s.three.pictureMs;
    const p = plain[i]!;
    const vertexBound = s.name.startsWith(VERTEX_BOUND);
    const target = vertexBound ? p.figures.frameMs / p.three.frameMs : PICTURE_TARGET;
    const label = vertexBound ? `at most its plain ${target.toFixed(2)}` : `at most ${target}`;
    rows.push(
      `| ${s.name} | frameMs, 4× MSAA and shadows (${s.valo.pictureMin.toFixed(1)}–${s.valo.pictureMax.toFixed(1)} \\| ${s.three.pictureMin.toFixed(1)}–${s.three.pictureMax.toFixed(1)}) | ${s.valo.pictureMs.toFixed(1)} ms | ${s.three.pictureMs.toFixed(1)} ms | ${ratio.toFixed(2)} | ${label}: ${ratio <= target ? 'met' : `missed by ${(ratio - target).toFixed(2)}`} |`,
    );
  }
  say(
    `
the picture: valo (antialias, shadows, a shadow catcher) vs three.js (antialias: true, PCFShadowMap, a ShadowMaterial ground), 1024² shadow maps, ${config.width}x${config.height}, ${config.frames * config.rounds} frames alternating after ${config.warmup} warm-up
`,
  );
  say(rows.join('\n'));
  return out.scenes;
}

/** FBX 6.x files as they are, against the same scenes' 7.x rewrites, in this process (tests/bench/upgrade.ts). */
async function upgradeSection() {
  const { loadInProcess } = (await import(join(ROOT, 'dist/fbx.js'))) as { loadInProcess: Load };
  const libDir = mkdtempSync(join(tmpdir(), 'valo-bench-upgrade-'));
  await build({
    configFile: false,
    logLevel: 'silent',
    resolve: { alias: VALO_ALIASES },
    build: {
      outDir: libDir,
      emptyOutDir: true,
      lib: { entry: join(ROOT, 'tests/bench/upgrade-entry.ts'), formats: ['es'], fileName: 'upgrade' },
    },
  });
  const lib = (await import(join(libDir, 'upgrade.js'))) as TreeLib;
  const rows = await measureUpgrade(CORPUS, smoke ? 1 : 3, loadInProcess, lib);
  say(
    '\nFBX 6.x: each valid 6.x corpus file loaded as it is (upgraded to 7.x structure by the preflight) against the same scene written as FBX 7.4 in its own format (binary or ASCII), by the built loadInProcess in Node, medians of 3 alternating rounds\n',
  );
  say(upgradeTable(rows));
  return rows;
}

/**
 * A clip playing: Samba Dancing's dance, one copy and 20 (each at its own time), valo's
 * AnimationPlayer against three.js's AnimationMixer with SkinnedMesh in the same page; then
 * each library's longest main-thread task while it plays on requestAnimationFrame.
 */
async function animationSection(page: import('playwright').Page) {
  const path = 'threejs-via-cx20/Samba Dancing.fbx';
  if (!existsSync(join(CORPUS, path))) {
    say(`\nanimation: ${path} is not in ../shared/corpus; skipped.`);
    return undefined;
  }
  const url = `/__corpus/${path.split('/').map(encodeURIComponent).join('/')}`;
  const runs: { copies: number; target: number; valo: AnimFigures; valoCpu: AnimFigures; three: AnimFigures }[] = [];
  for (const [copies, target] of smoke
    ? [[1, 0.6]]
    : [
        [1, 0.6],
        [20, 0.5],
      ]) {
    const c = { ...config, frames: smoke ? 1 : Math.max(6, Math.round(config.frames / 2)), rounds: 1 };
    const r = (await page.evaluate(
      ({ url, copies, c }) =>
        (
          window as unknown as {
            benchAnimation: { playing: (u: string, k: string, n: number, c: unknown) => Promise<unknown> };
          }
        ).benchAnimation.playing(url, 'mixamo.com', copies, c),
      { url, copies: copies!, c },
    )) as { valo: AnimFigures; valoCpu: AnimFigures; three: AnimFigures };
    runs.push({ copies: copies!, target: target!, ...r });
  }
  const rows = ['| scene | figure | valo | three.js | ratio | target |', '|---|---|---|---|---|---|'];
  for (const r of runs) {
    const name = r.copies === 1 ? 'Samba Dancing playing' : `${r.copies} copies of Samba Dancing, each at its own time`;
    for (const v of [r.valo, r.valoCpu]) {
      const ratio = v.frameMs / r.three.frameMs;
      const path = v.skinning === 'cpu' ? 'CPU skinning' : 'GPU skinning';
      rows.push(
        `| ${name} | frameMs, ${path} (${v.frameMin.toFixed(1)}–${v.frameMax.toFixed(1)} \\| ${r.three.frameMin.toFixed(1)}–${r.three.frameMax.toFixed(1)}) | ${v.frameMs.toFixed(1)} ms | ${r.three.frameMs.toFixed(1)} ms | ${ratio.toFixed(2)} | at most ${r.target}: ${ratio <= r.target ? 'met' : `missed by ${(ratio - r.target).toFixed(2)}`} |`,
        `| ${name} | longestTaskMs while playing, ${path} | ${v.longestTaskMs.toFixed(1)} ms | ${r.three.longestTaskMs.toFixed(1)} ms | ${(v.longestTaskMs / r.three.longestTaskMs).toFixed(2)} | under 16 ms: ${v.longestTaskMs < 16 ? 'met' : 'missed'} |`,
      );
    }
  }
  say(
    `\nanimation: the clip "mixamo.com" playing, every copy advanced 1/30 s a frame, ${config.width}x${config.height}, Chromium on SwiftShader\n`,
  );
  say(rows.join('\n'));
  return runs;
}

/**
 * Emulated tessellation throughput in generated triangles per second: the CPU generator
 * and the transform-feedback path in this Chromium, beside the desktop twin's hardware
 * path (valo-tess-bench on llvmpipe) on the same machine, with the same patches and level.
 */
async function tessellationSection(page: import('playwright').Page) {
  const tc: TessBenchConfig = smoke
    ? { patches: 16, level: 2, frames: 1, warmup: 0 }
    : { patches: 1024, level: 16, frames: 10, warmup: 2 };
  const web = (await page.evaluate(
    (c) => (window as unknown as { bench: { tessellation: (c: unknown) => Promise<unknown> } }).bench.tessellation(c),
    tc,
  )) as {
    cpu: TessFigure;
    transformFeedback: TessFigure;
    device: string;
  };
  let hardware: (TessFigure & { device: string }) | { error: string };
  try {
    buildNative();
    const r = runCommand(
      join(NATIVE_BUILD, 'valo-tess-bench'),
      ['--patches', String(tc.patches), '--level', String(tc.level), '--frames', String(tc.frames)],
      600_000,
    );
    if (r.status !== 0) throw new Error(r.stderr.trim() || `exit ${r.status}`);
    hardware = JSON.parse(r.stdout.trim().split('\n').pop()!) as TessFigure & { device: string };
  } catch (e) {
    hardware = { error: (e as Error).message.split('\n')[0]! };
  }
  const hw = 'error' in hardware ? undefined : hardware;
  const row = (path: string, f: TessFigure | undefined, where: string) =>
    f
      ? `| ${path} | ${f.trianglesPerFrame} | ${f.ms.median.toFixed(1)} ms (${f.ms.min.toFixed(1)}–${f.ms.max.toFixed(1)}) | ${Math.round(f.trianglesPerSecond).toLocaleString('en')} | ${hw ? (f.trianglesPerSecond / hw.trianglesPerSecond).toFixed(2) : '–'} | ${where} |`
      : `| ${path} | – | – | – | – | ${where} |`;
  say(
    `\ntessellation throughput: ${tc.patches} triangle patches at level ${tc.level}, equal spacing, ${tc.frames} frames after ${tc.warmup} warm-up; ratio against the hardware path\n`,
  );
  say(
    [
      '| path | triangles a frame | time a frame | triangles / s | ratio | where |',
      '|---|---|---|---|---|---|',
      row('CPU generator (uncached)', web.cpu, 'Chromium main thread'),
      row('transform feedback (emulated stages)', web.transformFeedback, `Chromium, ${web.device}`),
      row(
        'hardware (desktop twin)',
        hw,
        hw ? `valo-tess-bench, ${hw.device}` : `not available: ${'error' in hardware ? hardware.error : ''}`,
      ),
    ].join('\n'),
  );
  return { patches: tc.patches, level: tc.level, cpu: web.cpu, transformFeedback: web.transformFeedback, hardware };
}

function pick(f: Figures) {
  return {
    frameMs: f.frameMs,
    frameMin: f.frameMin,
    frameMax: f.frameMax,
    orbitMs: f.orbitMs,
    loadMs: f.loadMs,
    gpuBytes: f.gpuBytes,
    drawCalls: f.drawCalls,
    stateChanges: f.stateChanges,
    longestTaskMs: f.longestTaskMs,
    ...(f.floorMs !== undefined ? { floorMs: f.floorMs } : {}),
    ...(f.gpuBytesCompressed !== undefined ? { gpuBytesCompressed: f.gpuBytesCompressed } : {}),
  };
}

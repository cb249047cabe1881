// The `valo` command: `valo inspect` runs in Node; `valo render` drives the viewer page in
// headless Chromium, or with --engine gl draws in this process on headless-gl. Exit codes: 0 ok, 1 the model could not be loaded, 2 bad usage.
import { existsSync, mkdirSync, readFileSync, statSync } from 'node:fs';
import { isOneOf, writeFileAtomicSync } from '../node/write-file.js';
import { dirname, isAbsolute, join, resolve, sep } from 'node:path';
import { ValoError } from '../errors.js';
import { LIMIT_NAMES, type Limits } from '../limits.js';
import { UsageError, parseArgs } from './args.js';
import { formatSummary, inspectFile } from './inspect.js';
import { preflight } from '../fbx/preflight.js';
import { nameOutputs, renderAll, type RenderTask } from './render.js';

const HELP = `valo: a real-time renderer for FBX scenes

Usage:
  valo render <file.fbx…> -o out.png        the files as one scene, one PNG
  valo render <file.fbx…> --out-dir shots/  one PNG per file, and shots/summary.json
  valo render --jobs jobs.json [--out-dir shots/]
              a JSON list of renders: [{ "file": "a.fbx", "out": "a.png", "size": "640x480",
              "camera": "…", "mode": "…", "clip": "Walk", "time": 1.5, "background": "#…", "grid": true }, …]
  valo render <file.fbx> --frames 0:48:2 -o out-%04d.png
              frames 0 to 48, every second one, of the clip at the file's frame rate
    [--size 800x600] [--camera px,py,pz,tx,ty,tz,fov]
    [--clip name] [--time seconds]   the scene posed by the animation player: that clip (the
                               file's active one by default) that many seconds from its start
    [--mode three|phong|gouraud|blinn|unlit|normals|uv|wireframe] [--background #rrggbb] [--grid]
    [--no-antialias]           frames without 4x multisample antialiasing (on by default)
    [--shadows]                the key light casts shadows, onto the model and the ground
    [--engine chromium|gl]     gl: headless-gl in this process, no browser (npm install gl;
                               under xvfb-run -a on Linux; no stage files; see docs/node.md)
    [--core ts|wasm] [--gpu]   the machine's GPU instead of SwiftShader (frames then vary by device)
    [--compress-textures]      colour maps block-compressed, S3TC or ETC2 (lossy; see docs/api.md)
    [--shaders a.vert,a.tesc,a.tese,a.geom,a.frag]   your own stage files in place of the mode's
    [--summary file.json]
    [--limit name=value,…]     raise (or lower) a budget on what a file may ask for: inputBytes,
                               inflatedBytes, zipEntries, zipRatio, vertices, triangles,
                               subdivisionFaces, nurbsSamples, texturePixels, textureBytes
                               (docs/reliability.md); also for convert and inspect
    [--timeout seconds]        stop a load that runs longer (default 120); also for convert
                               and inspect
      Renders through the viewer page in one headless Chromium session (textures beside the
      files are found). Chromium is VALO_CHROMIUM, else a Chrome or Chromium on this machine,
      else one from npx @puppeteer/browsers install chrome-headless-shell@stable. Without
      --camera the scene is framed as the viewer frames it.
  valo convert <file.fbx> -o out.valo
      Converts the file (textures beside it included) to a .valo scene, which valo's
      TypeScript and C++ cores load without parsing (native/FORMAT.md).
  valo inspect <file.fbx> [--json] [--clip name] [--time seconds]
      Prints the file's diagnostics and a summary of its scene, without a browser; with
      --clip or --time, its bounds are those of that pose.
  valo --help

Exit codes: 0 ok, 1 a model could not be loaded or rendered, 2 bad usage.`;

const MODES = ['three', 'phong', 'gouraud', 'blinn', 'unlit', 'normals', 'uv', 'wireframe'];

async function main(argv: string[]): Promise<number> {
  const [command, ...rest] = argv;
  if (!command || command === '--help' || command === '-h' || command === 'help') {
    console.log(HELP);
    return command ? 0 : 2;
  }
  if (command === 'inspect') {
    const { positional, flags } = parseArgs(rest, {
      '--json': 'flag',
      '--clip': 'value',
      '--time': 'value',
      '--limit': 'value',
      '--timeout': 'value',
      '--help': 'flag',
    });
    if (flags.has('--help')) return (console.log(HELP), 0);
    if (positional.length !== 1) throw new UsageError('inspect takes one file: valo inspect <file.fbx> [--json]');
    const file = inputFile(positional[0]!);
    const clip = flags.get('--clip');
    const time = flags.get('--time');
    const seconds = typeof time === 'string' ? Number(time) : undefined;
    if (seconds !== undefined && (!Number.isFinite(seconds) || seconds < 0))
      throw new UsageError("--time is seconds from the clip's start, 0 or more");
    const pose =
      typeof clip === 'string' || seconds !== undefined
        ? { ...(typeof clip === 'string' ? { clip } : {}), ...(seconds !== undefined ? { time: seconds } : {}) }
        : undefined;
    const { summary } = await inspectFile(file, pose, loadFlags(flags));
    console.log(flags.has('--json') ? JSON.stringify(summary, null, 2) : formatSummary(summary));
    return 0;
  }
  if (command === 'render') {
    const { positional, flags } = parseArgs(
      rest,
      {
        '-o': 'value',
        '--out-dir': 'value',
        '--jobs': 'value',
        '--summary': 'value',
        '--size': 'value',
        '--camera': 'value',
        '--mode': 'value',
        '--background': 'value',
        '--time': 'value',
        '--clip': 'value',
        '--frames': 'value',
        '--grid': 'flag',
        '--no-antialias': 'flag',
        '--shadows': 'flag',
        '--gpu': 'flag',
        '--compress-textures': 'flag',
        '--core': 'value',
        '--engine': 'value',
        '--shaders': 'value',
        '--limit': 'value',
        '--timeout': 'value',
        '--help': 'flag',
      },
      { '--out': '-o', '--output': '-o' },
    );
    if (flags.has('--help')) return (console.log(HELP), 0);
    const str = (name: string) => {
      const v = flags.get(name);
      return typeof v === 'string' ? v : undefined;
    };
    const jobsFile = str('--jobs');
    if (!positional.length && !jobsFile)
      throw new UsageError('render needs at least one .fbx file, or --jobs jobs.json');
    for (const f of positional) inputFile(f);
    const out = str('-o');
    const outDir = str('--out-dir');
    if (out && (outDir || jobsFile))
      throw new UsageError('-o names one PNG; --out-dir and --jobs write one per render');
    if (!out && !outDir && !jobsFile) throw new UsageError('render needs -o out.png, or --out-dir shots/');
    const defaults = jobSettings(
      {
        size: str('--size'),
        camera: str('--camera'),
        mode: str('--mode'),
        background: str('--background'),
        time: str('--time'),
        clip: str('--clip'),
        grid: flags.has('--grid') || undefined,
        antialias: flags.has('--no-antialias') ? false : undefined,
        shadows: flags.has('--shadows') || undefined,
      },
      '',
    );
    const frames = str('--frames');
    const core = str('--core') ?? 'ts';
    if (core !== 'ts' && core !== 'wasm') throw new UsageError('--core is ts or wasm');
    const engine = str('--engine') ?? 'chromium';
    if (engine !== 'chromium' && engine !== 'gl') throw new UsageError('--engine is chromium or gl');
    if (engine === 'gl' && core === 'wasm') throw new UsageError('--core wasm runs in the chromium engine, not in gl');
    const shaderFiles = stageFiles(str('--shaders'), core);
    const tasks: RenderTask[] = [];
    const { limits, timeoutMs } = loadFlags(flags);
    const base = {
      ...defaults,
      ...(shaderFiles.length ? { shaders: shaderFiles } : {}),
      ...(limits ? { limits } : {}),
    };
    if (frames !== undefined) {
      if (!out || !/%0?\d*d/.test(out))
        throw new UsageError('--frames writes a sequence: give -o a pattern such as out-%04d.png');
      tasks.push(...frameTasks(frames, positional, out, base));
    } else if (out) tasks.push({ ...base, paths: positional, out });
    else if (outDir) for (const f of positional) tasks.push({ ...base, paths: [f], out: '' });
    const folder = outDir ?? (jobsFile ? dirname(jobsFile) : '.');
    if (jobsFile) tasks.push(...readJobs(jobsFile, base, folder));
    const named = nameOutputs(tasks, folder);
    const summaryFile = str('--summary') ?? (out ? undefined : join(folder, 'summary.json'));
    const inputs = [...named.flatMap((t) => t.paths ?? []), ...(jobsFile ? [jobsFile] : []), ...shaderFiles];
    for (const o of [...named.map((t) => t.out), ...(summaryFile ? [summaryFile] : [])])
      if (isOneOf(o, inputs))
        throw new UsageError(`${o} is one of the render's own inputs; valo will not write over it`);
    const summary = await renderAll(
      named,
      {
        engine,
        core,
        compressTextures: flags.has('--compress-textures'),
        gpu: flags.has('--gpu'),
        ...(timeoutMs !== undefined ? { timeoutMs } : {}),
      },
      (r) => (r.ok ? console.log(`${r.out}: ${r.ms} ms`) : console.error(`valo: ${r.error}`)),
    );
    if (summaryFile) {
      mkdirSync(dirname(resolve(summaryFile)), { recursive: true });
      writeFileAtomicSync(summaryFile, `${JSON.stringify(summary, null, 2)}\n`);
    }
    if (tasks.length > 1)
      console.log(
        `${summary.ok} of ${tasks.length} rendered in ${(summary.totalMs / 1000).toFixed(1)} s${summaryFile ? `; ${summaryFile}` : ''}`,
      );
    return summary.failed ? 1 : 0;
  }
  if (command === 'convert') {
    const { positional, flags } = parseArgs(
      rest,
      { '-o': 'value', '--limit': 'value', '--timeout': 'value', '--help': 'flag' },
      { '--out': '-o', '--output': '-o' },
    );
    if (flags.has('--help')) return (console.log(HELP), 0);
    if (positional.length !== 1) throw new UsageError('convert takes one file: valo convert <file.fbx> -o out.valo');
    const out = flags.get('-o');
    if (typeof out !== 'string') throw new UsageError('convert needs -o out.valo');
    const input = inputFile(positional[0]!);
    if (isOneOf(out, [input])) throw new UsageError(`${out} is the model being converted; valo will not write over it`);
    const { convertFile } = await import('./convert.js');
    const { result, bytes } = await convertFile(input, out, loadFlags(flags));
    for (const e of result.diagnostics.entries) if (e.level !== 'info') console.error(`valo: ${e.level}: ${e.message}`);
    console.log(`${out}: ${(bytes / 1048576).toFixed(2)} MiB`);
    return 0;
  }
  throw new UsageError(`unknown command ${command}; try valo --help`);
}

/** --limit and --timeout: what a load may ask for, and for how long it may run. */
function loadFlags(flags: Map<string, string | true>): { limits?: Partial<Limits>; timeoutMs?: number } {
  const limits = limitFlags(flags.get('--limit'));
  const timeout = flags.get('--timeout');
  const seconds = typeof timeout === 'string' ? Number(timeout) : undefined;
  if (seconds !== undefined && !(seconds > 0 && Number.isFinite(seconds)))
    throw new UsageError('--timeout is the seconds a load may take, more than 0');
  return { ...(limits ? { limits } : {}), ...(seconds !== undefined ? { timeoutMs: seconds * 1000 } : {}) };
}

/** --limit name=value,…: budgets over the defaults (src/limits.ts). */
function limitFlags(flag: string | true | undefined): Partial<Limits> | undefined {
  if (typeof flag !== 'string') return undefined;
  const out: Partial<Limits> = {};
  for (const part of flag.split(',')) {
    const [name, value] = part.split('=');
    if (!name || !(LIMIT_NAMES as string[]).includes(name))
      throw new UsageError(`--limit takes name=value, where name is one of ${LIMIT_NAMES.join(', ')}`);
    const n = Number(value);
    if (!(n > 0) || !Number.isFinite(n)) throw new UsageError(`--limit ${name}= needs a positive number`);
    out[name as keyof Limits] = n;
  }
  return out;
}

/** A model named on the command line: an existing file, not a folder. */
function inputFile(path: string): string {
  if (!existsSync(path)) throw new UsageError(`${path}: no such file`);
  if (!statSync(path).isFile())
    throw new UsageError(`${path}: a folder, not a model file; name the .fbx or .valo file inside it`);
  return path;
}

/**
 * A job's "out", which an untrusted list must not aim outside the output folder: relative,
 * and inside `dir` once resolved.
 */
function jobOut(out: string, dir: string, where: string): string {
  const root = resolve(dir);
  const path = resolve(root, out);
  if (isAbsolute(out) || (path !== root && !path.startsWith(root + sep)) || path === root)
    throw new UsageError(`${where}: "out" must be a file inside ${dir} (a relative path without ..), not ${out}`);
  return path;
}

interface Settings {
  size?: string | undefined;
  camera?: string | undefined;
  mode?: string | undefined;
  background?: string | undefined;
  time?: string | number | undefined;
  clip?: string | undefined;
  grid?: boolean | undefined;
  antialias?: boolean | undefined;
  shadows?: boolean | undefined;
}

/** Checks a render's settings (flags, or a job of --jobs, named by `where`), as the page wants them. */
function jobSettings(s: Settings, where: string): Omit<RenderTask, 'out'> {
  const at = where ? `${where}: ` : '';
  const size = /^(\d{1,5})x(\d{1,5})$/.exec(s.size ?? '800x600');
  if (!size || +size[1]! < 1 || +size[2]! < 1 || +size[1]! > 8192 || +size[2]! > 8192)
    throw new UsageError(`${at}size is WIDTHxHEIGHT, for example 800x600`);
  if (
    s.camera !== undefined &&
    (s.camera.split(',').length !== 7 ||
      !s.camera.split(',').every((v) => v.trim() !== '' && Number.isFinite(Number(v))))
  )
    throw new UsageError(`${at}camera is px,py,pz,tx,ty,tz,fov (seven numbers)`);
  if (s.mode !== undefined && !MODES.includes(s.mode)) throw new UsageError(`${at}mode is one of ${MODES.join(', ')}`);
  if (s.background !== undefined && !/^#?[0-9a-f]{6}$/i.test(s.background))
    throw new UsageError(`${at}background is a colour like #202428`);
  const time = s.time === undefined ? undefined : Number(s.time);
  if (time !== undefined && (!Number.isFinite(time) || time < 0))
    throw new UsageError(`${at}time is seconds from the clip's start, 0 or more`);
  if (s.clip !== undefined && (typeof s.clip !== 'string' || !s.clip))
    throw new UsageError(`${at}clip is the name of an animation clip`);
  return {
    width: +size[1]!,
    height: +size[2]!,
    ...(s.camera !== undefined ? { camera: s.camera } : {}),
    ...(s.mode !== undefined ? { mode: s.mode } : {}),
    ...(s.background !== undefined
      ? { background: s.background.startsWith('#') ? s.background : `#${s.background}` }
      : {}),
    ...(time !== undefined ? { time } : {}),
    ...(s.clip !== undefined ? { clip: s.clip } : {}),
    ...(s.grid ? { grid: true } : {}),
    ...(s.antialias !== undefined ? { antialias: s.antialias } : {}),
    ...(s.shadows !== undefined ? { shadows: s.shadows } : {}),
  };
}

/**
 * --frames START:END:STEP: frames of the clip at the first file's frame rate (its time mode),
 * each to the -o pattern with its frame number (out-%04d.png), all in one browser session.
 */
function frameTasks(
  spec: string,
  paths: string[],
  pattern: string,
  base: Omit<RenderTask, 'out' | 'paths'>,
): RenderTask[] {
  const m = /^(\d+):(\d+)(?::(\d+))?$/.exec(spec);
  if (!m) throw new UsageError('--frames is START:END or START:END:STEP, in frames (0:48:2)');
  const [start, end, step] = [Number(m[1]), Number(m[2]), Number(m[3] ?? 1)];
  if (end < start || step < 1) throw new UsageError('--frames runs from START up to END by a STEP of 1 or more');
  if ((end - start) / step + 1 > 100_000) throw new UsageError('--frames asks for more than 100000 frames');
  const info = fileClips(paths[0]!);
  const clip =
    base.clip !== undefined
      ? (info.clips.find((c) => c.name === base.clip) ?? info.clips.find((c) => c.name.includes(base.clip!)))
      : (info.clips.find((c) => c.name === info.activeClip) ?? info.clips[0]);
  if (!clip)
    throw new ValoError(
      'ANIMATION_CLIP',
      info.clips.length
        ? `${paths[0]}: no clip named "${base.clip}"; its clips are ${info.clips.map((c) => `"${c.name}"`).join(', ')}`
        : `${paths[0]}: the file has no animation clips to render frames of`,
    );
  const tasks: RenderTask[] = [];
  for (let f = start; f <= end; f += step)
    tasks.push({
      ...base,
      clip: clip.name,
      time: f / clip.frameRate,
      paths,
      out: pattern.replace(/%(0?)(\d*)d/, (_, zero: string, width: string) =>
        String(f).padStart(Number(width || 0), zero ? '0' : ' '),
      ),
    });
  return tasks;
}

/** --shaders: existing files whose extensions name their stages. */
function stageFiles(list: string | undefined, core: string): string[] {
  const files = list !== undefined ? list.split(',') : [];
  if (files.some((f) => !f))
    throw new UsageError('--shaders is a comma-separated list of stage files, for example a.vert,a.tesc,a.tese,a.frag');
  for (const f of files) {
    if (!existsSync(f)) throw new UsageError(`${f}: no such file`);
    if (!/\.(vert|vs|frag|fs|tesc|tcs|tese|tes|geom|gs)$/i.test(f))
      throw new UsageError(`${f}: the extension must name the stage (.vert, .tesc, .tese, .geom or .frag)`);
  }
  if (files.length && core === 'wasm')
    throw new UsageError(
      '--shaders runs on the TS core; the wasm build links only .vert and .frag (use valo-native-render --shaders for the C++ twin)',
    );
  return files;
}

/**
 * --jobs: a JSON list of renders, each `{ "files": [...] | "file": "a.fbx", "out"?, "size"?,
 * "camera"?, "mode"?, "time"?, "background"?, "grid"? }`. Paths are relative to the list's
 * folder; flags give the defaults.
 */
function readJobs(file: string, defaults: Omit<RenderTask, 'out' | 'paths'>, outDir: string): RenderTask[] {
  if (!existsSync(file)) throw new UsageError(`${file}: no such file`);
  let list: unknown;
  try {
    list = JSON.parse(readFileSync(file, 'utf8'));
  } catch (e) {
    throw new UsageError(`${file}: not JSON (${(e as Error).message})`);
  }
  if (!Array.isArray(list)) throw new UsageError(`${file}: a list of jobs, [{ "file": "a.fbx" }, …], was expected`);
  const here = dirname(resolve(file));
  const tasks: RenderTask[] = [];
  list.forEach((job: unknown, i) => {
    const where = `${file} job ${i + 1}`;
    if (typeof job !== 'object' || job === null || Array.isArray(job)) throw new UsageError(`${where}: not an object`);
    const j = job as Record<string, unknown>;
    const known = ['file', 'files', 'out', 'size', 'camera', 'mode', 'clip', 'time', 'background', 'grid'];
    const unknown = Object.keys(j).find((k) => !known.includes(k));
    if (unknown) throw new UsageError(`${where}: unknown field "${unknown}"; the fields are ${known.join(', ')}`);
    const files = j.files ?? (j.file !== undefined ? [j.file] : undefined);
    if (!Array.isArray(files) || !files.length || !files.every((f): f is string => typeof f === 'string' && f !== ''))
      throw new UsageError(`${where}: "file" (a path) or "files" (a list of paths) is needed`);
    const absolute = files.map((f) => resolve(here, f));
    for (const [k, f] of absolute.entries()) {
      if (!existsSync(f)) throw new UsageError(`${where}: ${files[k]}: no such file`);
      if (!statSync(f).isFile()) throw new UsageError(`${where}: ${files[k]}: a folder, not a model file`);
    }
    for (const k of ['out', 'size', 'camera', 'mode', 'clip', 'background'])
      if (j[k] !== undefined && typeof j[k] !== 'string') throw new UsageError(`${where}: "${k}" is a string`);
    if (j.time !== undefined && typeof j.time !== 'number')
      throw new UsageError(`${where}: "time" is a number of seconds`);
    if (j.grid !== undefined && typeof j.grid !== 'boolean') throw new UsageError(`${where}: "grid" is true or false`);
    for (const k of ['antialias', 'shadows'])
      if (j[k] !== undefined && typeof j[k] !== 'boolean') throw new UsageError(`${where}: "${k}" is true or false`);
    const settings = jobSettings(
      {
        size: (j.size as string | undefined) ?? `${defaults.width}x${defaults.height}`,
        camera: (j.camera as string | undefined) ?? defaults.camera,
        mode: (j.mode as string | undefined) ?? defaults.mode,
        background: (j.background as string | undefined) ?? defaults.background,
        time: (j.time as number | undefined) ?? defaults.time,
        clip: (j.clip as string | undefined) ?? defaults.clip,
        grid: (j.grid as boolean | undefined) ?? defaults.grid,
        antialias: (j.antialias as boolean | undefined) ?? defaults.antialias,
        shadows: (j.shadows as boolean | undefined) ?? defaults.shadows,
      },
      where,
    );
    tasks.push({
      ...defaults,
      ...settings,
      paths: absolute,
      // Jobs without an "out" are named after their first file (nameOutputs).
      out: typeof j.out === 'string' ? jobOut(j.out, outDir, where) : '',
    });
  });
  return tasks;
}

/** A file's clips and its active one, from the preflight alone (no FBXLoader). */
function fileClips(path: string): { clips: { name: string; frameRate: number }[]; activeClip?: string } {
  if (!/\.fbx$/i.test(path)) return { clips: [] };
  const info = preflight(new Uint8Array(readFileSync(path)), path).info;
  return { clips: info.clips, ...(info.activeClip ? { activeClip: info.activeClip } : {}) };
}

main(process.argv.slice(2)).then(
  (code) => process.exit(code),
  (e: unknown) => {
    if (e instanceof UsageError) {
      console.error(`valo: ${e.message}`);
      process.exit(2);
    }
    if (e instanceof ValoError) {
      console.error(`valo: ${e.message}`);
      process.exit(1);
    }
    console.error(`valo: unexpected failure: ${e instanceof Error ? e.stack : String(e)}`);
    process.exit(1);
  },
);

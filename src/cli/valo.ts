// The `valo` command: `valo inspect` runs in Node; `valo render` drives the viewer page in
// headless Chromium. Exit codes: 0 ok, 1 the model could not be loaded, 2 bad usage.
import { existsSync } from 'node:fs';
import { ValoError } from '../errors.js';
import { UsageError, parseArgs } from './args.js';
import { formatSummary, inspectFile } from './inspect.js';

const HELP = `valo: a real-time renderer for FBX scenes

Usage:
  valo render <file.fbx…> -o out.png [--size 800x600] [--camera px,py,pz,tx,ty,tz,fov]
              [--mode phong|gouraud|blinn|unlit|normals|uv|wireframe] [--background #rrggbb] [--grid] [--core ts|wasm]
              [--compress-textures]   colour maps block-compressed, S3TC or ETC2 (lossy; see docs/api.md)
              [--shaders a.vert,a.tesc,a.tese,a.geom,a.frag]   your own stage files in place of the mode's
      Renders the files (textures beside them are found) through the viewer in headless
      Chromium. Without --camera the scene is framed as the viewer frames it.
  valo convert <file.fbx> -o out.valo
      Converts the file (textures beside it included) to a .valo scene, which valo's
      TypeScript and C++ cores load without parsing (native/FORMAT.md).
  valo inspect <file.fbx> [--json]
      Prints the file's diagnostics and a summary of its scene, without a browser.
  valo --help

Exit codes: 0 ok, 1 the model could not be loaded, 2 bad usage.`;

const MODES = ['phong', 'gouraud', 'blinn', 'unlit', 'normals', 'uv', 'wireframe'];

async function main(argv: string[]): Promise<number> {
  const [command, ...rest] = argv;
  if (!command || command === '--help' || command === '-h' || command === 'help') {
    console.log(HELP);
    return command ? 0 : 2;
  }
  if (command === 'inspect') {
    const { positional, flags } = parseArgs(rest, { '--json': 'flag', '--help': 'flag' });
    if (flags.has('--help')) return (console.log(HELP), 0);
    if (positional.length !== 1) throw new UsageError('inspect takes one file: valo inspect <file.fbx> [--json]');
    const file = positional[0]!;
    if (!existsSync(file)) throw new UsageError(`${file}: no such file`);
    const { summary } = await inspectFile(file);
    console.log(flags.has('--json') ? JSON.stringify(summary, null, 2) : formatSummary(summary));
    return 0;
  }
  if (command === 'render') {
    const { positional, flags } = parseArgs(
      rest,
      {
        '-o': 'value',
        '--size': 'value',
        '--camera': 'value',
        '--mode': 'value',
        '--background': 'value',
        '--grid': 'flag',
        '--compress-textures': 'flag',
        '--core': 'value',
        '--shaders': 'value',
        '--help': 'flag',
      },
      { '--out': '-o', '--output': '-o' },
    );
    if (flags.has('--help')) return (console.log(HELP), 0);
    if (!positional.length) throw new UsageError('render needs at least one .fbx file');
    for (const f of positional) if (!existsSync(f)) throw new UsageError(`${f}: no such file`);
    const out = flags.get('-o');
    if (typeof out !== 'string') throw new UsageError('render needs -o out.png');
    const size = /^(\d{1,5})x(\d{1,5})$/.exec(String(flags.get('--size') ?? '800x600'));
    if (!size || +size[1]! < 1 || +size[2]! < 1 || +size[1]! > 8192 || +size[2]! > 8192)
      throw new UsageError('--size is WIDTHxHEIGHT, for example 800x600');
    const camera = flags.get('--camera');
    if (
      camera !== undefined &&
      (typeof camera !== 'string' ||
        camera.split(',').length !== 7 ||
        !camera.split(',').every((v) => Number.isFinite(Number(v))))
    ) {
      throw new UsageError('--camera is px,py,pz,tx,ty,tz,fov (seven numbers)');
    }
    const mode = flags.get('--mode');
    if (mode !== undefined && !MODES.includes(String(mode)))
      throw new UsageError(`--mode is one of ${MODES.join(', ')}`);
    const background = flags.get('--background');
    if (background !== undefined && !/^#?[0-9a-f]{6}$/i.test(String(background)))
      throw new UsageError('--background is a colour like #202428');
    const core = flags.get('--core') ?? 'ts';
    if (core !== 'ts' && core !== 'wasm') throw new UsageError('--core is ts or wasm');
    const shaders = flags.get('--shaders');
    const shaderFiles = typeof shaders === 'string' ? shaders.split(',') : [];
    if (shaderFiles.some((f) => !f))
      throw new UsageError(
        '--shaders is a comma-separated list of stage files, for example a.vert,a.tesc,a.tese,a.frag',
      );
    for (const f of shaderFiles) {
      if (!existsSync(f)) throw new UsageError(`${f}: no such file`);
      if (!/\.(vert|vs|frag|fs|tesc|tcs|tese|tes|geom|gs)$/i.test(f))
        throw new UsageError(`${f}: the extension must name the stage (.vert, .tesc, .tese, .geom or .frag)`);
    }
    if (shaderFiles.length && core === 'wasm')
      throw new UsageError(
        '--shaders runs on the TS core; the wasm build links only .vert and .frag (use valo-native-render --shaders for the C++ twin)',
      );
    const { render, RenderLoadError } = await import('./render.js');
    try {
      await render({
        files: positional,
        out,
        width: +size[1]!,
        height: +size[2]!,
        ...(typeof camera === 'string' ? { camera } : {}),
        ...(typeof mode === 'string' ? { mode } : {}),
        ...(shaderFiles.length ? { shaders: shaderFiles } : {}),
        ...(typeof background === 'string'
          ? { background: background.startsWith('#') ? background : `#${background}` }
          : {}),
        grid: flags.has('--grid'),
        compressTextures: flags.has('--compress-textures'),
        core,
      });
    } catch (e) {
      if (e instanceof RenderLoadError) {
        console.error(`valo: ${e.message}`);
        return 1;
      }
      throw e;
    }
    return 0;
  }
  if (command === 'convert') {
    const { positional, flags } = parseArgs(
      rest,
      { '-o': 'value', '--help': 'flag' },
      { '--out': '-o', '--output': '-o' },
    );
    if (flags.has('--help')) return (console.log(HELP), 0);
    if (positional.length !== 1) throw new UsageError('convert takes one file: valo convert <file.fbx> -o out.valo');
    const out = flags.get('-o');
    if (typeof out !== 'string') throw new UsageError('convert needs -o out.valo');
    if (!existsSync(positional[0]!)) throw new UsageError(`${positional[0]}: no such file`);
    const { convertFile } = await import('./convert.js');
    const { result, bytes } = await convertFile(positional[0]!, out);
    for (const e of result.diagnostics.entries) if (e.level !== 'info') console.error(`valo: ${e.level}: ${e.message}`);
    console.log(`${out}: ${(bytes / 1048576).toFixed(2)} MiB`);
    return 0;
  }
  throw new UsageError(`unknown command ${command}; try valo --help`);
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

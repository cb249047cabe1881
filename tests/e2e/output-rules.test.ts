// The output rules of docs/reliability.md, "Outputs", held where users meet them: the
// command line and the twin's renderer. A write that fails part way (here a file-size limit,
// prlimit --fsize, standing in for a full disk) leaves the old file whole and no temporary
// file behind; no command writes over its own input; a jobs list writes only inside its
// output folder.
import { describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import {
  copyFileSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ROOT } from './screenshot-harness.ts';
import { NATIVE_RENDER, buildNative } from '../native-build';

const DEFAULT = join(ROOT, 'public/default/valo-default.fbx');
const tmp = mkdtempSync(join(tmpdir(), 'valo-out-'));
const valo = (args: string[], limit?: number) =>
  spawnSync(
    limit ? 'prlimit' : process.execPath,
    [...(limit ? [`--fsize=${limit}`, process.execPath] : []), join(ROOT, 'dist/cli.js'), ...args],
    { cwd: tmp, encoding: 'utf8', timeout: 180_000 },
  );
const OLD = 'the file that was here before';
/** The folder's entries other than `keep`: a temporary file left behind would show here. */
const strays = (dir: string, keep: string[]) => readdirSync(dir).filter((f) => !keep.includes(f));

describe('outputs that cannot lose data', () => {
  test('a convert that fails while writing leaves the old file whole and no partial or temporary file', () => {
    const dir = join(tmp, 'full');
    mkdirSync(dir);
    const out = join(dir, 'scene.valo');
    writeFileSync(out, OLD);
    const r = valo(['convert', DEFAULT, '-o', out], 4096);
    expect(r.status, r.stderr).toBe(1);
    expect(r.stderr).toMatch(/scene\.valo: could not be written \(EFBIG\); the file there, if any, is unchanged/);
    expect(readFileSync(out, 'utf8')).toBe(OLD);
    expect(strays(dir, ['scene.valo'])).toEqual([]);
    // Without the limit the same command replaces it whole.
    expect(valo(['convert', DEFAULT, '-o', out]).status).toBe(0);
    expect(readFileSync(out).subarray(0, 4).toString()).toBe('VALO');
    expect(strays(dir, ['scene.valo'])).toEqual([]);
  }, 120_000);

  test('convert and render refuse to write over one of their own inputs, by any name', () => {
    const dir = join(tmp, 'self');
    mkdirSync(dir);
    const model = join(dir, 'm.fbx');
    copyFileSync(DEFAULT, model);
    symlinkSync(model, join(dir, 'alias.fbx'));
    const before = readFileSync(model);
    for (const args of [
      ['convert', model, '-o', model],
      ['convert', model, '-o', join(dir, 'alias.fbx')],
      ['convert', join(dir, 'alias.fbx'), '-o', join(dir, '.', 'm.fbx')],
      ['render', model, '-o', model],
      ['render', model, '--out-dir', dir, '--summary', model],
    ]) {
      const r = valo(args);
      expect(r.status, args.join(' ')).toBe(2);
      expect(r.stderr).toMatch(/own inputs|the model being converted/);
    }
    expect(readFileSync(model).equals(before)).toBe(true);
  }, 120_000);

  test('a folder named as a model is a usage error of one line, not a stack trace', () => {
    for (const args of [
      ['convert', tmp, '-o', join(tmp, 'x.valo')],
      ['inspect', tmp],
      ['render', tmp, '-o', join(tmp, 'x.png')],
    ]) {
      const r = valo(args);
      expect(r.status, args.join(' ')).toBe(2);
      expect(r.stderr.trim().split('\n')).toEqual([
        `valo: ${tmp}: a folder, not a model file; name the .fbx or .valo file inside it`,
      ]);
    }
  });

  test("a jobs list's outputs stay inside --out-dir: absolute paths and .. are refused before anything renders", () => {
    const dir = join(tmp, 'jobs');
    mkdirSync(dir);
    const list = join(dir, 'jobs.json');
    for (const out of ['/tmp/valo-escape.png', '../escape.png', 'a/../../escape.png', '.']) {
      writeFileSync(list, JSON.stringify([{ file: DEFAULT, out }]));
      const r = valo(['render', '--jobs', list, '--out-dir', join(dir, 'shots')]);
      expect(r.status, out).toBe(2);
      expect(r.stderr, out).toMatch(/"out" must be a file inside/);
    }
    expect(existsSync('/tmp/valo-escape.png')).toBe(false);
    expect(existsSync(join(dir, 'escape.png'))).toBe(false);
    expect(existsSync(join(dir, 'shots'))).toBe(false);
    // Two jobs that name the same "out" are refused too, rather than one replacing the other.
    writeFileSync(
      list,
      JSON.stringify([
        { file: DEFAULT, out: 'a.png' },
        { file: DEFAULT, out: './a.png' },
      ]),
    );
    const twice = valo(['render', '--jobs', list, '--out-dir', join(dir, 'shots')]);
    expect(twice.status).toBe(2);
    expect(twice.stderr).toMatch(/renders 1 and 2 both write/);
  });

  test("the twin's PNG writes go through a temporary file: a failed write leaves the old PNG whole", () => {
    buildNative();
    const dir = join(tmp, 'native');
    mkdirSync(dir);
    const out = join(dir, 'shot.png');
    writeFileSync(out, OLD);
    const limited = spawnSync('prlimit', ['--fsize=2048', NATIVE_RENDER, DEFAULT, '-o', out, '--size', '320x240'], {
      encoding: 'utf8',
      timeout: 120_000,
    });
    expect(limited.status, limited.stderr).toBe(1);
    expect(limited.stderr).toMatch(/shot\.png: writing the PNG failed/);
    expect(readFileSync(out, 'utf8')).toBe(OLD);
    expect(strays(dir, ['shot.png'])).toEqual([]);
    const self = spawnSync(NATIVE_RENDER, [DEFAULT, '-o', DEFAULT], { encoding: 'utf8', timeout: 120_000 });
    expect(self.status).toBe(2);
    expect(self.stderr).toMatch(/own inputs/);
  }, 600_000);
});

describe('output names', () => {
  test('one naming pass over a whole batch: derived names numbered across files and jobs, two explicit ones refused', async () => {
    const { nameOutputs } = await import('../../src/cli/render');
    const job = (paths: string[], out = '') => ({ paths, out, width: 8, height: 8 });
    const named = nameOutputs(
      [job(['a/hero.fbx']), job(['b/hero.fbx']), job(['c/hero.fbx'], 'shots/hero-2.png'), job(['x.fbx'])],
      'shots',
    );
    expect(named.map((t) => t.out)).toEqual(['shots/hero.png', 'shots/hero-3.png', 'shots/hero-2.png', 'shots/x.png']);
    expect(() => nameOutputs([job(['a.fbx'], 'shots/a.png'), job(['b.fbx'], 'shots/./a.png')], 'shots')).toThrow(
      /renders 1 and 2 both write/,
    );
  });
});

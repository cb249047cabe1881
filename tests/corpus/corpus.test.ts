import { expect, test } from 'vitest';
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { buildNative } from '../native-build';

const root = fileURLToPath(new URL('../..', import.meta.url));
const corpus = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));

// Runs only where the shared corpus is present; it is never copied into the repository.
test.skipIf(!existsSync(corpus))(
  'every corpus file loads as well as in the committed baseline, and the C++ twin agrees with the TS bridge',
  () => {
    buildNative();
    const run = spawnSync(
      process.execPath,
      ['--import', 'tsx', 'scripts/corpus.ts', corpus, '--baseline', 'tests/corpus/baseline.json', '--native'],
      {
        cwd: root,
        encoding: 'utf8',
        timeout: 14 * 60_000,
      },
    );
    process.stdout.write(run.stdout.split('\n## Reference mismatches')[0] + '\n');
    expect(run.stderr).not.toMatch(/Error/);
    expect(run.stdout).toMatch(/\| crash \| 0 \|/);
    expect(run.stdout).toMatch(/\| timeout \| 0 \|/);
    expect(run.stdout).toMatch(/No regressions against/);
    // The twin (ufbx) beside the TS bridge: no crash, and on the valid files FBXLoader's gate
    // accepts (those both paths loaded before ufbx), triangles and bounds agree for 95%.
    const gate = run.stdout.split("### Valid files FBXLoader's version gate accepts")[1] ?? '';
    const agree = /\| both agree \| (\d+) \(([\d.]+)%\) \|/.exec(gate);
    const both = /\| load in both \| (\d+) \|/.exec(gate);
    process.stdout.write(run.stdout.slice(run.stdout.indexOf('## The C++ twin')).split('### Where both')[0]!);
    expect(Number(both?.[1])).toBeGreaterThanOrEqual(450);
    expect(Number(agree?.[2])).toBeGreaterThanOrEqual(95);
    expect(run.stdout).not.toMatch(/### Native crashes and time-outs/);
    expect(run.status).toBe(0);
  },
  15 * 60_000,
);

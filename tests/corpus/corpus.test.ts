import { expect, test } from 'vitest';
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const corpus = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));

// Runs only where the shared corpus is present; it is never copied into the repository.
test.skipIf(!existsSync(corpus))(
  'every corpus file loads as well as in the committed baseline',
  () => {
    const run = spawnSync(
      process.execPath,
      ['--import', 'tsx', 'scripts/corpus.ts', corpus, '--baseline', 'tests/corpus/baseline.json'],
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
    expect(run.status).toBe(0);
  },
  15 * 60_000,
);

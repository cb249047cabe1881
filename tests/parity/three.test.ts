// valo's `three` mode against three.js itself, on a sample of the corpus spread over every
// exporter (tests/three/compare.ts); `npm run compare:three` runs every file and writes
// docs/three-comparison.md.
import { existsSync } from 'node:fs';
import { expect, test } from 'vitest';
import { CORPUS, FILE_AGREES, candidates, runComparison, sample, share, summarize, why } from '../three/compare.ts';

test.skipIf(!existsSync(CORPUS))(
  'a sample of the corpus looks as three.js draws it: 95% of the compared files have 90% of their pixels within 16/255',
  async () => {
    const rows = await runComparison(sample(candidates(), 150));
    const s = summarize(rows);
    const under = s.compared.filter((r) => share(r) < FILE_AGREES);
    process.stdout.write(
      `three.js comparison: ${s.agreeing.length} of ${s.compared.length} compared files at 90% or more; ` +
        `${s.designed.length} different by design; ${[...s.skipped].map(([k, v]) => `${v.length} ${k}`).join(', ')}\n` +
        under.map((r) => `  ${r.path}: ${(100 * share(r)).toFixed(1)}%, ${why(r)}\n`).join(''),
    );
    expect(rows.filter((r) => r.skipped === 'error')).toEqual([]);
    expect(s.compared.length).toBeGreaterThanOrEqual(25);
    expect(s.agreeing.length / s.compared.length).toBeGreaterThanOrEqual(0.95);
  },
  15 * 60_000,
);

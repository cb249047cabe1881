// The fuzz harness's fixed-seed pass: every target, a few hundred mutants each. Anything but
// ok or a typed error fails, with the recipe that replays it (npm run fuzz -- --replay).
import { expect, test } from 'vitest';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { NATIVE_SANITIZED, ROOT, buildNativeSanitized, run } from '../native-build';
import { FUZZ_TARGETS, corpusFBX, corpusValo, formatReport, fuzz, ownSources, type FuzzSource } from '../fuzz/fuzz';

const CORPUS = join(ROOT, '../shared/corpus');
const COUNT = 300;

let sources: { fbx: FuzzSource[]; valo: FuzzSource[] } | undefined;
async function allSources() {
  if (sources) return sources;
  const own = await ownSources();
  const corpus = existsSync(join(CORPUS, 'MANIFEST.tsv'));
  sources = { fbx: [...own.fbx, ...(corpus ? corpusFBX(CORPUS, 12) : [])], valo: [...own.valo, ...(corpus ? await corpusValo(CORPUS, 4) : [])] };
  return sources;
}

test('the twin built with AddressSanitizer and UBSan passes its ctest suite', () => {
  buildNativeSanitized();
  const ctest = run('ctest', ['--test-dir', NATIVE_SANITIZED, '--output-on-failure'], 1_200_000);
  process.stdout.write(ctest.stdout.split('\n').filter((l) => /tests passed/.test(l)).join('\n') + '\n');
  expect(ctest.status, ctest.stdout.slice(-4000)).toBe(0);
}, 2_400_000);

for (const target of FUZZ_TARGETS) {
  test(`fuzz ${target}: ${COUNT} mutants, each ok or a typed error`, async () => {
    const s = await allSources();
    const report = await fuzz({ target, sources: target.endsWith('fbx') ? s.fbx : s.valo, seed: 1, count: COUNT, ...(target.startsWith('native') ? { nativeBuild: buildNativeSanitized() } : {}) });
    console.log(formatReport(report));
    expect(report.failures.map((f) => `${f.verdict}: ${f.recipe.source} seed ${f.recipe.seed} index ${f.recipe.index} (${f.mutation}): ${f.detail}`)).toEqual([]);
    expect(report.inputs).toBe(COUNT);
  }, 600_000);
}

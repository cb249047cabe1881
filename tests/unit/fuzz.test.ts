// The fuzz harness's fixed-seed pass: every target, a few hundred mutants each. Anything but
// ok or a typed error fails, with the recipe that replays it (npm run fuzz -- --replay).
// The native targets run the twin built with the sanitizers (build/native-asan); its whole
// ctest suite under them is `ctest --test-dir build/native-asan` (docs/reliability.md),
// left out of npm test for the minutes it takes on llvmpipe.
import { expect, test } from 'vitest';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, buildNativeSanitized } from '../native-build';
import { FUZZ_TARGETS, corpusFBX, corpusValo, formatReport, fuzz, ownSources, type FuzzSource } from '../fuzz/fuzz';

const CORPUS = join(ROOT, '../shared/corpus');
const COUNT = 300;

let sources: { fbx: FuzzSource[]; valo: FuzzSource[] } | undefined;
async function allSources() {
  if (sources) return sources;
  const own = await ownSources();
  const corpus = existsSync(join(CORPUS, 'MANIFEST.tsv'));
  sources = {
    fbx: [...own.fbx, ...(corpus ? corpusFBX(CORPUS, 12) : [])],
    valo: [...own.valo, ...(corpus ? await corpusValo(CORPUS, 4) : [])],
  };
  return sources;
}

test('the ASCII source is the default scene: the bridge reads the same meshes and triangles from both forms', async () => {
  const { loadFBX } = await import('../../src/fbx/index');
  const own = await ownSources();
  const read = async (s: FuzzSource) => {
    const f = (await loadFBX([{ name: s.name, data: s.bytes }], { decodeImages: false })).files[0]!;
    return { format: f.info.format, meshes: f.meshes, triangles: f.triangles };
  };
  // Object names in ASCII form (`Model::Box`), not the binary `Box\0\x01Model` that stops Assimp's tokenizer.
  const text = new TextDecoder().decode(own.fbx[1]!.bytes);
  expect(text).toMatch(/Model: \d+, "Model::/);
  expect(text).not.toMatch(/\0/);
  const [binary, ascii] = await Promise.all(own.fbx.map(read));
  expect(binary!.format).toBe('binary');
  expect(ascii).toEqual({ ...binary, format: 'ascii' });
});

for (const target of FUZZ_TARGETS) {
  test(`fuzz ${target}: ${COUNT} mutants, each ok or a typed error`, async () => {
    const s = await allSources();
    const report = await fuzz({
      target,
      sources: target.endsWith('fbx') ? s.fbx : s.valo,
      seed: 1,
      count: COUNT,
      ...(target.startsWith('native') ? { nativeBuild: buildNativeSanitized(['valo-fuzz-target']) } : {}),
    });
    console.log(formatReport(report));
    expect(
      report.failures.map(
        (f) =>
          `${f.verdict}: ${f.recipe.source} seed ${f.recipe.seed} index ${f.recipe.index} (${f.mutation}): ${f.detail}`,
      ),
    ).toEqual([]);
    expect(report.inputs).toBe(COUNT);
  }, 600_000);
}

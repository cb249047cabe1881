// One contract for .valo files (native/FORMAT.md, "What a reader checks"): the TS and C++
// readers give every mutant of real files the same verdict, ok or the same error code.
import { expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { NATIVE_BUILD, ROOT, buildNative } from '../native-build';
import { tsValoVerdict } from '../fuzz/fuzz';
import { corpusValo, corpusValoOf, ownSources } from '../fuzz/sources';
import { mutateValo } from '../fuzz/mutate';

const CORPUS = join(ROOT, '../shared/corpus');
const PER_SOURCE = 400;
const ANIMATED = ['ufbx/max_transformed_skin_7500_binary.fbx', 'ufbx/blender440_shape_weight_anim_7400_binary.fbx'];

test('both .valo readers give every mutant the same verdict', async () => {
  buildNative();
  const sources = [
    ...(await ownSources()).valo,
    ...(existsSync(join(CORPUS, 'MANIFEST.tsv')) ? await corpusValo(CORPUS, 6) : []),
    // Version 2's parts from real files: a skin with its clip, blend-shape weights with theirs.
    ...(await corpusValoOf(CORPUS, ANIMATED)),
  ];
  const dir = join(tmpdir(), `valo-contract-${process.pid}`);
  mkdirSync(dir, { recursive: true });
  try {
    const cases: { path: string; what: string; ts: string }[] = [];
    for (const s of sources) {
      // The file itself, then its mutants.
      cases.push({
        path: join(dir, `${cases.length}.valo`),
        what: `${s.name} as written`,
        ts: tsValoVerdict(s.bytes, s.name).verdict,
      });
      writeFileSync(cases.at(-1)!.path, s.bytes);
      for (let index = 0; index < PER_SOURCE; index++) {
        const m = mutateValo(s.bytes, { source: s.name, seed: 17, index });
        const path = join(dir, `${cases.length}.valo`);
        writeFileSync(path, m.bytes);
        cases.push({
          path,
          what: `${s.name} index ${index}: ${m.mutation}`,
          ts: tsValoVerdict(m.bytes, s.name).verdict,
        });
      }
    }
    const native = spawnSync(join(NATIVE_BUILD, 'valo-fuzz-target'), ['--target', 'valo'], {
      input: cases.map((c) => c.path).join('\n') + '\n',
      encoding: 'utf8',
      maxBuffer: 64 << 20,
      timeout: 300_000,
    });
    expect(native.status, native.stderr).toBe(0);
    const verdicts = new Map(
      native.stdout
        .trim()
        .split('\n')
        .map((l) => l.split('\t') as [string, string, string])
        .map(([p, v, d]) => [p, { v, d }]),
    );
    const differ = cases
      .filter((c) => verdicts.get(c.path)?.v !== c.ts)
      .map((c) => `${c.what}: TS ${c.ts}, C++ ${verdicts.get(c.path)?.v} (${verdicts.get(c.path)?.d})`);
    const tally = new Map<string, number>();
    for (const c of cases) tally.set(c.ts, (tally.get(c.ts) ?? 0) + 1);
    console.log(
      `valo contract: ${cases.length} files from ${sources.length} sources, ${cases.length - differ.length} alike; ${[
        ...tally,
      ]
        .sort((a, b) => b[1] - a[1])
        .map(([k, n]) => `${k} ${n}`)
        .join(', ')}`,
    );
    expect(differ.slice(0, 20)).toEqual([]);
    // Every source itself reads.
    for (const c of cases.filter((x) => x.what.endsWith('as written'))) expect(c.ts, c.what).toBe('ok');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}, 900_000);

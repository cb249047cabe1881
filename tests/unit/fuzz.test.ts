// The fuzz harness's fixed-seed pass: every target, a few hundred mutants each. Anything but
// ok or a typed error fails, with the recipe that replays it (npm run fuzz -- --replay).
// The native targets run the twin built with the sanitizers (build/native-asan); its whole
// ctest suite under them is `ctest --test-dir build/native-asan` (docs/reliability.md),
// left out of npm test for the minutes it takes on llvmpipe.
import { expect, test } from 'vitest';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, buildNativeSanitized } from '../native-build';
import { FUZZ_TARGETS, formatReport, fuzz, kindOf, type FuzzSource } from '../fuzz/fuzz';
import { imageSources, ownSources, sourcesFor } from '../fuzz/sources';
import { ChildLane, NativeLane } from '../fuzz/lanes';
import { runJob, serverSite } from '../fuzz/fuzz-child';
import { decodeImageNode } from '../../src/node/images';
import { mkdirSync, writeFileSync } from 'node:fs';

const CORPUS = join(ROOT, '../shared/corpus');
const COUNT = 300;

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

test('the TS lane records a crash, a hang and the memory cap as findings, and the run goes on', async () => {
  const lane = new ChildLane(5_000, true);
  try {
    const job = (name: string) => ({ target: 'self' as const, name, bytes: new Uint8Array(0) });
    expect((await lane.run(job('exit'))).verdict).toBe('crash');
    expect((await lane.run(job('hang'))).verdict).toBe('hang');
    const oom = await lane.run(job('oom'));
    expect(oom.verdict, oom.detail).toBe('memory');
    expect(await lane.run(job('fine'))).toEqual({ verdict: 'ok', detail: '' });
  } finally {
    lane.close();
  }
}, 120_000);

test("the url target tells a leak: the server's answer with a file it was not given to share", async () => {
  const s = await serverSite();
  const req = (path: string) => ({
    target: 'url' as const,
    name: 'probe',
    bytes: new TextEncoder().encode(JSON.stringify({ method: 'GET', path, host: '127.0.0.1:{port}' })),
  });
  expect(await runJob(req('/__valo/files/{id}/crate.tga'))).toEqual({ verdict: 'ok', detail: '' });
  expect((await runJob(req('/__valo/files/{id}/../secret/private.tga'))).verdict).toBe('error:HTTP_404');
  // Granted here on purpose, as a server that shared too much would: the harness must see it.
  const secret = s.server.serve(join(s.top, 'secret'));
  expect((await runJob(req(`${secret}/private.tga`))).verdict).toBe('leak');
  await s.server.close();
});

test('every image the harness builds decodes in the twin, and in Node where Node decodes its format', async () => {
  const dir = join(ROOT, 'build/fuzz/images');
  mkdirSync(dir, { recursive: true });
  const own = imageSources().filter((s) => !s.name.startsWith('bomb-'));
  const lane = new NativeLane(join(buildNativeSanitized(['valo-fuzz-target']), 'valo-fuzz-target'), 'image', 10_000);
  try {
    for (const s of own) {
      const ext = s.name.split('.').pop()!;
      const native = await lane.run(s.bytes, ext);
      expect(native.verdict, `${s.name}: ${native.detail}`).toBe('ok');
      if (['png', 'jpg', 'tga'].includes(ext)) await expect(decodeImageNode(s.bytes, s.name)).resolves.toBeTruthy();
    }
  } finally {
    lane.close();
  }
  writeFileSync(join(dir, 'checked'), own.map((s) => s.name).join('\n'));
}, 600_000);

test('what the harness found stays mended', async () => {
  // stb_image (Debian's, before 2.28) wrote past its arrays for a Huffman table of more than 256 codes.
  const jpg = imageSources()
    .find((s) => s.name === 'small.jpg')!
    .bytes.slice();
  const dht = Buffer.from(jpg).indexOf(Buffer.from([0xff, 0xc4]));
  jpg[dht + 5 + 14] = 45;
  jpg[dht + 5 + 15] = 255; // counts now sum past 256
  const lane = new NativeLane(join(buildNativeSanitized(['valo-fuzz-target']), 'valo-fuzz-target'), 'image', 10_000);
  try {
    const r = await lane.run(jpg, 'jpg');
    expect(r.verdict, r.detail).toBe('error:IMAGE_DECODE');
    expect(r.detail).toMatch(/a Huffman table of the JPEG declares \d+ codes, where 256 is the most/);
  } finally {
    lane.close();
  }
  // The TS bridge: a property line that lost its name left FBXLoader a string where a vector goes.
  const ascii = new TextDecoder('latin1').decode((await ownSources()).fbx[1]!.bytes);
  const damaged = ascii.replace('"Lcl Scaling"', '');
  expect(damaged).not.toBe(ascii);
  const job = { target: 'fbx' as const, name: 'damaged.fbx', bytes: new TextEncoder().encode(damaged) };
  expect((await runJob(job)).verdict).toMatch(/^(ok|error:)/);
}, 600_000);

for (const target of FUZZ_TARGETS) {
  test(`fuzz ${target}: ${COUNT} mutants, each ok or a typed error`, async () => {
    const report = await fuzz({
      target,
      sources: await sourcesFor(kindOf(target), existsSync(CORPUS) ? CORPUS : null, 12),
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

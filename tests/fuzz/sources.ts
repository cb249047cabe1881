// What the fuzz harness mutates: the repository's own files (the default scene as binary and
// ASCII FBX and as .valo), files built here (zips, images in each format, the bombs of
// bombs.ts, requests to the screenshot server), and corpus files read where the corpus is
// (never stored). Corpus files are picked by hash, so a seed always meets the same ones.
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { zipSync } from 'fflate';
import jpeg from 'jpeg-js';
import { PNG } from 'pngjs';
import { ROOT } from '../native-build.ts';
import { deflateBomb, indexBomb, pngBomb, texturedBox, zipBomb } from './bombs.ts';
import type { UrlRequest } from './mutate-url.ts';

export interface FuzzSource {
  name: string;
  bytes: Uint8Array;
}

interface ManifestRow {
  path: string;
  bytes: number;
  sha256: string;
  format: string;
  category: string;
  gate: string;
}

function manifest(corpus: string): ManifestRow[] {
  const file = join(corpus, 'MANIFEST.tsv');
  if (!existsSync(file)) return [];
  const [head, ...rows] = readFileSync(file, 'utf8').trim().split('\n');
  const cols = head!.split('\t');
  const at = (name: string) => cols.indexOf(name);
  return rows.map((line) => {
    const c = line.split('\t');
    return {
      path: c[at('path')]!,
      bytes: Number(c[at('bytes')]),
      sha256: c[at('sha256')]!,
      format: c[at('format')]!,
      category: c[at('category')]!,
      gate: c[at('fbxloader_gate')]!,
    };
  });
}

/** Valid little-endian binary and ASCII corpus files under `maxBytes`, a fixed spread of them by hash. */
export function corpusFBX(corpus: string, limit: number, maxBytes = 200_000): FuzzSource[] {
  return manifest(corpus)
    .filter(
      (r) =>
        r.category === 'valid' &&
        r.gate === 'accept' &&
        (r.format === 'binary' || r.format === 'ascii') &&
        r.bytes < maxBytes &&
        existsSync(join(corpus, r.path)),
    )
    .sort((a, b) => a.sha256.localeCompare(b.sha256))
    .slice(0, limit)
    .map((r) => ({ name: `corpus/${r.path}`, bytes: new Uint8Array(readFileSync(join(corpus, r.path))) }));
}

/** The repository's own sources: the default scene as binary and ASCII FBX, and as .valo. */
export async function ownSources(): Promise<{ fbx: FuzzSource[]; valo: FuzzSource[] }> {
  const { readFBXTree, inflateAll } = await import('../../src/fbx/fbx-tree.ts');
  const { writeFBXAscii } = await import('./fbx-ascii.ts');
  const { writeValo } = await import('../../src/format/valo-file.ts');
  const { animatedScene } = await import('./animated-scene.ts');
  const { shadowScene } = await import('./shadow-scene.ts');
  const binary = new Uint8Array(readFileSync(join(ROOT, 'public/default/valo-default.fbx')));
  const doc = readFBXTree(binary);
  inflateAll(doc.nodes);
  return {
    fbx: [
      { name: 'valo-default.fbx', bytes: binary },
      { name: 'valo-default-ascii.fbx', bytes: new TextEncoder().encode(writeFBXAscii(doc.nodes, doc.version)) },
    ],
    valo: [
      {
        name: 'valo-default.valo',
        bytes: new Uint8Array(readFileSync(join(ROOT, 'public/default/valo-default.valo'))),
      },
      { name: 'animated.valo', bytes: new Uint8Array(writeValo(animatedScene(), { source: 'animated.fbx' })) },
      { name: 'shadows.valo', bytes: new Uint8Array(writeValo(shadowScene(), { source: 'shadows.fbx' })) },
    ],
  };
}

/** Corpus files converted to .valo by the TS bridge, in memory: they never enter the repository. */
export async function corpusValo(corpus: string, limit: number): Promise<FuzzSource[]> {
  return valoOf(corpus, corpusFBX(corpus, limit * 3, 400_000), limit);
}

/** These corpus files (paths under the corpus) converted to .valo, those the bridge reads. */
export async function corpusValoOf(corpus: string, files: string[]): Promise<FuzzSource[]> {
  const found = files
    .filter((f) => existsSync(join(corpus, f)))
    .map((f) => ({ name: `corpus/${f}`, bytes: new Uint8Array(readFileSync(join(corpus, f))) }));
  return valoOf(corpus, found, found.length);
}

async function valoOf(corpus: string, files: FuzzSource[], limit: number): Promise<FuzzSource[]> {
  const { loadInProcess } = await import('../../src/fbx/parse.ts');
  const { writeValo } = await import('../../src/format/valo-file.ts');
  const { decodeImageNode } = await import('../../src/node/images.ts');
  const { diskResolver } = await import('../../src/node/files.ts');
  const out: FuzzSource[] = [];
  for (const f of files) {
    if (out.length >= limit) break;
    try {
      const abs = join(corpus, f.name.slice('corpus/'.length));
      const r = await loadInProcess([{ name: f.name, data: f.bytes }], {
        imageDecoder: decodeImageNode,
        resolveFile: diskResolver(abs),
        timeoutMs: 20_000,
      });
      out.push({
        name: f.name.replace(/\.fbx$/i, '.valo'),
        bytes: new Uint8Array(writeValo(r.scene, { source: f.name })),
      });
    } catch {
      // A file the bridge refuses is no source for .valo mutants.
    }
  }
  return out;
}

/** Zips of a model with its texture (deflated and stored), and a small zip bomb. */
export function zipSources(): FuzzSource[] {
  const model = new Uint8Array(readFileSync(join(ROOT, 'public/default/valo-default.fbx')));
  const crate = new Uint8Array(readFileSync(join(ROOT, 'public/default/crate.tga')));
  return [
    { name: 'default.zip', bytes: zipSync({ 'scene/valo-default.fbx': model, 'scene/crate.tga': crate }) },
    {
      name: 'stored.zip',
      bytes: zipSync({ 'valo-default.fbx': [model, { level: 0 }], 'crate.tga': [crate, { level: 0 }] }),
    },
    { name: 'textured.zip', bytes: zipSync({ 'box.fbx': texturedBox('crate.tga'), 'crate.tga': crate }) },
    { name: 'bomb.zip', bytes: zipBomb(20, 1 << 20) },
  ];
}

/** A small BMP: 24-bit bottom-up with padded rows, or 32-bit top-down (a negative height). */
function bmp(width: number, height: number, bits: 24 | 32): Uint8Array {
  const row = Math.ceil((width * bits) / 32) * 4;
  const out = Buffer.alloc(54 + row * height);
  out.write('BM', 0, 'latin1');
  out.writeUInt32LE(out.length, 2);
  out.writeUInt32LE(54, 10);
  out.writeUInt32LE(40, 14);
  out.writeInt32LE(width, 18);
  out.writeInt32LE(bits === 32 ? -height : height, 22);
  out.writeUInt16LE(1, 26);
  out.writeUInt16LE(bits, 28);
  out.writeUInt32LE(row * height, 34);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++)
      out.fill((x * 40 + y * 90) & 0xff, 54 + y * row + (x * bits) / 8, 54 + y * row + ((x + 1) * bits) / 8);
  return new Uint8Array(out);
}

/** An uncompressed 24-bit TGA, or a run-length 32-bit one. */
function tga(width: number, height: number, rle: boolean): Uint8Array {
  const head = Buffer.alloc(18);
  head[2] = rle ? 10 : 2;
  head.writeUInt16LE(width, 12);
  head.writeUInt16LE(height, 14);
  head[16] = rle ? 32 : 24;
  head[17] = rle ? 0x28 : 0;
  const px = rle ? 4 : 3;
  const body: number[] = [];
  for (let y = 0; y < height; y++)
    if (rle) body.push(0x80 | (width - 1), 20 * y, 200, 100, 255);
    else for (let x = 0; x < width; x++) body.push((x * 30) & 0xff, (y * 60) & 0xff, 128);
  void px;
  return new Uint8Array(Buffer.concat([head, Buffer.from(body)]));
}

/** The smallest GIF of all (1×1, one colour) and a 2×2 one with a global colour table. */
const GIFS = [
  'R0lGODlhAQABAIAAAP///wAAACH5BAEAAAAALAAAAAABAAEAAAICRAEAOw==',
  'R0lGODlhAgACAPAAAP8AAAAAACH5BAAAAAAALAAAAAACAAIAAAIChFEAOw==',
];

/** Images in every format the decoders read, built here, with the dimension bombs of bombs.ts and a few corpus images. */
export function imageSources(corpus?: string, perFormat = 2): FuzzSource[] {
  const png = (width: number, height: number, colorType: 2 | 6) => {
    const p = new PNG({ width, height, colorType, inputColorType: 6 });
    for (let i = 0; i < p.data.length; i++) p.data[i] = (i * 37) & 0xff;
    return new Uint8Array(PNG.sync.write(p, { colorType }));
  };
  const jpg = (width: number, height: number) => {
    const data = Buffer.alloc(width * height * 4, 0x80).map((_, i) => (i * 13) & 0xff);
    return new Uint8Array(jpeg.encode({ width, height, data }, 80).data);
  };
  const own: FuzzSource[] = [
    { name: 'rgba.png', bytes: png(8, 8, 6) },
    { name: 'rgb.png', bytes: png(5, 3, 2) },
    { name: 'small.jpg', bytes: jpg(16, 8) },
    { name: 'odd.jpg', bytes: jpg(9, 7) },
    { name: 'plain.tga', bytes: tga(6, 4, false) },
    { name: 'rle.tga', bytes: tga(5, 3, true) },
    { name: 'crate.tga', bytes: new Uint8Array(readFileSync(join(ROOT, 'public/default/crate.tga'))) },
    { name: 'bottom-up.bmp', bytes: bmp(5, 3, 24) },
    { name: 'top-down.bmp', bytes: bmp(4, 4, 32) },
    ...GIFS.map((g, i) => ({ name: `tiny-${i}.gif`, bytes: new Uint8Array(Buffer.from(g, 'base64')) })),
    { name: 'bomb-wide.png', bytes: pngBomb(20000, 20000) },
    { name: 'bomb-tall.png', bytes: pngBomb(12000, 12000) },
  ];
  return [...own, ...(corpus ? corpusImages(corpus, perFormat) : [])];
}

/** Up to `perFormat` images of each extension under the corpus, under 200 kB, by path. */
function corpusImages(corpus: string, perFormat: number, maxBytes = 200_000): FuzzSource[] {
  const found = new Map<string, string[]>();
  const walk = (dir: string, depth: number) => {
    if (depth > 4) return;
    for (const name of readdirSync(dir).sort()) {
      const path = join(dir, name);
      const st = statSync(path);
      if (st.isDirectory()) walk(path, depth + 1);
      const ext = /\.(png|jpe?g|tga|bmp|gif)$/i.exec(name)?.[1]?.toLowerCase().replace('jpeg', 'jpg');
      if (ext && st.isFile() && st.size < maxBytes) found.set(ext, [...(found.get(ext) ?? []), path]);
    }
  };
  if (existsSync(corpus)) walk(corpus, 0);
  return [...found.values()].flatMap((paths) =>
    paths.slice(0, perFormat).map((p) => ({
      name: `corpus/${p.slice(corpus.length + 1)}`,
      bytes: new Uint8Array(readFileSync(p)),
    })),
  );
}

/** Valid requests to the screenshot server: the model, its texture, the viewer's page and script. */
export function urlSources(): FuzzSource[] {
  const host = '127.0.0.1:{port}';
  const reqs: [string, UrlRequest][] = [
    ['texture', { method: 'GET', path: '/__valo/files/{id}/crate.tga', host }],
    ['model', { method: 'GET', path: '/__valo/files/{id}/hero.fbx', host }],
    ['page', { method: 'GET', path: '/', host }],
    ['script', { method: 'GET', path: '/app.js', host }],
  ];
  return reqs.map(([name, r]) => ({ name: `${name}.req`, bytes: new TextEncoder().encode(JSON.stringify(r)) }));
}

/** The FBX bombs of bombs.ts: a deflate bomb and a compressed gigabyte index, built once. */
let bombs: Promise<FuzzSource[]> | undefined;
export function fbxBombs(): Promise<FuzzSource[]> {
  bombs ??= Promise.all([deflateBomb(), indexBomb()]).then(([d, i]) => [
    { name: 'bomb-deflate.fbx', bytes: d },
    { name: 'bomb-index.fbx', bytes: i },
  ]);
  return bombs;
}

/** A target's sources: its own, the bombs that fit it, and `corpusFiles` from the corpus where it is. */
export async function sourcesFor(
  kind: 'fbx' | 'valo' | 'zip' | 'image' | 'url',
  corpus: string | null,
  corpusFiles: number,
): Promise<FuzzSource[]> {
  const has = corpus !== null && existsSync(join(corpus, 'MANIFEST.tsv'));
  switch (kind) {
    case 'fbx':
      return [...(await ownSources()).fbx, ...(await fbxBombs()), ...(has ? corpusFBX(corpus, corpusFiles) : [])];
    case 'valo':
      return [...(await ownSources()).valo, ...(has ? await corpusValo(corpus, Math.ceil(corpusFiles / 3)) : [])];
    case 'zip':
      return zipSources();
    case 'image':
      return imageSources(has ? corpus : undefined, Math.max(1, Math.ceil(corpusFiles / 6)));
    case 'url':
      return urlSources();
  }
}

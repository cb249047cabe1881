// The gl engine (valo/node on headless-gl, in this process) against the Chromium goldens: the
// default scene in every mode, the corpus goldens and Samba Dancing's poses, none of which
// need stages. Each must be within 1 per channel on at least 99% of its pixels, with the
// other pixels on triangle edges, judged from the C++ twin's coverage pass as the parity suite
// judges (parity.test.ts), but for a few inside textured triangles (GAPS, named in the docs).
// The table is printed; VALO_UPDATE_DOCS=1 writes it into docs/node.md.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { createScreenshotter, type Screenshotter, type ShotOptions } from 'valo/testing';
import { convertFile } from '../../src/cli/convert';
import { CAMERA, CORPUS_SCREENSHOTS, MODES, SAMBA_CAMERA, goldenName } from '../e2e/golden-cases';
import { CORPUS, ROOT } from '../e2e/screenshot-harness';
import { NATIVE_RENDER, buildNative, run } from '../native-build';
import {
  BY_TWO,
  GAPS,
  ID_SCALE,
  compareImages,
  fixedCamera,
  multisampleEdgeMask,
  percent,
  texelGaps,
  type Gaps,
  type Parity,
} from './compare';

/** The bound: within 1 on this share of pixels, the rest on triangle edges. */
const GL_WITHIN1 = 0.99;
const DOCS = join(ROOT, 'docs/node.md');
const BEGIN = '<!-- gl-engine parity: written by tests/parity/gl-engine.test.ts with VALO_UPDATE_DOCS=1 -->';
const END = '<!-- end of gl-engine parity -->';

interface Case {
  name: string;
  golden: string;
  /** The file the engine renders, and how. */
  file: string;
  shot: ShotOptions & { size: [number, number] };
  /** The twin's camera for the coverage pass: the shot's own, or the viewer's framing of the file. */
  camera?: string;
}

const DEFAULT = join(ROOT, 'public/default/valo-default.fbx');
const SAMBA = join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx');
const cases: Case[] = [
  ...MODES.map((mode) => ({
    name: `default scene, ${mode}`,
    golden: `default/${mode}.png`,
    file: DEFAULT,
    shot: { mode, camera: CAMERA, size: [480, 360] as [number, number] },
    camera: CAMERA,
  })),
  ...(existsSync(CORPUS)
    ? [
        ...CORPUS_SCREENSHOTS.map((f) => ({
          name: f,
          golden: `corpus/${goldenName(f)}`,
          file: join(CORPUS, f),
          shot: { size: [320, 240] as [number, number] },
        })),
        ...[1, 2.5].map((time) => ({
          name: `Samba Dancing at ${time} s`,
          golden: `animation/samba-${time.toFixed(1)}s.png`,
          file: SAMBA,
          shot: { size: [320, 240] as [number, number], camera: SAMBA_CAMERA, clip: 'mixamo.com', time },
          camera: SAMBA_CAMERA,
        })),
      ]
    : []),
];

const work = mkdtempSync(join(tmpdir(), 'valo-gl-engine-'));
const failures = join(ROOT, 'tests/__failures__/gl-engine');
const rows: { name: string; p: Parity; t: Gaps; ok: boolean }[] = [];
const valoOf = new Map<string, string>();
let shots: Screenshotter;

beforeAll(async () => {
  buildNative();
  shots = await createScreenshotter({ engine: 'gl' });
}, 300_000);

afterAll(async () => {
  await shots?.close();
  if (!rows.length) return;
  const table = [
    '| golden | within 1 | identical | largest | off a triangle edge | of those, on texel edges | off by 2 |',
    '|---|---:|---:|---:|---:|---:|---:|',
    ...rows.map(
      (r) =>
        `| ${r.name} | ${percent(r.p.within1, r.p.pixels).trim()} | ${percent(r.p.identical, r.p.pixels).trim()} | ${r.p.maxDiff} | ${r.p.offEdge} | ${r.t.texel} | ${r.t.byTwo} |`,
    ),
  ].join('\n');
  process.stdout.write(`\nthe gl engine against the Chromium goldens\n${table}\n`);
  if (process.env.VALO_UPDATE_DOCS === '1' && rows.length === cases.length) {
    const doc = readFileSync(DOCS, 'utf8');
    const a = doc.indexOf(BEGIN);
    const b = doc.indexOf(END);
    if (a < 0 || b < a) throw new Error(`${DOCS}: the parity table's markers are missing`);
    writeFileSync(DOCS, `${doc.slice(0, a + BEGIN.length)}\n${table}\n${doc.slice(b)}`);
  }
});

/** The converted .valo of a file, for the twin's coverage pass. */
async function valo(file: string): Promise<string> {
  let v = valoOf.get(file);
  if (!v) {
    v = join(work, `${valoOf.size}.valo`);
    await convertFile(file, v);
    valoOf.set(file, v);
  }
  return v;
}

describe('the gl engine draws what the Chromium goldens show', () => {
  test.skipIf(process.env.VALO_UPDATE_DOCS === '1')('docs/node.md tables every golden the engine is held to', () => {
    const doc = readFileSync(DOCS, 'utf8');
    const body = doc.slice(doc.indexOf(BEGIN), doc.indexOf(END));
    const missing = cases.filter((c) => !body.includes(`| ${c.name} |`)).map((c) => c.name);
    expect(missing, 'rerun with VALO_UPDATE_DOCS=1').toEqual([]);
  });

  for (const c of cases) {
    test(c.name, async () => {
      const png = await shots.render(c.file, c.shot);
      const [w, h] = c.shot.size;
      const v = await valo(c.file);
      const camera = c.camera ?? fixedCamera(v, w, h, 45);
      const ids = join(work, 'ids.png');
      // The twin's coverage pass at ID_SCALE times the size: the goldens are antialiased, so
      // an edge is wherever a sample position meets another triangle.
      const args = [
        v,
        '-o',
        join(work, 'native.png'),
        '--size',
        `${w * ID_SCALE}x${h * ID_SCALE}`,
        '--camera',
        camera,
        '--no-antialias',
        '--triangle-ids',
        ids,
      ];
      if (c.shot.mode) args.push('--mode', c.shot.mode);
      if (c.shot.clip) args.push('--clip', c.shot.clip, '--time', String(c.shot.time));
      const r = run(NATIVE_RENDER, args, 120_000);
      expect(r.status, `valo-native-render: ${r.stderr}`).toBe(0);
      const golden = PNG.sync.read(readFileSync(join(ROOT, 'tests/goldens', c.golden)));
      const drawn = PNG.sync.read(png);
      const triangles = multisampleEdgeMask(PNG.sync.read(readFileSync(ids)), w, h);
      const p = compareImages(golden, drawn, triangles);
      const t = texelGaps(golden, drawn, triangles);
      const ok =
        p.within1 / p.pixels >= GL_WITHIN1 &&
        t.unexplained === 0 &&
        t.texel <= p.pixels * GAPS &&
        t.byTwo <= p.pixels * BY_TWO;
      rows.push({ name: c.name, p, t, ok });
      if (!ok) {
        mkdirSync(failures, { recursive: true });
        writeFileSync(join(failures, `${c.golden.replace(/\//g, '_')}.gl.png`), png);
      }
      expect(p.within1 / p.pixels, 'within 1').toBeGreaterThanOrEqual(GL_WITHIN1);
      expect(
        t.unexplained,
        `pixels off by more than 2 away from triangle and texel edges, first at ${JSON.stringify(t.at)}`,
      ).toBe(0);
      expect(t.texel, 'pixels off a triangle edge on texel edges').toBeLessThanOrEqual(p.pixels * GAPS);
      expect(t.byTwo, 'pixels off a triangle edge off by 2').toBeLessThanOrEqual(p.pixels * BY_TWO);
    }, 120_000);
  }
});

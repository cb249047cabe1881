// Issue #6's image parity: the six example stage sets (shaders/stages/) applied to the
// default scene at a fixed camera. The WebGL2 emulation in Chromium (SwiftShader) is the
// candidate; the desktop twin's real tessellation and geometry stages on llvmpipe
// (valo-native-render --shaders) the reference. Within 1 per channel on 99% of pixels,
// and every other pixel on an edge: a silhouette, crease or cell border, found as a jump
// in either picture (contrastEdgeMask), since emitted triangles have no coverage pass.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { STAGE_EXAMPLES } from '../../src/stages/examples';
import { tessellate } from '../../src/stages/tessellator';
import { Harness, ROOT } from '../e2e/screenshot-harness';
import { NATIVE_RENDER, buildNative, run } from '../native-build';
import { compareImages, contrastEdgeMask, fixedCamera, percent, type Parity } from './compare';

const WIDTH = 400;
const HEIGHT = 300;
const FOV = 40;
/** Issue #6: within 1 per channel on this share of pixels. */
const STAGES_WITHIN1 = 0.99;
/** A neighbour this much brighter or darker in some channel makes a pixel an edge pixel. */
const EDGE_CONTRAST = 16;

const scene = join(ROOT, 'public/default/valo-default.valo');
const camera = fixedCamera(scene, WIDTH, HEIGHT, FOV);
const work = join(tmpdir(), `valo-stages-${process.pid}`);
const failures = join(ROOT, 'tests/__failures__/parity');
const h = new Harness();
const rows: { id: string; p: Parity; drawn: string }[] = [];
/** What each set draws, in triangles, against the plain frame's count: the stages really ran. */
const TRIANGLES: Record<string, (base: number, n: number) => boolean> = {
  'pn-triangles': (b, n) =>
    n === b * tessellate('triangles', 'equal_spacing', { outer: [5, 5, 5], inner: [5] }).primitives,
  displacement: (b, n) =>
    n === b * tessellate('triangles', 'fractional_odd_spacing', { outer: [9, 9, 9], inner: [9] }).primitives,
  'quad-patch': (b, n) =>
    n === b * tessellate('quads', 'equal_spacing', { outer: [6, 6, 6, 6], inner: [6, 6] }).primitives,
  normals: (b, n) => n > b * 5, // the triangle and up to four two-triangle needles
  explode: (b, n) => n === b,
  points: (_, n) => n === 0,
};
let plain: { png: PNG; triangles: number } | null = null;

async function renderPage(query: URLSearchParams): Promise<{ png: Buffer; triangles: number; emulation: string }> {
  const page = await h.open(query.toString(), WIDTH, HEIGHT);
  try {
    const state = await page.evaluate(() => [
      document.body.dataset.state,
      document.getElementById('error-message')?.textContent ?? '',
    ]);
    expect(state[0], state[1]).toBe('ready');
    const png = await Harness.capture(page);
    const info = await page.evaluate(() => {
      const r = (
        window as unknown as {
          valo: { viewer: { renderer: { stats: { triangles: number }; program(): { info: { emulation?: string } } } } };
        }
      ).valo.viewer.renderer;
      return { triangles: r.stats.triangles, emulation: r.program().info.emulation ?? '' };
    });
    return { png, ...info };
  } finally {
    await page.close();
  }
}

beforeAll(async () => {
  buildNative();
  mkdirSync(work, { recursive: true });
  await h.start({ '/__stages/': join(ROOT, 'shaders'), '/__scene/': join(ROOT, 'public/default') });
}, 300_000);

afterAll(async () => {
  await h.stop();
  if (!rows.length) return;
  const lines = [
    '',
    `stage parity: WebGL2 emulation (Chromium) against the desktop twin's real stages (llvmpipe), default scene, ${WIDTH}x${HEIGHT}`,
    `${'stages'.padEnd(14)} identical  within 1  max  off-edge  emulated draw`,
    ...rows.map(
      (r) =>
        `${r.id.padEnd(14)} ${percent(r.p.identical, r.p.pixels)} ${percent(r.p.within1, r.p.pixels)} ${String(r.p.maxDiff).padStart(4)} ${String(r.p.offEdge).padStart(9)}  ${r.drawn}`,
    ),
    '',
  ];
  process.stdout.write(lines.join('\n') + '\n');
});

describe('example stages: the WebGL2 emulation against the desktop twin', () => {
  for (const example of STAGE_EXAMPLES) {
    test(`${example.id}: within 1 on 99% of pixels, off by more only on edges`, async () => {
      const q = new URLSearchParams({
        model: '/__scene/valo-default.valo',
        camera,
        size: `${WIDTH}x${HEIGHT}`,
        grid: '0',
        ui: '0',
        // The classic Phong and no antialiasing: the stages' emulation is what is compared, not
        // three.js's exp2 and pow or the two rasterisers' resolves of edges the contrast mask
        // cannot see; no shadows, which no core draws through stages.
        mode: 'phong',
        antialias: '0',
        shadows: '0',
      });
      if (!plain) {
        const p0 = await renderPage(q);
        plain = { png: PNG.sync.read(p0.png), triangles: p0.triangles };
      }
      for (const f of example.files) q.append('shader', `/__stages/${f}`);
      const { png: ours, triangles, emulation: drawn } = await renderPage(q);
      expect(drawn, 'the stages run by emulation on WebGL2').toMatch(/transform feedback/);
      expect(
        TRIANGLES[example.id]!(plain.triangles, triangles),
        `${example.id}: ${triangles} triangles drawn, the plain frame ${plain.triangles}`,
      ).toBe(true);
      const out = join(work, `${example.id}-native.png`);
      const paths = example.files.map((f) => join(ROOT, 'shaders', f)).join(',');
      const r = run(
        NATIVE_RENDER,
        [
          scene,
          '-o',
          out,
          '--size',
          `${WIDTH}x${HEIGHT}`,
          '--camera',
          camera,
          '--mode',
          'phong',
          '--no-antialias',
          '--shaders',
          paths,
        ],
        120_000,
      );
      expect(r.status, `valo-native-render failed: ${r.stderr}`).toBe(0);
      const reference = PNG.sync.read(readFileSync(out));
      const candidate = PNG.sync.read(ours);
      const p = compareImages(reference, candidate, contrastEdgeMask(reference, candidate, EDGE_CONTRAST));
      rows.push({ id: example.id, p, drawn: `${triangles} triangles; ${drawn}` });
      const ok = p.within1 / p.pixels >= STAGES_WITHIN1 && p.offEdge === 0;
      if (!ok) {
        mkdirSync(failures, { recursive: true });
        writeFileSync(join(failures, `stages-${example.id}.webgl2.png`), ours);
        writeFileSync(join(failures, `stages-${example.id}.native.png`), readFileSync(out));
      }
      expect(p.within1 / p.pixels, `${example.id}: images in ${failures}`).toBeGreaterThanOrEqual(STAGES_WITHIN1);
      expect(
        p.offEdge,
        `${example.id}: pixels away from edges off by up to ${p.offEdgeMax}, first at ${JSON.stringify(p.offEdgeAt)}`,
      ).toBe(0);
      // The stages change the picture (PN triangles keep flat-shaded facets flat, as they should).
      if (example.id !== 'pn-triangles')
        expect(compareImages(plain.png, candidate).identical / p.pixels).toBeLessThan(0.999);
    }, 180_000);
  }
});

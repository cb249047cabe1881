// The soak test: the built viewer page, scenes dropped on it one after another for 40
// rounds with failed loads between them. Each round ends on the default scene, so after
// every round the page should hold what it holds with that scene loaded alone: the same
// live GL objects, the same gpuBytes, and a JS heap that does not grow.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join } from 'node:path';
import { chromium, type Browser, type Page } from 'playwright';
import { build } from 'vite';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium.ts';
import { GL_OBJECT_COUNTER_SCRIPT, type GLObjectCounts } from '../gl-objects.ts';
import { boxMesh, buildFBX } from '../../src/fbx/fbx-build.ts';
import { crateTGA } from '../../scripts/default-scene.ts';
import { CORPUS, ROOT, drop, settled } from './screenshot-harness.ts';

const ROUNDS = Number(process.env.VALO_SOAK_ROUNDS ?? 40);
const OUT = join(ROOT, 'build/soak-web');
const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.wasm': 'application/wasm',
};

interface Sample {
  objects: GLObjectCounts;
  gpuBytes: number;
  footer: string;
  /** JS heap objects after a full collection (see heapObjects), and the whole heap in use. */
  heap: number;
  heapUsed: number;
}

type Input = { name: string; data: Uint8Array }[];

const defaultScene: Input = [
  { name: 'valo-default.fbx', data: readFileSync(join(ROOT, 'public/default/valo-default.fbx')) },
  { name: 'crate.tga', data: readFileSync(join(ROOT, 'public/default/crate.tga')) },
];
const crate: Input = [
  {
    name: 'crate.fbx',
    data: buildFBX({
      materials: [{ name: 'crate wood', diffuse: [1, 1, 1], diffuseMap: { path: 'crate.tga' } }],
      nodes: [{ name: 'Dropped crate', mesh: boxMesh(), materials: ['crate wood'] }],
    }),
  },
  { name: 'crate.tga', data: crateTGA() },
];
const corpusScenes: Input[] = ['threejs-via-cx20/monkey_embedded_texture.fbx', 'threejs-via-cx20/exampleWindow.fbx']
  .map((p) => join(CORPUS, p))
  .filter((p) => existsSync(p))
  .map((p) => [{ name: p.split('/').pop()!, data: readFileSync(p) }]);
const failures: Input[] = [
  [{ name: 'cut.fbx', data: defaultScene[0]!.data.subarray(0, 4000) }],
  [{ name: 'notes.fbx', data: new TextEncoder().encode('not a model at all') }],
  [{ name: 'broken.valo', data: readFileSync(join(ROOT, 'public/default/valo-default.valo')).subarray(0, 900) }],
];

let server: Server;
let browser: Browser;
let url: string;

beforeAll(async () => {
  await build({
    configFile: join(ROOT, 'vite.config.ts'),
    logLevel: 'warn',
    build: { outDir: OUT, emptyOutDir: true },
  });
  server = createServer((req, res) => {
    const path = join(
      OUT,
      req.url === '/' || req.url?.startsWith('/?') ? 'index.html' : decodeURIComponent(req.url!.split('?')[0]!),
    );
    if (!path.startsWith(OUT) || !existsSync(path) || !statSync(path).isFile()) {
      res.writeHead(404);
      return res.end();
    }
    res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' });
    res.end(readFileSync(path));
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
  browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await new Promise((r) => server?.close(r));
});

async function open(): Promise<Page> {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 }, deviceScaleFactor: 1 });
  await page.addInitScript(GL_OBJECT_COUNTER_SCRIPT);
  await page.goto(url);
  expect(await settled(page)).toBe('ready');
  return page;
}

/**
 * The page's JS objects after a full collection, from a heap snapshot: every node but V8's
 * compiled code (bytecode, machine code, feedback), which grows as the engine optimises
 * the functions a long session keeps calling and is no object of the page's.
 */
async function heapObjects(page: Page, snapshot: boolean): Promise<{ objects: number; used: number }> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number };
  if (!snapshot) {
    await cdp.detach();
    return { objects: NaN, used: usedSize };
  }
  const chunks: string[] = [];
  cdp.on('HeapProfiler.addHeapSnapshotChunk', (e: { chunk: string }) => void chunks.push(e.chunk));
  await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
  await cdp.detach();
  const snap = JSON.parse(chunks.join('')) as {
    snapshot: { meta: { node_fields: string[]; node_types: [string[]] } };
    nodes: number[];
  };
  const fields = snap.snapshot.meta.node_fields;
  const [typeAt, sizeAt, stride] = [fields.indexOf('type'), fields.indexOf('self_size'), fields.length];
  const code = snap.snapshot.meta.node_types[0].indexOf('code');
  let objects = 0;
  for (let i = 0; i < snap.nodes.length; i += stride)
    if (snap.nodes[i + typeAt] !== code) objects += snap.nodes[i + sizeAt]!;
  return { objects, used: usedSize };
}

/** Two frames after the page settled: what it holds then; the heap's objects only with `snapshot` (a snapshot takes seconds). */
async function sample(page: Page, snapshot = false): Promise<Sample> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const heap = await heapObjects(page, snapshot);
  return page.evaluate((heap) => {
    const w = window as unknown as {
      __valoGLObjects: () => GLObjectCounts;
      valo: { viewer: { renderer: { gpuBytes(): number } } };
    };
    return {
      objects: w.__valoGLObjects(),
      gpuBytes: w.valo.viewer.renderer.gpuBytes(),
      footer: document.getElementById('stats')!.textContent ?? '',
      heap: heap.objects,
      heapUsed: heap.used,
    };
  }, heap);
}

/** What holds scene memory; programs and shaders are the renderer's program cache, kept by design. */
const sceneObjects = (o: GLObjectCounts) => ({
  buffers: o.buffers,
  textures: o.textures,
  vertexArrays: o.vertexArrays,
  framebuffers: o.framebuffers,
  renderbuffers: o.renderbuffers,
});

const line = (round: number | string, s: Sample) =>
  `soak ${String(round).padStart(5)}: ${s.objects.buffers} buffers, ${s.objects.textures} textures, ${s.objects.vertexArrays} vertex arrays, ` +
  `${s.objects.programs} programs, ${s.objects.framebuffers} framebuffers; gpuBytes ${s.gpuBytes}; heap in use ${(s.heapUsed / 1048576).toFixed(2)} MiB${Number.isNaN(s.heap) ? '' : `, objects ${(s.heap / 1048576).toFixed(2)} MiB`}`;

describe('a long viewer session', () => {
  test(`${ROUNDS} rounds of loads and failed loads give their memory back`, async () => {
    const alonePage = await open();
    const alone = await sample(alonePage, true);
    await alonePage.close();
    console.log(line('alone', alone));

    const page = await open();
    const rotation: { input: Input; ok: boolean }[] = [
      ...corpusScenes.slice(0, 1).map((input) => ({ input, ok: true })),
      { input: crate, ok: true },
      { input: failures[0]!, ok: false },
      ...corpusScenes.slice(1).map((input) => ({ input, ok: true })),
      { input: failures[1]!, ok: false },
      { input: failures[2]!, ok: false },
      { input: defaultScene, ok: true },
    ];
    let first: Sample | null = null;
    let last: Sample | null = null;
    for (let round = 1; round <= ROUNDS; round++) {
      for (const { input, ok } of rotation) {
        const before = ok ? null : await sample(page);
        await drop(page, input);
        expect(await settled(page), `${input[0]!.name} in round ${round}`).toBe(ok ? 'ready' : 'error');
        if (before) {
          // A failed load keeps the scene on screen, and all it holds.
          const after = await sample(page);
          expect(after.gpuBytes).toBe(before.gpuBytes);
          expect(sceneObjects(after.objects)).toEqual(sceneObjects(before.objects));
        }
      }
      const s = await sample(page, round === 1 || round === ROUNDS);
      console.log(line(round, s));
      first ??= s;
      last = s;
      expect(s.gpuBytes, `round ${round}`).toBe(alone.gpuBytes);
      expect(sceneObjects(s.objects), `round ${round}`).toEqual(sceneObjects(alone.objects));
      // The footer shows the same live figure.
      expect(s.footer).toContain(alone.footer.split(' · ').at(-1)!);
      // Programs are compiled once per variant the rotation needs, then reused.
      expect(s.objects.programs).toBe(first.objects.programs);
    }
    const growth = last!.heap / first!.heap - 1;
    console.log(
      `soak: heap objects ${(first!.heap / 1048576).toFixed(2)} MiB after round 1, ${(last!.heap / 1048576).toFixed(2)} MiB after round ${ROUNDS} (${(growth * 100).toFixed(1)}%)`,
    );
    expect(Math.abs(growth)).toBeLessThan(0.1);
    await page.close();
  }, 1_200_000);
});

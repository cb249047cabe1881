import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { zipSync } from 'fflate';
import type { Page } from 'playwright';
import { PNG } from 'pngjs';
import { STAGE_EXAMPLES } from '../../src/stages/examples.ts';
import { boxMesh, buildFBX } from '../../src/fbx/fbx-build.ts';
import { crateTGA } from '../../scripts/default-scene.ts';
import { CORPUS, Harness, b64, drop, settled } from './screenshot-harness.ts';
import { zipBomb } from '../fuzz/bombs.ts';

const h = new Harness();
beforeAll(() => h.start(), 60_000);
afterAll(() => h.stop());

async function canvasHash(page: Page): Promise<string> {
  return page.evaluate(
    () =>
      new Promise<string>((r) =>
        requestAnimationFrame(() =>
          requestAnimationFrame(() => r((document.getElementById('view') as HTMLCanvasElement).toDataURL('image/png'))),
        ),
      ),
  );
}

const treeText = (page: Page) => page.evaluate(() => document.getElementById('tree')!.textContent ?? '');

const crateModel = () =>
  buildFBX({
    materials: [{ name: 'crate wood', diffuse: [1, 1, 1], diffuseMap: { path: 'C:\\art\\Textures\\CRATE.TGA' } }],
    nodes: [{ name: 'Dropped crate', mesh: boxMesh(), materials: ['crate wood'] }],
  });

describe('the viewer page', () => {
  test('opens on the default scene', async () => {
    const page = await h.open('', 1280, 720);
    expect(await page.evaluate(() => document.body.dataset.state)).toBe('ready');
    const tree = await treeText(page);
    for (const name of ['House', 'Ball', 'Crate', 'Tree', 'Sun', 'Camera']) expect(tree).toContain(name);
    await page.close();
  }, 120_000);

  test('dropping files (a model and its texture) shows the model, its tree and its diagnostics', async () => {
    const page = await h.open('', 1280, 720);
    await drop(page, [
      { name: 'crate.fbx', data: crateModel() },
      { name: 'crate.tga', data: crateTGA() },
    ]);
    expect(await settled(page)).toBe('ready');
    expect(await treeText(page)).toContain('Dropped_crate');
    await page.click('#filters input[value="info"]');
    const diag = await page.evaluate(() => document.getElementById('diagnostics')!.textContent);
    expect(diag).toContain('FBX_TEXTURE_RESOLVED');
    expect(diag).toContain('FBX_MESH');
    await page.close();
  }, 120_000);

  test('dropping a zip loads what is inside it', async () => {
    const page = await h.open('', 1280, 720);
    const zip = zipSync({ 'pack/crate.fbx': crateModel(), 'pack/tex/crate.tga': crateTGA() });
    await drop(page, [{ name: 'pack.zip', data: zip }]);
    expect(await settled(page)).toBe('ready');
    expect(await treeText(page)).toContain('Dropped_crate');
    await page.click('#filters input[value="info"]');
    expect(await page.evaluate(() => document.getElementById('diagnostics')!.textContent)).toContain(
      'FBX_TEXTURE_RESOLVED',
    );
    await page.close();
  }, 120_000);

  test('a dropped zip bomb ends in a typed error while the page keeps drawing frames', async () => {
    const page = await h.open('', 1280, 720);
    // A frame clock on the page: the longest gap between frames while the zip is refused.
    await page.evaluate(() => {
      const w = window as unknown as { longestGap: number };
      w.longestGap = 0;
      let last = performance.now();
      const tick = (t: number) => {
        w.longestGap = Math.max(w.longestGap, t - last);
        last = t;
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    await drop(page, [{ name: 'bomb.zip', data: zipBomb() }]);
    expect(await settled(page)).toBe('error');
    expect(await page.evaluate(() => document.getElementById('error')!.textContent)).toMatch(
      /bomb\.zip: the zip archive could not be read: bomb\/\d+\.fbx and bomb\/\d+\.fbx share their data/,
    );
    expect(await page.evaluate(() => (window as unknown as { longestGap: number }).longestGap)).toBeLessThan(1000);
    await page.close();
  }, 120_000);

  test('dropping a folder reads it recursively', async () => {
    const page = await h.open('', 1280, 720);
    // A drop whose items are a directory, as the browser's file-system entries present them.
    await page.evaluate(
      ([model, tex]) => {
        const file = (name: string, data: string) => ({
          isFile: true,
          isDirectory: false,
          name,
          file: (ok: (f: File) => void) => ok(new File([Uint8Array.from(atob(data), (c) => c.charCodeAt(0))], name)),
        });
        const dir = (name: string, children: object[]) => ({
          isFile: false,
          isDirectory: true,
          name,
          createReader: () => {
            let done = false;
            return {
              readEntries: (ok: (e: object[]) => void) => {
                ok(done ? [] : children);
                done = true;
              },
            };
          },
        });
        const root = dir('assets', [file('crate.fbx', model!), dir('textures', [file('CRATE.tga', tex!)])]);
        const e = new Event('drop', { bubbles: true, cancelable: true });
        Object.defineProperty(e, 'dataTransfer', { value: { items: [{ webkitGetAsEntry: () => root }], files: [] } });
        window.dispatchEvent(e);
      },
      [b64(crateModel()), b64(crateTGA())],
    );
    expect(await settled(page)).toBe('ready');
    await page.click('#filters input[value="info"]');
    const diag = await page.evaluate(() => document.getElementById('diagnostics')!.textContent);
    expect(diag).toContain('found at crate.tga');
    await page.close();
  }, 120_000);

  test('a broken file shows the error panel and the previous scene stays on screen', async () => {
    const page = await h.open('camera=7.4,5.6,8.8,0,0.4,0,40&size=320x240');
    const before = await canvasHash(page);
    await drop(page, [
      {
        name: 'broken.fbx',
        data: Uint8Array.from(Buffer.from('Kaydara FBX Binary  \0\x1a\0\xe8\x1c\0\0garbage', 'latin1')),
      },
    ]);
    expect(await settled(page)).toBe('error');
    expect(await page.isVisible('#error')).toBe(true);
    expect(await page.textContent('#error-message')).toMatch(/^broken\.fbx: the binary FBX 7400 file is damaged/);
    expect(await canvasHash(page)).toBe(before);
    expect(await treeText(page)).toContain('House');
    await page.close();
  }, 120_000);

  test('names from the file are shown as text, never as HTML', async () => {
    const page = await h.open('', 1280, 720);
    let dialogs = 0;
    page.on('dialog', (d) => {
      dialogs++;
      void d.dismiss();
    });
    const evil = '<img src=x onerror=alert(1)>';
    await drop(page, [
      {
        name: 'evil.fbx',
        data: buildFBX({
          materials: [{ name: evil, diffuse: [1, 0, 0] }],
          nodes: [{ name: evil, mesh: boxMesh(), materials: [evil] }],
        }),
      },
    ]);
    expect(await settled(page)).toBe('ready');
    const tree = await treeText(page);
    expect(tree).toContain('<img');
    expect(await page.evaluate(() => document.querySelectorAll('#tree img, #diagnostics img').length)).toBe(0);
    await page.waitForTimeout(200);
    expect(dialogs).toBe(0);
    await page.close();
  }, 120_000);

  test('?camera, ?mode and ?size give exact, repeatable framing', async () => {
    const q = 'camera=7.4,5.6,8.8,0,0.4,0,40&mode=normals&size=200x150&grid=0&ui=0';
    const a = await h.open(q, 400, 300);
    const b = await h.open(q, 400, 300);
    expect(
      await a.evaluate(() => [
        document.getElementById('view')!.clientWidth,
        (document.getElementById('view') as HTMLCanvasElement).width,
      ]),
    ).toEqual([200, 200]);
    expect(await canvasHash(a)).toBe(await canvasHash(b));
    await a.close();
    await b.close();
  }, 120_000);
});

// ---- stage sets and the shader lab ----------------------------------------------------

const STAGE_VIEW = 'camera=7.4,5.6,8.8,0,0.4,0,40&size=320x240&grid=0';
const SHADERS = join(import.meta.dirname, '../../shaders');

/** Pixels that differ between two captures of the same size. */
function differing(a: Buffer, b: Buffer): number {
  const pa = PNG.sync.read(a).data;
  const pb = PNG.sync.read(b).data;
  let n = 0;
  for (let i = 0; i < pa.length; i += 4) if (pa[i] !== pb[i] || pa[i + 1] !== pb[i + 1] || pa[i + 2] !== pb[i + 2]) n++;
  return n;
}

/** Pixels of a capture that are not the page's background (#16181d), or that are `rgb` exactly. */
function pixelsOf(png: Buffer, rgb?: [number, number, number]): number {
  const d = PNG.sync.read(png).data;
  const [r, g, b] = rgb ?? [0x16, 0x18, 0x1d];
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if ((d[i] === r && d[i + 1] === g && d[i + 2] === b) === !!rgb) n++;
  return n;
}

const labStatus = (page: Page, status: 'ok' | 'error') =>
  page.waitForSelector(`#lab[data-status="${status}"]`, { timeout: 30_000 });
const tabFiles = (page: Page) => page.$$eval('#lab-tabs .tab', (ts) => ts.map((t) => (t as HTMLElement).dataset.file));
const shownTab = (page: Page) =>
  page.$eval('#lab-tabs .tab[aria-selected="true"]', (t) => (t as HTMLElement).dataset.file);
const stageNames = (page: Page) =>
  page.evaluate(
    () =>
      (
        window as unknown as { valo: { viewer: { renderer: { stages: { name: string }[] | null } } } }
      ).valo.viewer.renderer.stages?.map((f) => f.name) ?? null,
  );
const editor = (page: Page) => page.locator('#lab-editors .editor:not([hidden]) textarea');

/** Puts the caret at the end of a 1-based line of the shown editor. */
async function caretAtEndOfLine(page: Page, line: number): Promise<void> {
  await editor(page).evaluate((t, n) => {
    const ta = t as HTMLTextAreaElement;
    const end = ta.value.split('\n').slice(0, n).join('\n').length;
    ta.focus();
    ta.setSelectionRange(end, end);
  }, line);
}

/** Opens the page as Harness.open does, watching for page errors and dialogs from the start. */
async function openWatched(query: string): Promise<{ page: Page; seen: { errors: string[]; dialogs: number } }> {
  const page = await h.browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  const seen = { errors: [] as string[], dialogs: 0 };
  page.on('pageerror', (e) => seen.errors.push(e.message));
  page.on('dialog', (d) => {
    seen.dialogs++;
    void d.dismiss();
  });
  await page.goto(`${h.url}?${query}`);
  expect(await settled(page)).toBe('ready');
  return { page, seen };
}

describe('stage sets and the shader lab', () => {
  test('each Stages entry of the mode menu draws its example set; ?stages= does the same; a mode or its key goes back', async () => {
    const { page, seen } = await openWatched(STAGE_VIEW);
    const phong = await Harness.capture(page);
    expect(
      await page.$$eval('#stage-options option:not([hidden])', (os) => os.map((o) => (o as HTMLOptionElement).value)),
    ).toEqual(STAGE_EXAMPLES.map((e) => `stages:${e.id}`));
    const frames: Record<string, Buffer> = {};
    for (const ex of STAGE_EXAMPLES) {
      await page.selectOption('#mode', `stages:${ex.id}`);
      frames[ex.id] = await Harness.capture(page);
      expect(await page.inputValue('#mode')).toBe(`stages:${ex.id}`);
      expect(await stageNames(page)).toEqual(ex.files.map((f) => basename(f)));
      // Every example has a tessellation or geometry stage: emulated on WebGL2.
      expect(await page.textContent('#lab-emulation')).toContain('Emulated on WebGL2');
      expect(await page.evaluate(() => document.querySelector('#lab-error')!.hasAttribute('hidden'))).toBe(true);
      expect(pixelsOf(frames[ex.id]!), ex.id).toBeGreaterThan(2000);
    }
    // The lighting mode stays: the sets are lit as the phong frame is.
    expect(
      await page.evaluate(() =>
        (window as unknown as { valo: { viewer: { getMode(): string } } }).valo.viewer.getMode(),
      ),
    ).toBe('three');
    expect(differing(phong, frames['explode']!)).toBeGreaterThan(1000);
    expect(differing(phong, frames['quad-patch']!)).toBeGreaterThan(1000);
    expect(differing(phong, frames['points']!)).toBeGreaterThan(1000);

    await page.selectOption('#mode', 'three');
    expect(await stageNames(page)).toBeNull();
    expect(differing(phong, await Harness.capture(page))).toBe(0);
    // Keys 1-8 are the normal modes (1 the default, three), from a stage set too.
    await page.selectOption('#mode', 'stages:explode');
    await page.focus('#view');
    await page.keyboard.press('1');
    expect(await page.inputValue('#mode')).toBe('three');
    expect(await stageNames(page)).toBeNull();

    const { page: fromUrl, seen: urlSeen } = await openWatched(`${STAGE_VIEW}&stages=explode`);
    expect(await fromUrl.inputValue('#mode')).toBe('stages:explode');
    expect(differing(frames['explode']!, await Harness.capture(fromUrl))).toBe(0);
    expect([...seen.errors, ...urlSeen.errors]).toEqual([]);
    expect(seen.dialogs + urlSeen.dialogs).toBe(0);
    await fromUrl.close();
    await page.close();
  }, 180_000);

  test('the lab: a syntax error names its file and line and marks the line, the picture stays; fixing it recovers', async () => {
    const { page, seen } = await openWatched(STAGE_VIEW);
    await page.click('#lab-fold');
    // A normal mode: the mode's own shaders, with the hint.
    expect(await tabFiles(page)).toEqual(['mesh.vert', 'mesh.frag']);
    expect(await page.isVisible('#lab-hint')).toBe(true);
    expect(await page.textContent('#lab-hint')).toContain('custom stages');
    expect(await page.textContent('#lab-emulation')).toContain('Mode shaders');

    await page.selectOption('#mode', 'stages:quad-patch');
    const good = await Harness.capture(page);
    expect(await tabFiles(page)).toEqual(['world.vert', 'quad-patch.tesc', 'quad-patch.tese', 'quad-patch.frag']);
    expect(await page.isVisible('#lab-hint')).toBe(false);

    await page.click('#lab-tabs .tab[data-file="quad-patch.tese"]');
    const source = readFileSync(join(SHADERS, 'stages/quad-patch.tese'), 'utf8');
    const mainLine = source.split('\n').findIndex((l) => l.startsWith('void main()')) + 1;
    await caretAtEndOfLine(page, mainLine);
    // One input event for the whole insertion: SwiftShader's tessellated frames make each key slow.
    const typed = '\n  float oops = ;';
    await page.keyboard.insertText(typed);
    await labStatus(page, 'error');
    const bad = mainLine + 1;
    expect(await page.textContent('#lab-error')).toMatch(new RegExp(`^quad-patch\\.tese:${bad}: `));
    expect(
      await page.$eval('#lab-error', (e) => [(e as HTMLElement).dataset.file, (e as HTMLElement).dataset.line]),
    ).toEqual(['quad-patch.tese', String(bad)]);
    expect(await shownTab(page)).toBe('quad-patch.tese');
    expect(
      await page.$$eval('#lab-editors .editor:not([hidden]) .gutter .error-line', (ls) => ls.map((l) => l.textContent)),
    ).toEqual([String(bad)]);
    expect(await page.isVisible('#lab-editors .editor:not([hidden]) .band')).toBe(true);
    // The previous stages stay in use and on screen.
    expect(await stageNames(page)).toEqual(['world.vert', 'quad-patch.tesc', 'quad-patch.tese', 'quad-patch.frag']);
    expect(differing(good, await Harness.capture(page))).toBe(0);

    await editor(page).evaluate((t, n) => {
      const ta = t as HTMLTextAreaElement;
      ta.setSelectionRange(ta.selectionEnd - n, ta.selectionEnd);
    }, typed.length);
    await page.keyboard.press('Backspace');
    await labStatus(page, 'ok');
    expect(await page.isVisible('#lab-error')).toBe(false);
    expect(await page.$$eval('.gutter .error-line', (ls) => ls.length)).toBe(0);
    expect(await editor(page).inputValue()).toBe(source);
    expect(await page.inputValue('#mode')).toBe('stages:quad-patch');
    expect(differing(good, await Harness.capture(page))).toBe(0);
    expect(seen.errors).toEqual([]);
    expect(seen.dialogs).toBe(0);
    await page.close();
  }, 180_000);

  test("the lab: editing the mode shaders makes a custom set, Reset goes back; Load files… links the user's files", async () => {
    const { page, seen } = await openWatched(STAGE_VIEW);
    const phong = await Harness.capture(page);
    await page.click('#lab-fold');
    await page.click('#lab-tabs .tab[data-file="mesh.frag"]');
    await editor(page).press('Control+End');
    await page.keyboard.type('\n// mine');
    await labStatus(page, 'ok');
    await page.waitForFunction(() => (document.getElementById('mode') as HTMLSelectElement).value === 'stages:custom');
    expect(await stageNames(page)).toEqual(['mesh.vert', 'mesh.frag']);
    expect(await page.isVisible('#lab-hint')).toBe(false);
    expect(await page.textContent('#lab-emulation')).toContain('All stages in hardware');
    expect(pixelsOf(await Harness.capture(page))).toBeGreaterThan(2000);
    await page.click('#lab-reset');
    expect(await page.inputValue('#mode')).toBe('three');
    expect(await stageNames(page)).toBeNull();
    expect(await editor(page).inputValue()).not.toContain('// mine');

    const vert = {
      name: 'world.vert',
      mimeType: 'text/plain',
      buffer: readFileSync(join(SHADERS, 'stages/world.vert')),
    };
    const frag = (body: string) => ({
      name: 'solid.frag',
      mimeType: 'text/plain',
      buffer: Buffer.from(`// every fragment red\nout vec4 fragColor;\n${body}\n`),
    });
    // An error in the second file: its tab is shown and its line marked; the mode still draws.
    await page.setInputFiles('#lab-picker', [frag('void main() { fragColor = vec4(1.0, 0.0, 0.0, 1.0) }'), vert]);
    await labStatus(page, 'error');
    expect(await tabFiles(page)).toEqual(['world.vert', 'solid.frag']);
    expect(await page.textContent('#lab-error')).toMatch(/^solid\.frag:3: /);
    expect(await shownTab(page)).toBe('solid.frag');
    expect(
      await page.$$eval('#lab-editors .editor:not([hidden]) .gutter .error-line', (ls) => ls.map((l) => l.textContent)),
    ).toEqual(['3']);
    expect(await stageNames(page)).toBeNull();
    expect(await page.inputValue('#mode')).toBe('three');
    expect(differing(phong, await Harness.capture(page))).toBe(0);

    await page.setInputFiles('#lab-picker', [vert, frag('void main() { fragColor = vec4(1.0, 0.0, 0.0, 1.0); }')]);
    await labStatus(page, 'ok');
    expect(await stageNames(page)).toEqual(['world.vert', 'solid.frag']);
    expect(await page.inputValue('#mode')).toBe('stages:custom');
    expect(pixelsOf(await Harness.capture(page), [255, 0, 0])).toBeGreaterThan(5000);
    await page.selectOption('#mode', 'three');
    expect(differing(phong, await Harness.capture(page))).toBe(0);
    expect(seen.errors).toEqual([]);
    expect(seen.dialogs).toBe(0);
    await page.close();
  }, 180_000);
});

describe.skipIf(!existsSync(CORPUS))('the viewer with corpus files', () => {
  test('dropping Samba Dancing shows the character; dropping a fuzz file shows the error panel', async () => {
    const page = await h.open('', 1280, 720);
    await drop(page, [
      { name: 'Samba Dancing.fbx', data: readFileSync(join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx')) },
    ]);
    expect(await settled(page)).toBe('ready');
    const stats = await page.textContent('#stats');
    expect(Number((/([\d,]+) triangles/.exec(stats ?? '')?.[1] ?? '0').replace(/,/g, ''))).toBeGreaterThan(50_000);
    await drop(page, [{ name: 'fuzz_0010.fbx', data: readFileSync(join(CORPUS, 'ufbx/fuzz/fuzz_0010.fbx')) }]);
    expect(await settled(page)).toBe('error');
    expect(await page.isVisible('#error')).toBe(true);
    expect(await page.textContent('#error-message')).toContain('fuzz_0010.fbx');
    await page.close();
  }, 180_000);

  test('an animated file plays; the timeline works with the mouse and the keyboard; ?clip= and ?time= hold a pose', async () => {
    const page = await h.open('', 1280, 720);
    await drop(page, [
      { name: 'Samba Dancing.fbx', data: readFileSync(join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx')) },
    ]);
    expect(await settled(page)).toBe('ready');
    const state = () =>
      page.evaluate(() => {
        const p = (
          window as unknown as {
            valo: { viewer: { player: { time: number; frame: number; playing: boolean; clip: { name: string } } } };
          }
        ).valo.viewer.player;
        return {
          time: p.time,
          frame: p.frame,
          playing: p.playing,
          clip: p.clip.name,
          clock: document.getElementById('clock')!.textContent,
        };
      });
    expect(await page.isVisible('#timeline')).toBe(true);
    expect(await page.$$eval('#clip option', (o) => o.map((x) => x.textContent))).toEqual(['Take 001', 'mixamo.com']);
    // It plays the file's active clip on its own.
    const a = await state();
    await page.waitForTimeout(600);
    const b = await state();
    expect([a.clip, b.playing]).toEqual(['mixamo.com', true]);
    expect(b.time).toBeGreaterThan(a.time);
    const moving = await canvasHash(page);
    // Space pauses, and the picture holds.
    await page.locator('#view').focus();
    await page.keyboard.press('Space');
    const paused = await state();
    expect(paused.playing).toBe(false);
    await page.waitForTimeout(300);
    expect((await state()).time).toBe(paused.time);
    expect(await canvasHash(page)).toBe(await canvasHash(page));
    // . and , step one frame (30 fps) forward and back.
    await page.keyboard.press('.');
    expect((await state()).frame).toBe(paused.frame + 1);
    await page.keyboard.press(',');
    await page.keyboard.press(',');
    expect((await state()).frame).toBe(paused.frame - 1);
    // A click halfway along the scrub bar goes to the middle of the 18.2 s clip.
    const bar = (await page.locator('#scrub').boundingBox())!;
    await page.mouse.click(bar.x + bar.width / 2, bar.y + bar.height / 2);
    const middle = await state();
    expect(Math.abs(middle.time - 9.1)).toBeLessThan(0.6);
    expect(middle.clock).toMatch(/^\d+\.\d{3} s · frame \d+ \/ 546$/);
    expect(await canvasHash(page)).not.toBe(moving);
    // The play button plays again; the animated nodes are marked in the tree.
    await page.click('#play');
    expect((await state()).playing).toBe(true);
    expect(await page.$$eval('#tree .row.animated', (r) => r.length)).toBeGreaterThan(50);
    await page.close();

    // ?clip= and ?time= in the address: paused at that pose, the same picture twice.
    const q = `model=/__corpus/threejs-via-cx20/Samba%20Dancing.fbx&clip=mixamo.com&time=2.5&size=320x240&camera=0,110,420,0,95,0,40`;
    const shots: string[] = [];
    for (let i = 0; i < 2; i++) {
      const p2 = await h.open(q, 800, 600);
      expect(await settled(p2)).toBe('ready');
      const s2 = await p2.evaluate(() => {
        const p = (window as unknown as { valo: { viewer: { player: { time: number; playing: boolean } } } }).valo
          .viewer.player;
        return [p.time, p.playing];
      });
      expect(s2).toEqual([2.5, false]);
      shots.push(await canvasHash(p2));
      await p2.close();
    }
    expect(shots[0]).toBe(shots[1]);
  }, 240_000);

  test('a clip keeps playing while another file loads, until that file replaces the scene', async () => {
    // A small canvas, no shadow pass and no multisampling, so that frames are short next to the
    // load they must keep coming through.
    const page = await h.open('model=/__corpus/threejs-via-cx20/Samba%20Dancing.fbx&shadows=0&antialias=0', 480, 360);
    expect(await settled(page)).toBe('ready');
    // Load Head_69 (3 MB) while Samba plays: sample the player's clock on every frame.
    const samples = await page.evaluate(async () => {
      const w = window as unknown as {
        valo: {
          load: (i: unknown, what: string) => Promise<void>;
          viewer: { player: { time: number; clip: { name: string } } | null };
        };
      };
      const res = await fetch('/__corpus/threejs-via-cx20/Head_69.fbx');
      const data = await res.arrayBuffer();
      const out: { at: number; time: number; clip: string }[] = [];
      let going = true;
      const tick = () => {
        const p = w.valo.viewer.player;
        out.push({ at: performance.now(), time: p?.time ?? -1, clip: p?.clip.name ?? '' });
        if (going) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      const start = performance.now();
      const startTime = w.valo.viewer.player?.time ?? -1;
      await w.valo.load([{ name: 'Head_69.fbx', data }], 'Head_69.fbx');
      const end = performance.now();
      going = false;
      return { out, start, startTime, end, after: w.valo.viewer.player?.clip.name };
    });
    // The frames drawn while the other file was read and parsed: how many depends on how long
    // the load took on this machine (one on a fast one), so what is held is that from the
    // load's start to its end no second went by without one.
    const during = samples.out.filter((s) => s.clip === 'mixamo.com' && s.at >= samples.start);
    expect(during.length).toBeGreaterThanOrEqual(1);
    const times = [samples.start, ...during.map((s) => s.at), samples.end];
    const gaps = times.slice(1).map((t, i) => t - times[i]!);
    expect(Math.max(...gaps)).toBeLessThan(1000);
    // ... and the dance went on in them: its clock moved on every frame (a frame's step is
    // capped at 0.1 s, so how far it moved is not the wall clock's measure; it may wrap, as
    // the clip loops).
    const clock = [samples.startTime, ...during.map((s) => s.time)];
    const steps = clock.slice(1).map((t, i) => t - clock[i]!);
    expect(steps.filter((d) => d === 0)).toEqual([]);
    // Then the new scene's own clips: Head_69's first.
    expect(samples.after).toBe('_An');
    await page.close();
  }, 180_000);

  test('a context lost in the middle of a load ends, once it is back, in the loaded scene', async () => {
    const files = [
      { name: 'crate.fbx', data: crateModel() },
      { name: 'crate.tga', data: crateTGA() },
    ];
    const plain = await h.open('grid=0', 480, 360);
    await drop(plain, files);
    expect(await settled(plain)).toBe('ready');
    const expected = await canvasHash(plain);
    await plain.close();

    const page = await h.open('grid=0', 480, 360);
    await drop(page, files);
    // Lost while the worker parses, back a little later: the page then shows the new scene.
    await page.evaluate(async () => {
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      const ext = (canvas.getContext('webgl2') as WebGL2RenderingContext).getExtension('WEBGL_lose_context')!;
      const event = (type: string) =>
        new Promise<void>((r) => canvas.addEventListener(type, () => setTimeout(r, 0), { once: true }));
      const lost = event('webglcontextlost');
      ext.loseContext();
      await lost;
      await new Promise((r) => setTimeout(r, 150));
      const restored = event('webglcontextrestored');
      ext.restoreContext();
      await restored;
    });
    expect(await settled(page)).toBe('ready');
    expect(await treeText(page)).toContain('Dropped_crate');
    expect(await canvasHash(page)).toBe(expected);
    await page.close();
  }, 120_000);
});

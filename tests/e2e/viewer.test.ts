import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { zipSync } from 'fflate';
import type { Page } from 'playwright';
import { boxMesh, buildFBX } from '../../src/fbx/fbx-build.ts';
import { crateTGA } from '../../scripts/default-scene.ts';
import { CORPUS, Harness } from './screenshot-harness.ts';

const h = new Harness();
beforeAll(() => h.start(), 60_000);
afterAll(() => h.stop());

const b64 = (b: Uint8Array) => Buffer.from(b).toString('base64');

/** Drops files on the page the way a person does: a drop event carrying a DataTransfer. */
async function drop(page: Page, files: { name: string; data: Uint8Array }[]): Promise<void> {
  await page.evaluate((list) => {
    const dt = new DataTransfer();
    for (const f of list) dt.items.add(new File([Uint8Array.from(atob(f.data), (c) => c.charCodeAt(0))], f.name));
    window.dispatchEvent(new DragEvent('dragenter', { dataTransfer: dt, bubbles: true, cancelable: true }));
    window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, files.map((f) => ({ name: f.name, data: b64(f.data) })));
}

async function settled(page: Page): Promise<string> {
  await page.waitForFunction(() => document.body.dataset.state !== 'loading', undefined, { timeout: 90_000 });
  return (await page.evaluate(() => document.body.dataset.state))!;
}

async function canvasHash(page: Page): Promise<string> {
  return page.evaluate(
    () =>
      new Promise<string>((r) =>
        requestAnimationFrame(() => requestAnimationFrame(() => r((document.getElementById('view') as HTMLCanvasElement).toDataURL('image/png')))),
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
    expect(await page.evaluate(() => document.getElementById('diagnostics')!.textContent)).toContain('FBX_TEXTURE_RESOLVED');
    await page.close();
  }, 120_000);

  test('dropping a folder reads it recursively', async () => {
    const page = await h.open('', 1280, 720);
    // A drop whose items are a directory, as the browser's file-system entries present them.
    await page.evaluate(
      ([model, tex]) => {
        const file = (name: string, data: string) => ({
          isFile: true, isDirectory: false, name,
          file: (ok: (f: File) => void) => ok(new File([Uint8Array.from(atob(data), (c) => c.charCodeAt(0))], name)),
        });
        const dir = (name: string, children: object[]) => ({
          isFile: false, isDirectory: true, name,
          createReader: () => {
            let done = false;
            return { readEntries: (ok: (e: object[]) => void) => { ok(done ? [] : children); done = true; } };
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
    await drop(page, [{ name: 'broken.fbx', data: Uint8Array.from(Buffer.from('Kaydara FBX Binary  \0\x1a\0\xe8\x1c\0\0garbage', 'latin1')) }]);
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
    await drop(page, [{ name: 'evil.fbx', data: buildFBX({ materials: [{ name: evil, diffuse: [1, 0, 0] }], nodes: [{ name: evil, mesh: boxMesh(), materials: [evil] }] }) }]);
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
    expect(await a.evaluate(() => [document.getElementById('view')!.clientWidth, (document.getElementById('view') as HTMLCanvasElement).width])).toEqual([200, 200]);
    expect(await canvasHash(a)).toBe(await canvasHash(b));
    await a.close();
    await b.close();
  }, 120_000);
});

describe.skipIf(!existsSync(CORPUS))('the viewer with corpus files', () => {
  test('dropping Samba Dancing shows the character; dropping a fuzz file shows the error panel', async () => {
    const page = await h.open('', 1280, 720);
    await drop(page, [{ name: 'Samba Dancing.fbx', data: readFileSync(join(CORPUS, 'threejs-via-cx20/Samba Dancing.fbx')) }]);
    expect(await settled(page)).toBe('ready');
    const stats = await page.textContent('#stats');
    expect(Number((/([\d,]+) triangles/.exec(stats ?? '')?.[1] ?? '0').replace(/,/g, ''))).toBeGreaterThan(50_000);
    await drop(page, [{ name: 'fuzz_0010.fbx', data: readFileSync(join(CORPUS, 'ufbx/fuzz/fuzz_0010.fbx')) }]);
    expect(await settled(page)).toBe('error');
    expect(await page.isVisible('#error')).toBe(true);
    expect(await page.textContent('#error-message')).toContain('fuzz_0010.fbx');
    await page.close();
  }, 180_000);
});

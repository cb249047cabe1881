import { afterAll, beforeAll, expect, test } from 'vitest';
import { createServer, type ViteDevServer } from 'vite';
import { chromium, type Browser } from 'playwright';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium';

let server: ViteDevServer;
let browser: Browser;
let url: string;

beforeAll(async () => {
  // The same server `npm start` runs, on a free port.
  server = await createServer({
    configFile: 'vite.config.ts',
    server: { port: 0, strictPort: false },
    logLevel: 'silent',
  });
  await server.listen();
  url = server.resolvedUrls!.local[0]!;
  browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
}, 60000);

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

test('the page npm start serves renders the lit default scene', async () => {
  expect(url).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/$/);
  const page = await browser.newPage({ viewport: { width: 640, height: 360 }, deviceScaleFactor: 1 });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state === 'ready', undefined, { timeout: 30000 });
  const summary = await page.evaluate(() => {
    const c = document.querySelector('canvas')!;
    const g = document.createElement('canvas');
    g.width = c.width;
    g.height = c.height;
    const c2d = g.getContext('2d')!;
    c2d.drawImage(c, 0, 0);
    const d = c2d.getImageData(0, 0, g.width, g.height).data;
    const colours = new Set<number>();
    let lit = 0;
    for (let i = 0; i < d.length; i += 4) {
      colours.add((d[i]! >> 3) * 1024 + (d[i + 1]! >> 3) * 32 + (d[i + 2]! >> 3));
      if (d[i]! + d[i + 1]! + d[i + 2]! > 300) lit++;
    }
    return { colours: colours.size, lit, stats: document.querySelector('#stats')!.textContent };
  });
  expect(errors).toEqual([]);
  // Lit, shaded objects give many distinct colours; a blank or flat canvas gives a handful.
  expect(summary.colours).toBeGreaterThan(40);
  expect(summary.lit).toBeGreaterThan(500);
  expect(summary.stats).toMatch(/\d+ draws/);
  expect(await page.textContent('#tree')).toContain('House');
}, 60000);

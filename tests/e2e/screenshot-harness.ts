// Screenshot tests: the viewer page in Debian's Chromium at a fixed size, device pixel
// ratio 1 and fixed camera, compared with PNG goldens by pixelmatch.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer, type Plugin, type ViteDevServer } from 'vite';
import { chromium, type Browser, type Page } from 'playwright';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium.ts';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const CORPUS = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));
export const FAILURES = join(ROOT, 'tests/__failures__');
export const UPDATE = process.env.UPDATE_GOLDENS === '1';
/** pixelmatch's per-pixel colour threshold, and the share of pixels allowed to differ. */
export const THRESHOLD = 0.01;
export const MAX_DIFF_FRACTION = 0.0001;

/** Serves a folder under a path prefix, so the page loads its files from its own origin. */
function dirRoute(prefix: string, dir: string): Plugin {
  return {
    name: `valo-test-files${prefix.replace(/\W/g, '-')}`,
    configureServer(s) {
      s.middlewares.use(prefix, (req, res, next) => {
        const path = join(dir, decodeURIComponent((req.url ?? '').split('?')[0]!));
        if (!path.startsWith(dir) || !existsSync(path)) return next();
        res.setHeader('content-type', 'application/octet-stream');
        res.end(readFileSync(path));
      });
    },
  };
}

export class Harness {
  server!: ViteDevServer;
  browser!: Browser;
  url!: string;

  /** `routes` maps more path prefixes to folders, beside ../shared/corpus at /__corpus/. */
  async start(routes: Record<string, string> = {}): Promise<void> {
    this.server = await createServer({
      configFile: join(ROOT, 'vite.config.ts'),
      server: { port: 0, strictPort: false, hmr: false },
      logLevel: 'silent',
      plugins: [dirRoute('/__corpus/', CORPUS), ...Object.entries(routes).map(([p, d]) => dirRoute(p, d))],
    });
    await this.server.listen();
    this.url = this.server.resolvedUrls!.local[0]!;
    this.browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
  }

  async stop(): Promise<void> {
    await this.browser?.close();
    await this.server?.close();
  }

  async open(query: string, width = 480, height = 360): Promise<Page> {
    const page = await this.browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
    await page.goto(`${this.url}?${query}`);
    await page.waitForFunction(() => document.body.dataset.state !== 'loading', undefined, { timeout: 90_000 });
    return page;
  }

  /** The canvas' drawing buffer as PNG bytes, two frames after the page said ready. */
  static async capture(page: Page): Promise<Buffer> {
    const url = await page.evaluate(
      () =>
        new Promise<string>((r) =>
          requestAnimationFrame(() =>
            requestAnimationFrame(() =>
              r((document.getElementById('view') as HTMLCanvasElement).toDataURL('image/png')),
            ),
          ),
        ),
    );
    return Buffer.from(url.split(',')[1]!, 'base64');
  }
}

export const b64 = (b: Uint8Array) => Buffer.from(b).toString('base64');

/** Drops files on the page the way a person does: a drop event carrying a DataTransfer. */
export async function drop(page: Page, files: { name: string; data: Uint8Array }[]): Promise<void> {
  await page.evaluate(
    (list) => {
      const dt = new DataTransfer();
      for (const f of list) dt.items.add(new File([Uint8Array.from(atob(f.data), (c) => c.charCodeAt(0))], f.name));
      window.dispatchEvent(new DragEvent('dragenter', { dataTransfer: dt, bubbles: true, cancelable: true }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    },
    files.map((f) => ({ name: f.name, data: b64(f.data) })),
  );
}

/** Waits until the page has finished loading; its state then: ready or error. */
export async function settled(page: Page): Promise<string> {
  await page.waitForFunction(() => document.body.dataset.state !== 'loading', undefined, { timeout: 90_000 });
  return (await page.evaluate(() => document.body.dataset.state))!;
}

export interface Comparison {
  differing: number;
  total: number;
  fraction: number;
  ok: boolean;
  written?: string;
}

/** Compares with a golden; writes actual and diff images on failure, or the golden when updating. */
export function compareGolden(actualPng: Buffer, golden: string): Comparison {
  if (UPDATE || !existsSync(golden)) {
    if (!UPDATE) throw new Error(`missing golden ${golden}; run npm run test:update-goldens`);
    mkdirSync(dirname(golden), { recursive: true });
    writeFileSync(golden, actualPng);
    return { differing: 0, total: 0, fraction: 0, ok: true, written: golden };
  }
  const a = PNG.sync.read(actualPng);
  const g = PNG.sync.read(readFileSync(golden));
  const total = a.width * a.height;
  if (a.width !== g.width || a.height !== g.height) return { differing: total, total, fraction: 1, ok: false };
  const diff = new PNG({ width: a.width, height: a.height });
  const differing = pixelmatch(a.data, g.data, diff.data, a.width, a.height, { threshold: THRESHOLD });
  const fraction = differing / total;
  const ok = fraction <= MAX_DIFF_FRACTION;
  if (!ok) {
    const base = join(FAILURES, golden.slice(join(ROOT, 'tests/goldens/').length).replace(/\.png$/, ''));
    mkdirSync(dirname(base), { recursive: true });
    writeFileSync(`${base}.actual.png`, actualPng);
    writeFileSync(`${base}.diff.png`, PNG.sync.write(diff));
    console.log(
      `screenshot mismatch: ${(fraction * 100).toFixed(3)}% of pixels; actual and diff written to ${dirname(base)}`,
    );
  }
  return { differing, total, fraction, ok };
}

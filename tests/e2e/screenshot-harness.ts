// The viewer page's own tests: its dev server (web/ from the sources) in Debian's Chromium,
// driven as a person drives it (drops, clicks). Screenshots against goldens go through
// valo/testing instead (screenshots.test.ts), as users' do.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer, type Plugin, type ViteDevServer } from 'vite';
import { chromium, type Browser, type Page } from 'playwright';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium.ts';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const CORPUS = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));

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

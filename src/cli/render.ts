import { createServer, type IncomingMessage, type ServerResponse } from 'node:http';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { writeFile } from 'node:fs/promises';
import { dirname, extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { AddressInfo } from 'node:net';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from './chromium.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));

export interface RenderOptions {
  files: string[];
  out: string;
  width: number;
  height: number;
  camera?: string;
  mode?: string;
  background?: string;
  grid?: boolean;
  /** Colour maps block-compressed (RendererOptions.compressTextures). */
  compressTextures?: boolean;
  /** Stage files (.vert, .tesc, .tese, .geom, .frag) linked in place of the mode's shaders. */
  shaders?: string[];
  /** `wasm` draws with the C++ twin's web build (npm run build:wasm) instead of the TS core. */
  core?: 'ts' | 'wasm';
  timeoutMs?: number;
}

export class RenderLoadError extends Error {}

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.fbx': 'application/octet-stream',
  '.valo': 'application/octet-stream',
};

/** Serves one directory without leaving it. */
function serveDir(dir: string, url: string, res: ServerResponse): boolean {
  const path = normalize(join(dir, decodeURIComponent(url.split('?')[0]!)));
  if (!path.startsWith(dir + sep) && path !== dir) return false;
  if (!existsSync(path) || !statSync(path).isFile()) return false;
  res.writeHead(200, { 'content-type': TYPES[extname(path).toLowerCase()] ?? 'application/octet-stream' });
  res.end(readFileSync(path));
  return true;
}

/**
 * The viewer page and the models on a loopback address: the built page from dist/web when
 * there is one, otherwise vite's dev server over web/. Models are served from their own
 * folders under /__valo/models/N/, so textures beside them resolve as on a web server.
 */
async function startServer(
  files: string[],
  shaders: string[] = [],
): Promise<{ url: string; close: () => Promise<void> }> {
  const dirs = files.map((f) => dirname(resolve(f)));
  const shaderDirs = shaders.map((f) => dirname(resolve(f)));
  const models = (req: IncomingMessage, res: ServerResponse): boolean => {
    const m = /^\/__valo\/(models|shaders)\/(\d+)(\/.*)$/.exec(req.url ?? '');
    const dir = m ? (m[1] === 'models' ? dirs : shaderDirs)[Number(m[2])] : undefined;
    return !!(m && dir && serveDir(dir, m[3]!, res));
  };
  const built = join(ROOT, 'dist/web');
  if (existsSync(join(built, 'index.html'))) {
    const server = createServer((req, res) => {
      if (models(req, res)) return;
      const url = req.url === '/' || req.url?.startsWith('/?') ? '/index.html' : (req.url ?? '/');
      if (!serveDir(built, url, res)) {
        res.writeHead(404);
        res.end();
      }
    });
    await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
    const { port } = server.address() as AddressInfo;
    return { url: `http://127.0.0.1:${port}/`, close: () => new Promise((r) => server.close(() => r())) };
  }
  const { createServer: createVite } = await import('vite');
  const vite = await createVite({
    configFile: join(ROOT, 'vite.config.ts'),
    server: { port: 0, strictPort: false, hmr: false },
    logLevel: 'silent',
    // Ahead of vite's own middleware, which would answer every path with the page.
    plugins: [
      {
        name: 'valo-models',
        configureServer: (s) => void s.middlewares.use((req, res, next) => (models(req, res) ? undefined : next())),
      },
    ],
  });
  await vite.listen();
  return { url: vite.resolvedUrls!.local[0]!, close: () => vite.close() };
}

/** Renders files through the viewer page in headless Chromium and writes a PNG. */
export async function render(o: RenderOptions): Promise<void> {
  const { chromium } = await import('playwright');
  const server = await startServer(o.files, o.shaders);
  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
  try {
    const page = await browser.newPage({ viewport: { width: o.width, height: o.height }, deviceScaleFactor: 1 });
    const q = new URLSearchParams();
    o.files.forEach((f, i) => q.append('model', `/__valo/models/${i}/${encodeURIComponent(f.split(/[\\/]/).pop()!)}`));
    q.set('size', `${o.width}x${o.height}`);
    q.set('grid', o.grid ? '1' : '0');
    q.set('ui', '0');
    if (o.camera) q.set('camera', o.camera);
    if (o.mode) q.set('mode', o.mode);
    if (o.background) q.set('background', o.background);
    if (o.compressTextures) q.set('compressTextures', '1');
    if (o.core === 'wasm') q.set('core', 'wasm');
    (o.shaders ?? []).forEach((f, i) =>
      q.append('shader', `/__valo/shaders/${i}/${encodeURIComponent(f.split(/[\\/]/).pop()!)}`),
    );
    await page.goto(`${server.url}?${q}`);
    await page.waitForFunction(
      () => document.body.dataset.state === 'ready' || document.body.dataset.state === 'error',
      undefined,
      { timeout: o.timeoutMs ?? 120_000 },
    );
    if ((await page.evaluate(() => document.body.dataset.state)) === 'error') {
      throw new RenderLoadError((await page.textContent('#error-message')) ?? 'the model could not be loaded');
    }
    // Two more frames, then read the drawing buffer itself.
    const dataUrl = await page.evaluate(
      () =>
        new Promise<string>((r) =>
          requestAnimationFrame(() =>
            requestAnimationFrame(() =>
              r((document.getElementById('view') as HTMLCanvasElement).toDataURL('image/png')),
            ),
          ),
        ),
    );
    await writeFile(o.out, Buffer.from(dataUrl.split(',')[1]!, 'base64'));
  } finally {
    await browser.close();
    await server.close();
  }
}

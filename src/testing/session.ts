// One Chromium, one viewer page, many renders: the page keeps its compiled programs and its
// warm FBX worker from one render to the next. The command line and valo/testing share it.
import type { Browser, Page } from 'puppeteer-core';
import { ValoError } from '../errors.js';
import { chromiumArgs, findChromium } from './chromium.js';
import { PageServer } from './page-server.js';
import type { RenderJob, RenderOutcome } from './protocol.js';

/** Who draws: Chromium with the viewer page (the default), or headless-gl in this process (valo/node). */
export type EngineName = 'chromium' | 'gl';

export interface SessionOptions {
  /** `gl`: headless-gl in this Node process, with no browser (needs the gl package and an X display). Default `chromium`. */
  engine?: EngineName;
  /** Chromium's path; found as findChromium() finds it when not given. */
  executablePath?: string;
  /** Render on the machine's GPU rather than SwiftShader (frames then depend on the device). */
  gpu?: boolean;
  /** `wasm`: the C++ twin's web build draws instead of the TS core. */
  core?: 'ts' | 'wasm';
  /** Colour maps block-compressed (RendererOptions.compressTextures). */
  compressTextures?: boolean;
  /** Longest wait for one render, in milliseconds. Default 120 000. */
  timeoutMs?: number;
}

/** What a render draws: files on disk (a model, or several in one scene), or bytes. */
export interface SessionJob extends Omit<RenderJob, 'models' | 'files' | 'shaders'> {
  paths?: string[];
  bytes?: { name: string; data: Uint8Array }[];
  /** Stage files on disk (.vert, .tesc, .tese, .geom, .frag) in place of the mode's shaders. */
  shaders?: string[];
}

/** A render the page could not make: the model's own message and diagnostics. */
export class RenderError extends ValoError {
  constructor(
    message: string,
    readonly diagnostics: { level: string; code: string; file?: string; message: string }[] = [],
  ) {
    super('RENDER_LOAD', message);
    this.name = 'RenderError';
  }
}

/** Renders jobs one at a time until closed: the Chromium session or the gl one. */
export interface RenderEngine {
  readonly engine: EngineName;
  /** Renders one job; returns the PNG. Throws RenderError where the model cannot be shown. */
  render(job: SessionJob): Promise<Buffer>;
  close(): Promise<void>;
}

export class RenderSession implements RenderEngine {
  readonly engine = 'chromium';
  private constructor(
    private readonly server: PageServer,
    private readonly browser: Browser,
    private page: Page,
    private readonly url: string,
    private readonly timeoutMs: number,
  ) {}

  static async start(o: SessionOptions = {}): Promise<RenderSession> {
    const executablePath = o.executablePath ?? (await findChromium());
    const { default: puppeteer } = await import('puppeteer-core');
    const server = await PageServer.start();
    let browser: Browser | undefined;
    try {
      browser = await puppeteer.launch({
        executablePath,
        args: chromiumArgs(o.gpu),
        headless: true,
        defaultViewport: { width: 800, height: 600, deviceScaleFactor: 1 },
      });
      const q = new URLSearchParams({ jobs: '1', ui: '0', grid: '0' });
      if (o.core === 'wasm') q.set('core', 'wasm');
      if (o.compressTextures) q.set('compressTextures', '1');
      const url = `${server.url}?${q}`;
      const page = await openPage(browser, url, executablePath);
      return new RenderSession(server, browser, page, url, o.timeoutMs ?? 120_000);
    } catch (e) {
      await browser?.close().catch(() => undefined);
      await server.close();
      throw e;
    }
  }

  /** Renders one job; returns the PNG. Throws RenderError where the model cannot be shown. */
  async render(job: SessionJob): Promise<Buffer> {
    const { paths, bytes, shaders, ...rest } = job;
    const wire: RenderJob = { ...rest };
    if (paths?.length) wire.models = paths.map((p) => this.server.serveModel(p));
    if (bytes?.length)
      wire.files = bytes.map((b) => ({ name: b.name, base64: Buffer.from(b.data).toString('base64') }));
    if (shaders?.length) wire.shaders = shaders.map((p) => this.server.serveModel(p));
    const viewport = this.page.viewport();
    if (!viewport || viewport.width < job.width || viewport.height < job.height)
      await this.page.setViewport({
        width: Math.max(job.width, 800),
        height: Math.max(job.height, 600),
        deviceScaleFactor: 1,
      });
    let timer: ReturnType<typeof setTimeout> | undefined;
    let timedOut = false;
    const outcome = await Promise.race([
      this.page.evaluate(
        (j) => (window as unknown as { valo: { render: (j: RenderJob) => Promise<RenderOutcome> } }).valo.render(j),
        wire,
      ),
      new Promise<never>((_, reject) => {
        timer = setTimeout(() => {
          timedOut = true;
          reject(new RenderError(`the render took longer than ${this.timeoutMs / 1000} s and was stopped`));
        }, this.timeoutMs);
      }),
    ])
      .catch(async (e: unknown) => {
        // The page may still be busy with it: the next render gets a fresh one.
        if (timedOut) {
          await this.page.close().catch(() => undefined);
          this.page = await openPage(this.browser, this.url, 'Chromium');
        }
        throw e;
      })
      .finally(() => clearTimeout(timer));
    if ('error' in outcome) throw new RenderError(outcome.error, outcome.diagnostics);
    return Buffer.from(outcome.png.slice(outcome.png.indexOf(',') + 1), 'base64');
  }

  async close(): Promise<void> {
    await this.browser.close().catch(() => undefined);
    await this.server.close();
  }
}

/** The viewer page in jobs mode, once it says it is idle. */
async function openPage(browser: Browser, url: string, executablePath: string): Promise<Page> {
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e instanceof Error ? e.message : String(e)));
  await page.goto(url);
  await page
    .waitForFunction(() => document.body.dataset.state === 'idle' || document.body.dataset.state === 'error', {
      timeout: 60_000,
    })
    .catch(() => undefined);
  const state = await page.evaluate(() => document.body.dataset.state);
  if (state !== 'idle') {
    const message = await page.evaluate(() => document.getElementById('error-message')?.textContent ?? '');
    throw new ValoError(
      'RENDER_PAGE',
      `the viewer page did not start in ${executablePath}: ${message || errors.join('; ') || 'no WebGL2?'}`,
    );
  }
  return page;
}

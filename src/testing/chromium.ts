// Which Chromium renders, and how it is started. Found in this order: VALO_CHROMIUM, a Chrome
// or Chromium on the PATH or in the usual places, then one installed by @puppeteer/browsers.
import { existsSync } from 'node:fs';
import { homedir } from 'node:os';
import { delimiter, join } from 'node:path';
import { ValoError } from '../errors.js';

/** Chromium on SwiftShader: the same pixels on every machine, no GPU needed. */
export const DETERMINISTIC_ARGS = [
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
];

/** `--gpu`: the machine's own GPU, where Chromium allows it; frames then depend on the device. */
export const GPU_ARGS = [
  '--enable-gpu',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/** The arguments Chromium gets: Chromium refuses its sandbox to root, so root runs without it. */
export function chromiumArgs(gpu = false): string[] {
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  return [...(root ? ['--no-sandbox'] : []), ...(gpu ? GPU_ARGS : DETERMINISTIC_ARGS)];
}

const NAMES = [
  'chromium',
  'chromium-browser',
  'google-chrome',
  'google-chrome-stable',
  'chrome',
  'chrome-headless-shell',
];

function usualPlaces(): string[] {
  if (process.platform === 'darwin')
    return [
      '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
      '/Applications/Chromium.app/Contents/MacOS/Chromium',
      join(homedir(), 'Applications/Google Chrome.app/Contents/MacOS/Google Chrome'),
    ];
  if (process.platform === 'win32') {
    const roots = [process.env.PROGRAMFILES, process.env['PROGRAMFILES(X86)'], process.env.LOCALAPPDATA];
    return roots.filter((r): r is string => !!r).map((r) => join(r, 'Google/Chrome/Application/chrome.exe'));
  }
  return ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome', '/snap/bin/chromium'];
}

function onPath(): string | undefined {
  const exts = process.platform === 'win32' ? ['.exe', ''] : [''];
  for (const dir of (process.env.PATH ?? '').split(delimiter).filter(Boolean))
    for (const name of NAMES)
      for (const ext of exts) if (existsSync(join(dir, name + ext))) return join(dir, name + ext);
  return undefined;
}

/** Browsers that `npx @puppeteer/browsers install` put in this folder or puppeteer's cache. */
async function installed(): Promise<string | undefined> {
  const { getInstalledBrowsers } = await import('@puppeteer/browsers');
  const dirs = [process.cwd(), process.env.PUPPETEER_CACHE_DIR, join(homedir(), '.cache/puppeteer')];
  for (const cacheDir of dirs) {
    if (!cacheDir || !existsSync(cacheDir)) continue;
    const found = await getInstalledBrowsers({ cacheDir }).catch(() => []);
    const best = found.find((b) => b.browser === 'chrome-headless-shell') ?? found.find((b) => b.browser === 'chrome');
    if (best && existsSync(best.executablePath)) return best.executablePath;
  }
  return undefined;
}

export const NO_BROWSER_HINT =
  'no Chrome or Chromium found: install one (Debian: apt-get install chromium), set VALO_CHROMIUM to its path, or run npx @puppeteer/browsers install chrome-headless-shell@stable';

/** The browser to render with; throws ValoError `BROWSER_NOT_FOUND` with one line on how to get one. */
export async function findChromium(): Promise<string> {
  const env = process.env.VALO_CHROMIUM;
  if (env) {
    if (!existsSync(env)) throw new ValoError('BROWSER_NOT_FOUND', `VALO_CHROMIUM=${env}: no such file`);
    return env;
  }
  const found = onPath() ?? usualPlaces().find((p) => existsSync(p)) ?? (await installed());
  if (!found) throw new ValoError('BROWSER_NOT_FOUND', NO_BROWSER_HINT);
  return found;
}

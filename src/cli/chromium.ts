// Debian's Chromium on SwiftShader: deterministic WebGL2 without a GPU. Playwright gives each
// launch a fresh profile, so there is no --user-data-dir here.
export const CHROMIUM_PATH = process.env.VALO_CHROMIUM ?? '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
];

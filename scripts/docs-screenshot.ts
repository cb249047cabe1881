// Writes docs/viewer.png, the README's picture of the viewer: the page as `npm start` serves
// it, on its default scene with its panels, at 1280×720 and device pixel ratio 1, in Debian's
// Chromium (WebGL2 on SwiftShader) as the screenshot tests run it.
// Run: npm run docs:screenshot (or npx tsx scripts/docs-screenshot.ts [OUT.png])
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { PNG } from 'pngjs';
import { Harness, ROOT } from '../tests/e2e/screenshot-harness.ts';

const out = process.argv[2] ?? join(ROOT, 'docs/viewer.png');
const harness = new Harness();
await harness.start();
try {
  const page = await harness.open('', 1280, 720);
  const state = await page.evaluate(() => document.body.dataset.state);
  if (state !== 'ready') throw new Error(`the viewer did not load its default scene (state: ${state})`);
  // Two more frames, so the panels' figures (frame time, draw calls) are filled in.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForTimeout(500);
  const shot = await page.screenshot({ type: 'png' });
  // Chromium's PNG is lightly compressed; the same pixels at zlib's level 9 are smaller.
  const png = PNG.sync.write(PNG.sync.read(shot), { deflateLevel: 9, filterType: -1 });
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, png.length < shot.length ? png : shot);
  console.log(
    `wrote ${relative(process.cwd(), out) || out} (${Math.round(Math.min(png.length, shot.length) / 1024)} KiB)`,
  );
} finally {
  await harness.stop();
}

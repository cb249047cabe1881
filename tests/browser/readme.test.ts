import { expect, test } from 'vitest';
import readme from '../../README.md?raw';
import exampleSource from '../../web/embed-example.ts?raw';
import { embed } from '../../web/embed-example';
import { makeCanvas, pixel } from '../gl/helpers';

test('the README shows the embedding example exactly as the file a test runs', () => {
  const block = /<!-- embed-example:start -->\n```ts\n([\s\S]*?)```\n<!-- embed-example:end -->/.exec(readme);
  expect(block).not.toBeNull();
  expect(block![1]!.trim()).toBe(exampleSource.trim());
  expect(readme).toMatch(/```sh\nnpm start\nnpm test\n```/);
});

test('the embedding example renders a lit sphere and box', async () => {
  const canvas = makeCanvas(200, 120);
  const { renderer, scene, camera, stop } = embed(canvas);
  await new Promise((r) => requestAnimationFrame(() => r(null)));
  stop();
  expect(renderer.stats.drawCalls).toBe(2);
  renderer.render(scene, camera);
  const img = renderer.readPixels();
  let red = 0;
  let blue = 0;
  for (let y = 0; y < 120; y++)
    for (let x = 0; x < 200; x++) {
      const [r, g, b] = pixel(img, 200, x, y) as [number, number, number];
      if (r > 120 && r > 2 * g && r > 2 * b) red++;
      if (b > 80 && b > 1.5 * r && b > 1.2 * g) blue++;
    }
  expect(red).toBeGreaterThan(500);
  expect(blue).toBeGreaterThan(200);
});

import { expect, test } from 'vitest';
import { FBXLoadError, buildFBX, loadFBX, type BuildMesh } from 'valo/fbx';

/** A mesh of random triangles: incompressible, so the file is as big as its vertex count says. */
function bigMesh(points: number): BuildMesh {
  let seed = 12345;
  const rand = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32) * 2 - 1;
  const positions = Array.from({ length: points * 3 }, rand);
  const polygons: number[][] = [];
  for (let i = 0; i + 2 < points; i += 3) polygons.push([i, i + 1, i + 2]);
  return { positions, polygons };
}

test('loads in a worker, cancels a second load midway, and never blocks the page for 100 ms', async () => {
  const bytes = buildFBX({ nodes: [{ name: 'Noise', mesh: bigMesh(240_000) }] });
  expect(bytes.byteLength).toBeGreaterThan(3_000_000);
  // End the task that built the file, so it is not counted as part of the load.
  await new Promise((r) => setTimeout(r, 0));

  // Measure the longest gap between main-thread ticks while loading.
  let last = performance.now();
  let worst = 0;
  const timer = setInterval(() => {
    const now = performance.now();
    worst = Math.max(worst, now - last);
    last = now;
  }, 5);
  const longTasks: number[] = [];
  // Only this frame's own tasks: the test runner's frames report theirs too.
  const observer = new PerformanceObserver((list) =>
    list.getEntries().forEach((e) => e.name === 'self' && longTasks.push(e.duration)),
  );
  observer.observe({ type: 'longtask', buffered: false });

  const stages: string[] = [];
  const first = loadFBX([{ name: 'noise.fbx', data: bytes }], { onProgress: (p) => stages.push(p.stage) });
  const controller = new AbortController();
  const second = loadFBX([{ name: 'noise-again.fbx', data: bytes }], { signal: controller.signal }).catch(
    (e: unknown) => e,
  );
  setTimeout(() => controller.abort(), 30);

  const result = await first;
  expect(await second).toMatchObject({ code: 'ABORTED' });
  clearInterval(timer);
  observer.disconnect();

  expect(result.files[0]!.triangles).toBe(Math.floor(240_000 / 3));
  expect(result.scene.find('Noise')?.mesh?.geometry.vertexCount).toBeGreaterThan(100_000);
  expect(stages).toContain('parse');
  expect(stages.at(-1)).toBe('done');
  // What blocks the page is a long task of its own: none may reach 100 ms. The timer's gaps
  // also hold the scheduler's delays, which on a loaded 2-core machine pass 100 ms while the
  // page does nothing (idle here they stay under 20 ms), so they get a looser bound.
  expect(Math.max(0, ...longTasks)).toBeLessThan(100);
  expect(worst).toBeLessThan(250);
}, 60_000);

test('errors from the worker arrive as typed errors with the file name', async () => {
  const err = await loadFBX([{ name: 'junk.fbx', data: new Uint8Array(64) }]).catch((e: unknown) => e);
  expect(err).toBeInstanceOf(FBXLoadError);
  expect((err as FBXLoadError).file).toBe('junk.fbx');
  expect((err as FBXLoadError).code).toBe('FBX_NOT_FBX');
});

test('textures given as files are decoded in the worker and arrive as images', async () => {
  const canvas = new OffscreenCanvas(4, 4);
  const g = canvas.getContext('2d')!;
  g.fillStyle = '#ff0000';
  g.fillRect(0, 0, 4, 4);
  const png = new Uint8Array(await (await canvas.convertToBlob({ type: 'image/png' })).arrayBuffer());
  const fbx = buildFBX({
    materials: [{ name: 'wood', diffuse: [1, 1, 1], diffuseMap: { path: 'D:\\assets\\WOOD.png' } }],
    nodes: [
      {
        name: 'Box',
        mesh: { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], polygons: [[0, 1, 2]], uvs: [0, 0, 1, 0, 0, 1] },
        materials: ['wood'],
      },
    ],
  });
  const r = await loadFBX([new File([fbx], 'box.fbx'), new File([png], 'wood.png')]);
  expect(r.files[0]!.textures[0]!.status).toBe('resolved');
  const map = r.scene.find('Box')!.mesh!.materials[0]!.maps.diffuse!;
  expect(map.image).toBeInstanceOf(ImageBitmap);
  expect(map.image.width).toBe(4);
});

test('a worker that loaded a file well takes the next load; one that failed is not used again', async () => {
  const made: Worker[] = [];
  const Original = globalThis.Worker;
  globalThis.Worker = class extends Original {
    constructor(...args: ConstructorParameters<typeof Worker>) {
      super(...args);
      made.push(this);
    }
  };
  try {
    const good = buildFBX({
      nodes: [{ name: 'Tri', mesh: { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], polygons: [[0, 1, 2]] } }],
    });
    const before = made.length;
    await loadFBX([{ name: 'a.fbx', data: good.slice(0) }]);
    await loadFBX([{ name: 'b.fbx', data: good.slice(0) }]);
    // At most one worker for both (none when an earlier test left one waiting).
    expect(made.length - before).toBeLessThanOrEqual(1);
    await expect(
      loadFBX([{ name: 'bad.fbx', data: new TextEncoder().encode('not a model').buffer }]),
    ).rejects.toBeInstanceOf(FBXLoadError);
    const afterFailure = made.length;
    await loadFBX([{ name: 'c.fbx', data: good.slice(0) }]);
    // The failed load took its worker with it; the next one starts afresh.
    expect(made.length).toBe(afterFailure + 1);
  } finally {
    globalThis.Worker = Original;
  }
});

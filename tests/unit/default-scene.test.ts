import { expect, test } from 'vitest';
import { readFileSync } from 'node:fs';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { writeDefaultScene } from '../../scripts/default-scene';
import { loadFBX } from '../../src/fbx/index';

test('the committed default scene is exactly what scripts/default-scene.ts writes', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'valo-default-'));
  await writeDefaultScene(dir);
  for (const f of ['valo-default.fbx', 'crate.tga', 'valo-default.valo']) {
    expect(Buffer.compare(readFileSync(join(dir, f)), readFileSync(`public/default/${f}`)), f).toBe(0);
  }
});

test('the default scene exercises the bridge: Z-up, nested transforms, several materials on one mesh, a TGA texture, lights, a camera', async () => {
  const r = await loadFBX(
    [
      { name: 'valo-default.fbx', data: readFileSync('public/default/valo-default.fbx') },
      { name: 'crate.tga', data: readFileSync('public/default/crate.tga') },
    ],
    { decodeImages: true },
  );
  const f = r.files[0]!;
  expect(f.info.axes.up).toBe('z');
  expect(f.textures).toEqual([
    {
      name: 'crate.tga',
      status: 'resolved',
      from: 'crate.tga',
      tried: ['embedded:crate.tga', 'given files:crate.tga'],
    },
  ]);
  const house = r.scene.find('House')!.mesh!;
  expect(house.materials.map((m) => m.name)).toEqual(['plaster', 'roof tiles']);
  expect(r.scene.find('Crate_on_top')!.parent!.name).toBe('Crate_stack');
  expect(r.scene.find('Sun')!.light!.kind).toBe('directional');
  expect(r.scene.find('Lamp')!.light!.kind).toBe('point');
  expect(r.scene.find('Camera')!.camera).toBeDefined();
  const map = r.scene.find('Crate')!.mesh!.materials[0]!.maps.diffuse!;
  expect([map.image.width, map.image.height]).toEqual([64, 64]);
  // Y-up after conversion: the tree is taller than it is deep.
  const b = r.scene.bounds();
  expect(b.max[1]! - b.min[1]!).toBeGreaterThan(2);
});

import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { CORPUS, Harness, ROOT, compareGolden } from './screenshot-harness.ts';

const MODES = ['phong', 'gouraud', 'blinn', 'unlit', 'normals', 'uv', 'wireframe'];
// A fixed camera, so goldens do not move if framing rules change.
const CAMERA = '7.4,5.6,8.8,0,0.4,0,40';

/** Corpus files spanning exporters, versions, textures, materials, Z-up and vertex colours. */
export const CORPUS_SCREENSHOTS = [
  'threejs-via-cx20/Samba Dancing.fbx',
  'threejs-via-cx20/Head_69.fbx',
  'threejs-via-cx20/mixamo.fbx',
  'threejs-via-cx20/monkey.fbx',
  'threejs-via-cx20/monkey_embedded_texture.fbx',
  'threejs-via-cx20/morph_test.fbx',
  'threejs-via-cx20/vCube.fbx',
  'threejs-via-cx20/archer/ArcherRi01.fbx',
  'threejs-via-cx20/warrior/Warrior.fbx',
  'threejs-via-cx20/exampleWindow.fbx',
  'assimp/models-nonbsd/FBX/2013_BINARY/duck.fbx',
  'assimp/models-nonbsd/FBX/2013_BINARY/kwxport_test_vcolors.fbx',
  'assimp/models-nonbsd/FBX/2013_BINARY/ConcavePolygon.fbx',
  'assimp/models/FBX/cubes_with_mirroring_and_pivot.fbx',
  'assimp/models/FBX/embedded_ascii/box.FBX',
  'assimp/models/FBX/phong_cube.fbx',
  'assimp/models/FBX/spider.fbx',
  'assimp/models/FBX/global_settings.fbx',
  'magnum-plugins/UfbxImporter/Test/geometric-transform.fbx',
  'magnum-plugins/UfbxImporter/Test/instanced-material.fbx',
  'magnum-plugins/UfbxImporter/Test/texture-wrap-modes.fbx',
  'ufbx/blender_279_color_sets_7400_binary.fbx',
  'ufbx/blender_279_internal_textures_7400_binary.fbx',
  'ufbx/maya_textured_cube_7500_ascii.fbx',
  'ufbx/maya_color_sets_7500_binary.fbx',
  'ufbx/marvelous_quad_7700_binary.fbx',
  'ufbx/max_texture_mapping_7700_binary.fbx',
  'ufbx/motionbuilder_cube_7700_ascii.fbx',
  'ufbx/blender_340_z_up_7400_binary.fbx',
  'ufbx/zbrush_vertex_color_7500_ascii.fbx',
  'misc-lukediamond-TranslucentTest/shape.fbx',
];

const h = new Harness();
beforeAll(() => h.start(), 60_000);
afterAll(() => h.stop());

describe('screenshots of the default scene', () => {
  for (const mode of MODES) {
    test(mode, async () => {
      const page = await h.open(`mode=${mode}&camera=${CAMERA}&size=480x360&grid=0&ui=0`);
      expect(await page.evaluate(() => document.body.dataset.state)).toBe('ready');
      const r = compareGolden(await Harness.capture(page), join(ROOT, `tests/goldens/default/${mode}.png`));
      await page.close();
      expect(r.ok, `${(r.fraction * 100).toFixed(3)}% of pixels differ`).toBe(true);
    }, 120_000);
  }

  test('the harness fails when a shader constant is nudged', async () => {
    const page = await h.browser.newPage({ viewport: { width: 480, height: 360 }, deviceScaleFactor: 1 });
    // Serve lighting.glsl with the diffuse term nudged up by 3%.
    let nudged = false;
    await page.route(/lighting\.glsl/, async (route) => {
      const res = await route.fetch();
      const text = await res.text();
      const body = text.replace(
        'diffuse += max(dot(N, L), 0.0) * color;',
        'diffuse += max(dot(N, L), 0.0) * color * 1.03;',
      );
      nudged = body !== text;
      await route.fulfill({ response: res, body });
    });
    await page.goto(`${h.url}?mode=phong&camera=${CAMERA}&size=480x360&grid=0&ui=0`);
    await page.waitForFunction(() => document.body.dataset.state !== 'loading', undefined, { timeout: 90_000 });
    const golden = join(ROOT, 'tests/goldens/default/phong.png');
    if (process.env.UPDATE_GOLDENS === '1') return void (await page.close());
    const r = compareGolden(await Harness.capture(page), golden);
    await page.close();
    expect(nudged).toBe(true);
    expect(r.ok).toBe(false);
    expect(r.differing).toBeGreaterThan(20);
  }, 120_000);
});

describe.skipIf(!existsSync(CORPUS))('screenshots of corpus files', () => {
  for (const file of CORPUS_SCREENSHOTS) {
    test(file, async () => {
      const page = await h.open(`model=${encodeURIComponent(`/__corpus/${file}`)}&size=320x240&grid=0&ui=0`, 320, 240);
      expect(
        await page.evaluate(() => document.body.dataset.state),
        (await page.textContent('#error-message')) ?? '',
      ).toBe('ready');
      const name = file.replace(/[^A-Za-z0-9._-]+/g, '_').replace(/\.fbx$/i, '.png');
      const r = compareGolden(await Harness.capture(page), join(ROOT, `tests/goldens/corpus/${name}`));
      await page.close();
      expect(r.ok, `${(r.fraction * 100).toFixed(3)}% of pixels differ`).toBe(true);
    }, 120_000);
  }
});

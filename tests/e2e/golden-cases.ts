// What the screenshot goldens show: the default scene in every mode at a fixed camera, corpus
// files framed as the viewer frames them, and Samba Dancing posed at two times. The Chromium
// suite (screenshots.test.ts) and the gl engine's (tests/parity/gl-engine.test.ts) share them.

export const MODES = ['three', 'phong', 'gouraud', 'blinn', 'unlit', 'normals', 'uv', 'wireframe'] as const;
// A fixed camera, so goldens do not move if framing rules change.
export const CAMERA = '7.4,5.6,8.8,0,0.4,0,40';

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

/** Samba Dancing's goldens: this camera, 320×240, the clip at 1 s and 2.5 s. */
export const SAMBA_CAMERA = '0,110,420,0,95,0,40';

/** A corpus file's golden in tests/goldens/corpus/. */
export const goldenName = (file: string) => file.replace(/[^A-Za-z0-9._-]+/g, '_').replace(/\.fbx$/i, '.png');

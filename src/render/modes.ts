/**
 * How surfaces are shaded. `three` is three.js's MeshPhongMaterial (energy-normalised
 * Blinn-Phong with Fresnel, ambient times the textured diffuse), the look FBXLoader's
 * materials are made for, and the default of the viewer, the command line and valo/testing.
 * The thesis's classic models: `phong`, (R·V)^α per fragment; `blinn`, (N·H)^α per
 * fragment; `gouraud`, (R·V)^α per vertex.
 */
export type LightingMode = 'three' | 'phong' | 'gouraud' | 'blinn' | 'unlit' | 'normals' | 'uv';

export const LIGHTING_MODES: readonly LightingMode[] = ['three', 'phong', 'gouraud', 'blinn', 'unlit', 'normals', 'uv'];

/** The mode the viewer, `valo render` and valo/testing draw FBX files with unless told otherwise. */
export const DEFAULT_VIEW_MODE: LightingMode = 'three';

/** The MODE value each mode defines in shaders/modes.glsl. */
export const MODE_DEFINE: Record<LightingMode, number> = {
  phong: 0,
  gouraud: 1,
  blinn: 2,
  unlit: 3,
  normals: 4,
  uv: 5,
  three: 6,
};

/** How surfaces are shaded. `gouraud` lights per vertex; `phong` and `blinn` per fragment. */
export type LightingMode = 'phong' | 'gouraud' | 'blinn' | 'unlit' | 'normals' | 'uv';

export const LIGHTING_MODES: readonly LightingMode[] = ['phong', 'gouraud', 'blinn', 'unlit', 'normals', 'uv'];

/** The MODE value each mode defines in shaders/modes.glsl. */
export const MODE_DEFINE: Record<LightingMode, number> = {
  phong: 0,
  gouraud: 1,
  blinn: 2,
  unlit: 3,
  normals: 4,
  uv: 5,
};

/** The GLSL files in shaders/, by file name. Vite inlines them, so the bundle needs no fetches. */
const raw = import.meta.glob('../../shaders/*.{vert,frag,glsl}', {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;
const stages = import.meta.glob('../../shaders/stages/*.{vert,tesc,tese,geom,frag,glsl}', {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;

/** Files `#include` can name: the top level of shaders/. */
export const SHADER_FILES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(raw).map(([path, source]) => [path.slice(path.lastIndexOf('/') + 1), source]),
);

/** The example stage files, as `stages/name.ext`. */
export const STAGE_FILES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(stages).map(([path, source]) => [`stages/${path.slice(path.lastIndexOf('/') + 1)}`, source]),
);

/** A file of shaders/ by its path there (`mesh.frag`, `stages/world.vert`). */
export function shaderFile(name: string): { name: string; source: string } {
  const source = SHADER_FILES[name] ?? STAGE_FILES[name];
  if (source === undefined) throw new Error(`valo: shader ${name} is missing from shaders/`);
  return { name, source };
}

/** The GLSL files in shaders/, by file name. Vite inlines them, so the bundle needs no fetches. */
const raw = import.meta.glob('../../shaders/*.{vert,frag,glsl}', {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;
/** Files `#include` can name: the top level of shaders/. */
export const SHADER_FILES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(raw).map(([path, source]) => [path.slice(path.lastIndexOf('/') + 1), source]),
);

/** A file at the top of shaders/ by its name (`mesh.frag`); valo/stages' stageFile has the examples. */
export function shaderFile(name: string): { name: string; source: string } {
  const source = SHADER_FILES[name];
  if (source === undefined) throw new Error(`valo: shader ${name} is missing from shaders/`);
  return { name, source };
}

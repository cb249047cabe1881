// The example stage files in shaders/stages/, inlined by vite; they belong with the stage
// emulation, so the core's bundle does not carry them.
import { shaderFile } from '../render/shader-library.js';

const stages = import.meta.glob('../../shaders/stages/*.{vert,tesc,tese,geom,frag,glsl}', {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;

/** The example stage files, as `stages/name.ext`. */
export const STAGE_FILES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(stages).map(([path, source]) => [`stages/${path.slice(path.lastIndexOf('/') + 1)}`, source]),
);

/** A file of shaders/ by its path there (`stages/world.vert`, `mesh.frag`). */
export function stageFile(path: string): { name: string; source: string } {
  const source = STAGE_FILES[path];
  return source === undefined ? shaderFile(path) : { name: path, source };
}

// .valo inputs: read as they are, with no FBX parser, so loadFBX takes them on any thread.
import type { ValoError } from '../errors.js';
import { Node } from '../scene/node.js';
import type { Scene } from '../scene/scene.js';
import { Y_UP } from './axes.js';
import { FBXLoadError, type Diagnostics } from './diagnostics.js';
import type { LoadedFile, LoadInput, NamedFile } from './inputs.js';
import type { FileInfo } from './preflight.js';
import { isValoFile, readValo } from '../format/valo-file.js';

/** A .valo file: already converted, so no preflight, parser or texture search. */
export function loadValoFile(bytes: Uint8Array, file: string, d: Diagnostics): LoadedFile {
  let scene: Scene;
  let version: number;
  try {
    const read = readValo(bytes, file);
    scene = read.scene;
    version = read.version;
  } catch (e) {
    throw new FBXLoadError(
      (e as ValoError).code ?? 'VALO_DAMAGED',
      file,
      (e as Error).message.replace(`${file}: `, ''),
      d.entries,
      { cause: e },
    );
  }
  const root = new Node({ name: file });
  root.matrix = scene.matrix;
  for (const c of [...scene.children]) root.add(c);
  if (scene.mesh) root.mesh = scene.mesh;
  let meshes = 0,
    triangles = 0,
    vertices = 0;
  root.traverse((n) => {
    if (!n.mesh) return;
    meshes++;
    triangles += n.mesh.geometry.triangleCount;
    vertices += n.mesh.geometry.vertexCount;
  });
  d.info('VALO_FILE', file, `.valo scene: ${meshes} meshes, ${triangles} triangles.`);
  const clips = scene.clips;
  const info: FileInfo = {
    file,
    format: 'valo',
    version,
    exporter: 'valo',
    axes: Y_UP,
    unitScale: 1,
    clips: clips.map((c) => ({
      name: c.name,
      start: c.start,
      duration: c.duration,
      frameRate: c.frameRate,
      channels: c.channels,
    })),
  };
  return { file, info, root, clips, meshes, triangles, vertices, textures: [], repaired: false };
}

/** Whether any of the inputs is a .valo file, from its first bytes. */
export async function isValoInput(input: LoadInput): Promise<boolean> {
  const list = Array.isArray(input) ? input : [input];
  for (const item of list as (Blob | NamedFile | ArrayBuffer | Uint8Array)[]) {
    const data = item instanceof ArrayBuffer || item instanceof Uint8Array || item instanceof Blob ? item : item.data;
    const head =
      data instanceof Blob
        ? new Uint8Array(await data.slice(0, 8).arrayBuffer())
        : data instanceof Uint8Array
          ? data
          : new Uint8Array(data, 0, Math.min(8, data.byteLength));
    if (isValoFile(head)) return true;
  }
  return false;
}

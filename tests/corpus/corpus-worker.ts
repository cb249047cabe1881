// One corpus file per message, in a worker thread the runner can terminate on a time-out.
import { parentPort } from 'node:worker_threads';
import { readFile } from 'node:fs/promises';
import { mat4, vec3 } from 'gl-matrix';
import { ValoError } from '../../src/errors.ts';
import { loadInProcess } from '../../src/fbx/parse.ts';
import { diskResolver } from '../../src/node/files.ts';
import { REFERENCE_FRAMES, compare, parseObj, type Comparison } from './reference.ts';
import { AnimationPlayer } from '../../src/scene/animation-player.ts';
import { findClip } from '../../src/fbx/clips.ts';
import type { LoadedFile } from '../../src/fbx/inputs.ts';
import { emptyBounds, isEmptyBounds, transformBounds, unionBounds } from '../../src/scene/bounds.ts';
import type { Node } from '../../src/scene/node.ts';

export interface CorpusJob {
  path: string;
  abs: string;
  reference?: string;
  /** The reference is a frame of an animation: the stack (default: the file's own) and time. */
  animation?: { stack?: string; time: number };
  /** Animation frames to check through the playback path: each reference .obj, its stack and time in seconds. */
  frames?: { reference: string; stack?: string; time: number }[];
  /** Also the world bounds of the pose the file stores (for `--native`, which compares them with the twin's). */
  bounds?: boolean;
}

export interface FrameOutcome extends Partial<Comparison> {
  path: string;
  time: number;
  clip?: string;
  ok: boolean;
  error?: string;
}

export interface CorpusOutcome {
  path: string;
  status: 'ok' | 'error' | 'crash';
  error?: string;
  code?: string;
  triangles?: number;
  /** The stored pose's world bounds in valo's Y-up world; null when nothing is drawn. */
  bounds?: { min: number[]; max: number[] } | null;
  reference?: { path: string; ok: boolean; aabbRelErr: number; areaRelErr: number; maxDistRel: number };
  frames?: FrameOutcome[];
}

async function run(job: CorpusJob): Promise<CorpusOutcome> {
  try {
    const bytes = await readFile(job.abs);
    const result = await loadInProcess([{ name: job.path, data: bytes }], {
      decodeImages: false,
      resolveFile: diskResolver(job.abs),
      timeoutMs: 60_000,
      ...(job.animation ? { animation: job.animation } : {}),
    });
    const f = result.files[0]!;
    const out: CorpusOutcome = { path: job.path, status: 'ok', triangles: f.triangles };
    if (job.bounds) {
      // A file loaded posed at its reference's time is loaded again as stored.
      const stored = job.animation
        ? (
            await loadInProcess([{ name: job.path, data: bytes }], {
              decodeImages: false,
              resolveFile: diskResolver(job.abs),
              timeoutMs: 60_000,
            })
          ).files[0]!
        : f;
      out.bounds = storedBounds(stored.root);
    }
    if (job.reference) out.reference = { path: job.reference, ...(await checkReference(f, job.reference)) };
    if (job.frames?.length) {
      // Each frame through the playback path: the player at the clip's time, as the viewer plays it.
      const player = new AnimationPlayer(f.root, f.clips, { deform: true });
      player.loop = 'once';
      out.frames = [];
      for (const fr of job.frames) {
        const clip = findClip(f.clips, fr.stack, fr.stack === undefined ? f.info.activeClip : undefined);
        if (!clip) {
          out.frames.push({
            path: fr.reference,
            time: fr.time,
            ok: false,
            error: `no clip ${fr.stack ?? '(default)'}`,
          });
          continue;
        }
        player.play(clip).pause();
        player.time = fr.time - clip.start;
        player.apply();
        out.frames.push({
          path: fr.reference,
          time: fr.time,
          clip: clip.name,
          ...(await checkReference(f, fr.reference)),
        });
      }
    }
    return out;
  } catch (e) {
    if (e instanceof ValoError) return { path: job.path, status: 'error', error: e.message, code: e.code };
    return {
      path: job.path,
      status: 'crash',
      error: e instanceof Error ? `${e.name}: ${e.message}\n${e.stack?.split('\n').slice(1, 4).join('\n')}` : String(e),
    };
  }
}

function storedBounds(root: Node): { min: number[]; max: number[] } | null {
  root.updateWorldMatrix();
  const b = emptyBounds();
  root.traverse((n) => {
    if (n.mesh) unionBounds(b, transformBounds(n.mesh.geometry.bounds, n.worldMatrix));
  });
  return isEmptyBounds(b) ? null : { min: [...b.min], max: [...b.max] };
}

async function checkReference(f: LoadedFile, reference: string): Promise<Comparison> {
  const ref = parseObj(await readFile(reference, 'utf8'));
  // The file's own frame, with no axis or unit conversion; or, for the references in a
  // frame of their own, valo's Y-up world or Blender's Z-up one, in metres.
  const frame = REFERENCE_FRAMES.get(reference.slice(reference.lastIndexOf('ufbx/')));
  const stored = f.root.matrix;
  const world = stored ?? mat4.create();
  const cm = f.info.unitScale;
  const metres = mat4.scale(mat4.create(), world, [cm / 100, cm / 100, cm / 100]);
  f.root.matrix =
    frame === 'y-up-metres'
      ? metres
      : frame === 'z-up-metres'
        ? mat4.multiply(metres, mat4.fromXRotation(mat4.create(), Math.PI / 2), metres)
        : frame === 'y-up-centimetres'
          ? mat4.scale(mat4.create(), world, [cm, cm, cm])
          : mat4.create();
  f.root.updateWorldMatrix();
  // As ufbx's own comparison does: only the meshes the reference names, when it names
  // objects and each name finds one (Blender appends _Material to them); else all.
  // A mesh valo moved to a child node (a geometric transform) answers to its model's name.
  const named = (n: { name: string; parent: { name: string } | null }) =>
    n.name.endsWith(' (geometric transform)') ? [n.parent?.name ?? ''] : [n.name];
  const wanted = new Set<string>();
  const meshNames = new Set<string>();
  f.root.traverse((n) => {
    if (n.mesh) for (const x of named(n)) meshNames.add(x);
  });
  const resolve = (g: string) => [g, g.split('_')[0]!].find((x) => meshNames.has(x));
  const byName = ref.groups.length > 0 && ref.groups.every((g) => resolve(g) !== undefined);
  if (byName) for (const g of ref.groups) wanted.add(resolve(g)!);
  const pos: number[] = [];
  const tri: number[] = [];
  const p = vec3.create();
  f.root.traverse((n) => {
    const m = n.mesh;
    if (!m) return;
    if (byName && !named(n).some((x) => wanted.has(x))) return;
    const base = pos.length / 3;
    const local = m.geometry.attribute('aPosition')!;
    for (let i = 0; i < local.length; i += 3) {
      vec3.transformMat4(p, [local[i]!, local[i + 1]!, local[i + 2]!], n.worldMatrix);
      pos.push(p[0]!, p[1]!, p[2]!);
    }
    for (const s of m.submeshes)
      for (let i = s.start; i < s.start + s.count; i++) tri.push(base + m.geometry.indices[i]!);
  });
  f.root.matrix = stored;
  f.root.updateWorldMatrix();
  return compare(Float64Array.from(pos), Uint32Array.from(tri), ref);
}

parentPort!.on('message', async (job: CorpusJob) => {
  parentPort!.postMessage(await run(job));
});

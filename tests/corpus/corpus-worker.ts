// One corpus file per message, in a worker thread the runner can terminate on a time-out.
import { parentPort } from 'node:worker_threads';
import { readFile } from 'node:fs/promises';
import { mat4, vec3 } from 'gl-matrix';
import { ValoError } from '../../src/errors.ts';
import { loadInProcess } from '../../src/fbx/load.ts';
import { diskResolver } from '../../src/cli/inspect.ts';
import { compare, parseObj } from './reference.ts';

export interface CorpusJob {
  path: string;
  abs: string;
  reference?: string;
}

export interface CorpusOutcome {
  path: string;
  status: 'ok' | 'error' | 'crash';
  error?: string;
  code?: string;
  triangles?: number;
  reference?: { path: string; ok: boolean; aabbRelErr: number; areaRelErr: number; maxDistRel: number };
}

async function run(job: CorpusJob): Promise<CorpusOutcome> {
  try {
    const bytes = await readFile(job.abs);
    const result = await loadInProcess([{ name: job.path, data: bytes }], { decodeImages: false, resolveFile: diskResolver(job.abs), timeoutMs: 60_000 });
    const f = result.files[0]!;
    const out: CorpusOutcome = { path: job.path, status: 'ok', triangles: f.triangles };
    if (job.reference) {
      const ref = parseObj(await readFile(job.reference, 'utf8'));
      // The file's own frame: no axis or unit conversion.
      f.root.matrix = mat4.create();
      f.root.updateWorldMatrix();
      const pos: number[] = [];
      const tri: number[] = [];
      const p = vec3.create();
      f.root.traverse((n) => {
        const m = n.mesh;
        if (!m) return;
        const base = pos.length / 3;
        const local = m.geometry.attribute('aPosition')!;
        for (let i = 0; i < local.length; i += 3) {
          vec3.transformMat4(p, [local[i]!, local[i + 1]!, local[i + 2]!], n.worldMatrix);
          pos.push(p[0]! * ref.positionScale, p[1]! * ref.positionScale, p[2]! * ref.positionScale);
        }
        for (const s of m.submeshes) for (let i = s.start; i < s.start + s.count; i++) tri.push(base + m.geometry.indices[i]!);
      });
      out.reference = { path: job.reference, ...compare(Float64Array.from(pos), Uint32Array.from(tri), ref) };
    }
    return out;
  } catch (e) {
    if (e instanceof ValoError) return { path: job.path, status: 'error', error: e.message, code: e.code };
    return { path: job.path, status: 'crash', error: e instanceof Error ? `${e.name}: ${e.message}\n${e.stack?.split('\n').slice(1, 4).join('\n')}` : String(e) };
  }
}

parentPort!.on('message', async (job: CorpusJob) => {
  parentPort!.postMessage(await run(job));
});

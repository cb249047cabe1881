// One input per message, in a worker thread the fuzz runner can terminate on a time-out:
// the TS bridge (preflight, FBXLoader, conversion) or the .valo reader.
import { parentPort } from 'node:worker_threads';
import { ValoError } from '../../src/errors.ts';
import { loadInProcess } from '../../src/fbx/parse.ts';
import { readValo } from '../../src/format/valo-file.ts';

export interface FuzzJob {
  target: 'fbx' | 'valo';
  name: string;
  bytes: Uint8Array;
}

/** ok, error:CODE (a typed error) or exception (anything else), with a one-line detail. */
export interface FuzzOutcome {
  verdict: string;
  detail: string;
}

export function oneLine(s: string, max = 300): string {
  return s.replace(/[\t\r\n]+/g, ' ').slice(0, max);
}

export async function runJob(job: FuzzJob): Promise<FuzzOutcome> {
  try {
    if (job.target === 'valo') readValo(job.bytes, job.name);
    else await loadInProcess([{ name: job.name, data: job.bytes }], { decodeImages: false, timeoutMs: 20_000 });
    return { verdict: 'ok', detail: '' };
  } catch (e) {
    if (e instanceof ValoError) return { verdict: `error:${e.code}`, detail: oneLine(e.message) };
    const err =
      e instanceof Error ? `${e.name}: ${e.message} ${e.stack?.split('\n').slice(1, 3).join(' ') ?? ''}` : String(e);
    return { verdict: 'exception', detail: oneLine(err) };
  }
}

parentPort?.on('message', (job: FuzzJob) => {
  void runJob(job).then((o) => parentPort!.postMessage(o));
});

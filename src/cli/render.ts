// `valo render`: jobs through one browser session (src/testing/session.ts). With -o, the files
// make one scene and one PNG; with --out-dir, each file (or each job of a --jobs list) gets
// its own PNG and the folder a summary.json.
import { mkdir } from 'node:fs/promises';
import { writeFileAtomic } from '../node/write-file.js';
import { basename, dirname, join, resolve } from 'node:path';
import { UsageError } from './args.js';
import { RenderError, startEngine, type SessionJob, type SessionOptions } from '../testing/index.js';

export interface RenderTask extends SessionJob {
  /** Where the PNG goes. */
  out: string;
}

export interface RenderSummaryEntry {
  files: string[];
  out: string;
  ok: boolean;
  ms: number;
  error?: string;
}

export interface RenderSummary {
  renders: RenderSummaryEntry[];
  ok: number;
  failed: number;
  /** Starting the engine: Chromium and the viewer page, or headless-gl. */
  startMs: number;
  totalMs: number;
}

/** Renders every task in one session; a task that fails is reported and the rest go on. */
export async function renderAll(
  tasks: RenderTask[],
  options: SessionOptions,
  onDone: (e: RenderSummaryEntry) => void = () => {},
): Promise<RenderSummary> {
  const t0 = performance.now();
  const session = await startEngine(options);
  const startMs = performance.now() - t0;
  const renders: RenderSummaryEntry[] = [];
  try {
    for (const { out, ...job } of tasks) {
      const t = performance.now();
      const files = [...(job.paths ?? []), ...(job.bytes ?? []).map((b) => b.name)];
      try {
        const png = await session.render(job);
        await mkdir(dirname(resolve(out)), { recursive: true });
        await writeFileAtomic(out, png);
        renders.push({ files, out, ok: true, ms: Math.round(performance.now() - t) });
      } catch (e) {
        if (!(e instanceof RenderError)) throw e;
        renders.push({ files, out, ok: false, ms: Math.round(performance.now() - t), error: e.message });
      }
      onDone(renders.at(-1)!);
    }
  } finally {
    await session.close();
  }
  const ok = renders.filter((r) => r.ok).length;
  return {
    renders,
    ok,
    failed: renders.length - ok,
    startMs: Math.round(startMs),
    totalMs: Math.round(performance.now() - t0),
  };
}

/**
 * Every task's PNG, named once over the whole batch: a task with no `out` of its own (a
 * positional file with --out-dir, a job without "out") is named after its first file, numbered
 * where two share a base name (hero.png, hero-2.png); two tasks that name the same `out`
 * themselves are refused, since one would silently replace the other.
 */
export function nameOutputs(tasks: RenderTask[], dir: string): RenderTask[] {
  const taken = new Map<string, number>();
  for (const [i, t] of tasks.entries()) {
    if (!t.out) continue;
    const key = resolve(t.out);
    const other = taken.get(key);
    if (other !== undefined)
      throw new UsageError(`renders ${other + 1} and ${i + 1} both write ${t.out}; give each its own "out"`);
    taken.set(key, i);
  }
  const used = new Set(taken.keys());
  return tasks.map((t) => {
    if (t.out) return t;
    const first = t.paths?.[0] ?? t.bytes?.[0]?.name ?? 'render';
    const stem = basename(first).replace(/\.[^.]+$/, '') || 'render';
    let out = join(dir, `${stem}.png`);
    for (let n = 2; used.has(resolve(out)); n++) out = join(dir, `${stem}-${n}.png`);
    used.add(resolve(out));
    return { ...t, out };
  });
}

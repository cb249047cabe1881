// `valo render`: jobs through one browser session (src/testing/session.ts). With -o, the files
// make one scene and one PNG; with --out-dir, each file (or each job of a --jobs list) gets
// its own PNG and the folder a summary.json.
import { mkdir, writeFile } from 'node:fs/promises';
import { basename, dirname, join, resolve } from 'node:path';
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
        await writeFile(out, png);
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

/** The PNG for a file in an output folder: its base name, numbered where two share one. */
export function outNames(files: string[], dir: string): string[] {
  const seen = new Map<string, number>();
  return files.map((f) => {
    const stem = basename(f).replace(/\.[^.]+$/, '') || 'render';
    const n = (seen.get(stem) ?? 0) + 1;
    seen.set(stem, n);
    return join(dir, n === 1 ? `${stem}.png` : `${stem}-${n}.png`);
  });
}

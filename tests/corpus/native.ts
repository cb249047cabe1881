// The corpus runner's `--native`: each file through the C++ twin too (valo-native-info, which
// reads FBX with ufbx), and the agreement of its scene with the TS bridge's, file by file.
import { spawnSync } from 'node:child_process';

export interface NativeOutcome {
  ok: boolean;
  code?: string;
  error?: string;
  triangles?: number;
  bounds?: { min: number[]; max: number[] } | null;
  /** A crash or time-out of the twin itself, not an error it reported. */
  crash?: string;
}

export interface SceneSummary {
  triangles?: number;
  bounds?: { min: number[]; max: number[] } | null;
}

/** Bounds agree when every corner coordinate is within this fraction of the TS box's diagonal. */
export const BOUNDS_TOLERANCE = 1e-3;

/**
 * Runs valo-native-info over the files, a batch to a process; a batch that dies is run again
 * a file at a time, so one crash names its file and costs no other file its result.
 */
export function runNative(bin: string, files: string[], batch = 40, timeoutMs = 120_000): Map<string, NativeOutcome> {
  const out = new Map<string, NativeOutcome>();
  const runOnce = (list: string[]) => {
    const r = spawnSync(bin, list, { encoding: 'utf8', timeout: timeoutMs, maxBuffer: 1 << 28 });
    for (const line of r.stdout.split('\n')) {
      if (!line.trim()) continue;
      const j = JSON.parse(line) as NativeOutcome & { file: string };
      out.set(j.file, j);
    }
    return r;
  };
  for (let i = 0; i < files.length; i += batch) {
    const list = files.slice(i, i + batch);
    const r = runOnce(list);
    if (r.status === 0) continue;
    for (const f of list) {
      if (out.has(f)) continue;
      const one = runOnce([f]);
      if (!out.has(f)) {
        const why =
          one.error?.message.includes('ETIMEDOUT') || one.signal === 'SIGTERM'
            ? 'timeout'
            : `${one.signal ?? `exit ${one.status}`}`;
        out.set(f, { ok: false, crash: `${why} ${one.stderr.split('\n').slice(-3).join(' ').trim()}`.trim() });
      }
    }
  }
  return out;
}

export interface Agreement {
  triangles: boolean;
  bounds: boolean;
  /** The largest corner difference over the TS box's diagonal. */
  boundsErr: number;
}

export function agreement(ts: SceneSummary, native: NativeOutcome): Agreement {
  const triangles = ts.triangles === native.triangles;
  const a = ts.bounds ?? null;
  const b = native.bounds ?? null;
  if (!a || !b) return { triangles, bounds: a === b, boundsErr: a === b ? 0 : Infinity };
  const diagonal = Math.hypot(...a.max.map((x, i) => x - a.min[i]!));
  let err = 0;
  for (const k of ['min', 'max'] as const)
    for (let i = 0; i < 3; i++) err = Math.max(err, Math.abs(a[k][i]! - b[k][i]!) / Math.max(diagonal, 1e-9));
  return { triangles, bounds: err <= BOUNDS_TOLERANCE, boundsErr: err };
}

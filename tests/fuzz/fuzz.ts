// The fuzz harness: structure-aware mutants through every reader of untrusted bytes. TS: the
// bridge (FBX, zips), the .valo reader, the Node image decoders and the screenshot server's
// URL handling, in a child under a memory cap (lanes.ts). The C++ twin: its FBX path, .valo
// reader and image decoder built with AddressSanitizer and UBSan. Each input ends as ok, a
// typed error (or a refusal), an untyped exception, a crash, a hang, the memory cap, a
// sanitizer report or a leak (a file the server was not given); all but the first two, and
// any .valo file the two readers judge differently, are failures, kept as recipes.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { ValoError } from '../../src/errors.ts';
import { readValo } from '../../src/format/valo-file.ts';
import type { FuzzOutcome } from './fuzz-child.ts';
import { ChildLane, NativeLane } from './lanes.ts';
import { mutateFBX, mutateValo, type Mutant, type Recipe } from './mutate.ts';
import { mutateImage } from './mutate-image.ts';
import { mutateUrl } from './mutate-url.ts';
import { mutateZip } from './mutate-zip.ts';
import type { FuzzSource } from './sources.ts';

export type { FuzzSource } from './sources.ts';
export const FUZZ_TARGETS = [
  'fbx',
  'valo',
  'zip',
  'image',
  'url',
  'native-fbx',
  'native-valo',
  'native-image',
] as const;
export type FuzzTarget = (typeof FUZZ_TARGETS)[number];

/** What a target reads: the kind of its sources and of the job its lane runs. */
export function kindOf(target: FuzzTarget): 'fbx' | 'valo' | 'zip' | 'image' | 'url' {
  return target.replace(/^native-/, '') as 'fbx' | 'valo' | 'zip' | 'image' | 'url';
}

export interface FuzzFailure {
  target: FuzzTarget;
  recipe: Recipe;
  mutation: string;
  verdict: string;
  detail: string;
}

export interface FuzzReport {
  target: FuzzTarget;
  inputs: number;
  /** Verdict classes: ok, typed error, exception, crash, hang, memory, sanitizer, leak, disagree. */
  counts: Record<string, number>;
  /** Typed errors by code. */
  codes: Record<string, number>;
  failures: FuzzFailure[];
  seconds: number;
}

export interface FuzzOptions {
  target: FuzzTarget;
  sources: readonly FuzzSource[];
  seed: number;
  /** Stop after this many inputs, or after `seconds`, whichever comes first. */
  count?: number;
  seconds?: number;
  /** The twin's build with the sanitizers (VALO_SANITIZE=ON), for the native targets. */
  nativeBuild?: string;
  /** Per input; a worker or child past it is a hang. */
  timeoutMs?: number;
  /** Only these recipes (a replay). */
  only?: readonly Recipe[];
  onProgress?: (r: FuzzReport) => void;
}

const CLASSES = ['ok', 'typed error', 'exception', 'crash', 'hang', 'memory', 'sanitizer', 'leak', 'disagree'] as const;

export function classOf(verdict: string): (typeof CLASSES)[number] {
  if (verdict === 'ok') return 'ok';
  if (verdict.startsWith('error:')) return 'typed error';
  return (CLASSES as readonly string[]).includes(verdict) ? (verdict as (typeof CLASSES)[number]) : 'exception';
}

const MUTATORS = { fbx: mutateFBX, valo: mutateValo, zip: mutateZip, image: mutateImage, url: mutateUrl };

export function mutantOf(target: FuzzTarget, source: Uint8Array, r: Recipe): Mutant {
  return MUTATORS[kindOf(target)](source, r);
}

/** The TS reader's verdict on .valo bytes, in this thread: ok or error:CODE, else exception. */
export function tsValoVerdict(bytes: Uint8Array, name: string): FuzzOutcome {
  try {
    readValo(bytes, name);
    return { verdict: 'ok', detail: '' };
  } catch (e) {
    if (e instanceof ValoError) return { verdict: `error:${e.code}`, detail: e.message };
    return { verdict: 'exception', detail: String(e) };
  }
}

export async function fuzz(o: FuzzOptions): Promise<FuzzReport> {
  const started = Date.now();
  const timeoutMs = o.timeoutMs ?? 10_000;
  const report: FuzzReport = {
    target: o.target,
    inputs: 0,
    counts: Object.fromEntries(CLASSES.map((c) => [c, 0])),
    codes: {},
    failures: [],
    seconds: 0,
  };
  if (!o.sources.length) throw new Error(`fuzz ${o.target}: no source files`);
  const native = o.target.startsWith('native-');
  const kind = kindOf(o.target);
  if (native && !(o.nativeBuild && existsSync(join(o.nativeBuild, 'valo-fuzz-target'))))
    throw new Error(`fuzz ${o.target}: no valo-fuzz-target in ${o.nativeBuild}`);
  if (native && (kind === 'zip' || kind === 'url')) throw new Error(`fuzz ${o.target}: the twin reads no ${kind}`);
  const lane = native
    ? new NativeLane(join(o.nativeBuild!, 'valo-fuzz-target'), kind as 'fbx' | 'valo' | 'image', timeoutMs)
    : new ChildLane(timeoutMs);
  const byName = new Map(o.sources.map((s) => [s.name, s.bytes]));
  const recipes = function* (): Generator<Recipe> {
    if (o.only) return yield* o.only;
    for (let index = 0; ; index++) yield { source: o.sources[index % o.sources.length]!.name, seed: o.seed, index };
  };
  try {
    for (const recipe of recipes()) {
      if (o.count !== undefined && report.inputs >= o.count) break;
      if (o.seconds !== undefined && Date.now() - started > o.seconds * 1000) break;
      const source = byName.get(recipe.source);
      if (!source) throw new Error(`fuzz: no source named ${recipe.source}`);
      const m = mutantOf(o.target, source, recipe);
      const name = `${recipe.source}#${recipe.seed}:${recipe.index}`;
      // An image keeps its source's extension: TGA has no signature of its own.
      const ext = kind === 'image' ? (/\.(\w+)$/.exec(recipe.source)?.[1] ?? 'img') : kind;
      let out =
        lane instanceof NativeLane
          ? await lane.run(m.bytes, ext)
          : await lane.run({ target: kind, name: kind === 'image' ? `${name}.${ext}` : name, bytes: m.bytes });
      if (
        o.target === 'native-valo' &&
        classOf(out.verdict) !== 'crash' &&
        classOf(out.verdict) !== 'sanitizer' &&
        classOf(out.verdict) !== 'hang'
      ) {
        // One contract for both readers: the same code for the same file.
        const ts = tsValoVerdict(m.bytes, name);
        if (ts.verdict !== out.verdict)
          out = {
            verdict: 'disagree',
            detail: `native ${out.verdict} (${out.detail.slice(0, 120)}); TS ${ts.verdict} (${ts.detail.slice(0, 120)})`,
          };
      }
      report.inputs++;
      const c = classOf(out.verdict);
      report.counts[c]!++;
      if (c === 'typed error') report.codes[out.verdict.slice(6)] = (report.codes[out.verdict.slice(6)] ?? 0) + 1;
      else if (c !== 'ok')
        report.failures.push({
          target: o.target,
          recipe,
          mutation: m.mutation,
          verdict: out.verdict,
          detail: out.detail,
        });
      if (report.inputs % 200 === 0) {
        report.seconds = (Date.now() - started) / 1000;
        o.onProgress?.(report);
      }
    }
  } finally {
    lane.close();
  }
  report.seconds = (Date.now() - started) / 1000;
  return report;
}

/** One line a target: inputs, each class, and the typed errors by code. */
export function formatReport(r: FuzzReport): string {
  const classes = CLASSES.map((c) => `${c} ${r.counts[c]}`).join(', ');
  const codes = Object.entries(r.codes)
    .sort((a, b) => b[1] - a[1])
    .map(([k, v]) => `${k} ${v}`)
    .join(', ');
  return `${r.target.padEnd(11)} ${String(r.inputs).padStart(6)} inputs in ${r.seconds.toFixed(0)} s: ${classes}${codes ? ` (typed: ${codes})` : ''}`;
}

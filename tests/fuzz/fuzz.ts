// The fuzz harness: structure-aware mutants (tests/fuzz/mutate.ts) through the TS bridge and
// .valo reader (in a worker with a time-out, as the corpus runner does) and through the C++
// twin's FBX path and .valo reader built with AddressSanitizer and UBSan. Each input ends as
// ok, a typed error, an untyped exception, a crash, a hang or a sanitizer report; the last
// four, and any .valo file the two readers judge differently, are failures, kept as recipes.
import { spawn, type ChildProcessWithoutNullStreams } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createInterface } from 'node:readline';
import { Worker } from 'node:worker_threads';
import { ValoError } from '../../src/errors.ts';
import { readValo } from '../../src/format/valo-file.ts';
import { ROOT } from '../native-build.ts';
import { mutateFBX, mutateValo, type Mutant, type Recipe } from './mutate.ts';
import type { FuzzJob, FuzzOutcome } from './fuzz-worker.ts';

export type FuzzTarget = 'fbx' | 'valo' | 'native-fbx' | 'native-valo';
export const FUZZ_TARGETS: readonly FuzzTarget[] = ['fbx', 'valo', 'native-fbx', 'native-valo'];

export interface FuzzSource {
  name: string;
  bytes: Uint8Array;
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
  /** Verdict classes: ok, typed error, exception, crash, hang, sanitizer, disagree. */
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

const CLASSES = ['ok', 'typed error', 'exception', 'crash', 'hang', 'sanitizer', 'disagree'] as const;

export function classOf(verdict: string): (typeof CLASSES)[number] {
  if (verdict === 'ok') return 'ok';
  if (verdict.startsWith('error:')) return 'typed error';
  return (CLASSES as readonly string[]).includes(verdict) ? (verdict as (typeof CLASSES)[number]) : 'exception';
}

export function mutantOf(target: FuzzTarget, source: Uint8Array, r: Recipe): Mutant {
  return target === 'valo' || target === 'native-valo' ? mutateValo(source, r) : mutateFBX(source, r);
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

/** The TS side: one worker, replaced when it hangs or dies. */
class WorkerLane {
  private worker = this.spawn();
  constructor(private timeoutMs: number) {}
  private spawn(): Worker {
    return new Worker(new URL('./fuzz-worker.mjs', import.meta.url), {
      resourceLimits: { maxOldGenerationSizeMb: 2048 },
    });
  }
  async run(job: FuzzJob): Promise<FuzzOutcome> {
    const outcome = await new Promise<FuzzOutcome | 'hang' | Error>((res) => {
      const timer = setTimeout(() => res('hang'), this.timeoutMs);
      const done = (v: FuzzOutcome | Error) => {
        clearTimeout(timer);
        this.worker.off('message', done);
        this.worker.off('error', done);
        res(v);
      };
      this.worker.on('message', done);
      this.worker.on('error', done);
      this.worker.postMessage(job);
    });
    if (outcome === 'hang' || outcome instanceof Error) {
      await this.worker.terminate();
      this.worker = this.spawn();
      return outcome === 'hang'
        ? { verdict: 'hang', detail: `no answer in ${this.timeoutMs} ms` }
        : { verdict: 'crash', detail: `${outcome.name}: ${outcome.message}` };
    }
    return outcome;
  }
  close(): Promise<number> {
    return this.worker.terminate();
  }
}

/** The native side: valo-fuzz-target reads paths on stdin and forks a child for each. */
class NativeLane {
  private child: ChildProcessWithoutNullStreams;
  private lines: AsyncIterator<string>;
  private dir = join(tmpdir(), `valo-fuzz-${process.pid}-${Date.now()}`);
  private n = 0;
  constructor(binary: string, target: 'fbx' | 'valo', timeoutMs: number) {
    mkdirSync(this.dir, { recursive: true });
    this.child = spawn(binary, ['--target', target, '--timeout-ms', String(timeoutMs)], {
      stdio: ['pipe', 'pipe', 'pipe'],
    });
    this.child.stderr.resume();
    this.lines = createInterface({ input: this.child.stdout })[Symbol.asyncIterator]();
  }
  async run(bytes: Uint8Array, ext: string): Promise<FuzzOutcome> {
    const path = join(this.dir, `m${this.n++ % 64}.${ext}`);
    writeFileSync(path, bytes);
    this.child.stdin.write(`${path}\n`);
    const next = await this.lines.next();
    if (next.done) return { verdict: 'crash', detail: 'valo-fuzz-target itself exited' };
    const [, verdict = 'exception', detail = ''] = next.value.split('\t');
    return { verdict, detail };
  }
  close(): void {
    this.child.stdin.end();
    rmSync(this.dir, { recursive: true, force: true });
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
  const kind = o.target === 'fbx' || o.target === 'native-fbx' ? 'fbx' : 'valo';
  if (native && !(o.nativeBuild && existsSync(join(o.nativeBuild, 'valo-fuzz-target'))))
    throw new Error(`fuzz ${o.target}: no valo-fuzz-target in ${o.nativeBuild}`);
  const lane = native
    ? new NativeLane(join(o.nativeBuild!, 'valo-fuzz-target'), kind, timeoutMs)
    : new WorkerLane(timeoutMs);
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
      let out =
        lane instanceof NativeLane
          ? await lane.run(m.bytes, kind)
          : await lane.run({ target: kind, name, bytes: m.bytes });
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
    await lane.close();
  }
  report.seconds = (Date.now() - started) / 1000;
  return report;
}

// ---- sources -----------------------------------------------------------------------------

interface ManifestRow {
  path: string;
  bytes: number;
  sha256: string;
  format: string;
  category: string;
  gate: string;
}

function manifest(corpus: string): ManifestRow[] {
  const file = join(corpus, 'MANIFEST.tsv');
  if (!existsSync(file)) return [];
  const [head, ...rows] = readFileSync(file, 'utf8').trim().split('\n');
  const cols = head!.split('\t');
  const at = (name: string) => cols.indexOf(name);
  return rows.map((line) => {
    const c = line.split('\t');
    return {
      path: c[at('path')]!,
      bytes: Number(c[at('bytes')]),
      sha256: c[at('sha256')]!,
      format: c[at('format')]!,
      category: c[at('category')]!,
      gate: c[at('fbxloader_gate')]!,
    };
  });
}

/** Valid little-endian binary and ASCII corpus files under `maxBytes`, a fixed spread of them by hash. */
export function corpusFBX(corpus: string, limit: number, maxBytes = 200_000): FuzzSource[] {
  return manifest(corpus)
    .filter(
      (r) =>
        r.category === 'valid' &&
        r.gate === 'accept' &&
        (r.format === 'binary' || r.format === 'ascii') &&
        r.bytes < maxBytes &&
        existsSync(join(corpus, r.path)),
    )
    .sort((a, b) => a.sha256.localeCompare(b.sha256))
    .slice(0, limit)
    .map((r) => ({ name: `corpus/${r.path}`, bytes: new Uint8Array(readFileSync(join(corpus, r.path))) }));
}

/** The repository's own sources: the default scene as binary and ASCII FBX, and as .valo. */
export async function ownSources(): Promise<{ fbx: FuzzSource[]; valo: FuzzSource[] }> {
  const { readFBXTree, inflateAll } = await import('../../src/fbx/fbx-tree.ts');
  const { writeFBXAscii } = await import('./fbx-ascii.ts');
  const { writeValo } = await import('../../src/format/valo-file.ts');
  const { animatedScene } = await import('./animated-scene.ts');
  const { shadowScene } = await import('./shadow-scene.ts');
  const binary = new Uint8Array(readFileSync(join(ROOT, 'public/default/valo-default.fbx')));
  const doc = readFBXTree(binary);
  inflateAll(doc.nodes);
  return {
    fbx: [
      { name: 'valo-default.fbx', bytes: binary },
      { name: 'valo-default-ascii.fbx', bytes: new TextEncoder().encode(writeFBXAscii(doc.nodes, doc.version)) },
    ],
    valo: [
      {
        name: 'valo-default.valo',
        bytes: new Uint8Array(readFileSync(join(ROOT, 'public/default/valo-default.valo'))),
      },
      { name: 'animated.valo', bytes: new Uint8Array(writeValo(animatedScene(), { source: 'animated.fbx' })) },
      { name: 'shadows.valo', bytes: new Uint8Array(writeValo(shadowScene(), { source: 'shadows.fbx' })) },
    ],
  };
}

/** Corpus files converted to .valo by the TS bridge, in memory: they never enter the repository. */
export async function corpusValo(corpus: string, limit: number): Promise<FuzzSource[]> {
  return valoOf(corpus, corpusFBX(corpus, limit * 3, 400_000), limit);
}

/** These corpus files (paths under the corpus) converted to .valo, those the bridge reads. */
export async function corpusValoOf(corpus: string, files: string[]): Promise<FuzzSource[]> {
  const found = files
    .filter((f) => existsSync(join(corpus, f)))
    .map((f) => ({ name: `corpus/${f}`, bytes: new Uint8Array(readFileSync(join(corpus, f))) }));
  return valoOf(corpus, found, found.length);
}

async function valoOf(corpus: string, files: FuzzSource[], limit: number): Promise<FuzzSource[]> {
  const { loadInProcess } = await import('../../src/fbx/parse.ts');
  const { writeValo } = await import('../../src/format/valo-file.ts');
  const { decodeImageNode } = await import('../../src/node/images.ts');
  const { diskResolver } = await import('../../src/node/files.ts');
  const out: FuzzSource[] = [];
  for (const f of files) {
    if (out.length >= limit) break;
    try {
      const abs = join(corpus, f.name.slice('corpus/'.length));
      const r = await loadInProcess([{ name: f.name, data: f.bytes }], {
        imageDecoder: decodeImageNode,
        resolveFile: diskResolver(abs),
        timeoutMs: 20_000,
      });
      out.push({
        name: f.name.replace(/\.fbx$/i, '.valo'),
        bytes: new Uint8Array(writeValo(r.scene, { source: f.name })),
      });
    } catch {
      // A file the bridge refuses is no source for .valo mutants.
    }
  }
  return out;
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

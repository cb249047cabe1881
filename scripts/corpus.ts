// The corpus conformance runner: `npm run corpus -- [DIR] [--json FILE] [--baseline FILE] [--update-baseline] [--native [--native-bin PATH]]`.
// Loads every FBX below DIR, each in a worker thread with a time-out, compares with ufbx's
// reference .obj files where there are any, prints a Markdown summary, and fails when a
// file that passed in the baseline no longer does. With --native, each file goes through the
// C++ twin as well (valo-native-info) and the two scenes' triangles and bounds are compared.
import { Worker } from 'node:worker_threads';
import { existsSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { availableParallelism } from 'node:os';
import type { CorpusJob, CorpusOutcome } from '../tests/corpus/corpus-worker.ts';
import { BOUNDS_TOLERANCE, agreement, runNative, type NativeOutcome } from '../tests/corpus/native.ts';

interface Row extends Omit<CorpusOutcome, 'status'> {
  status: CorpusOutcome['status'] | 'timeout';
  ms: number;
}

const args = process.argv.slice(2);
const flag = (name: string) => {
  const i = args.indexOf(name);
  return i >= 0 ? args.splice(i, 2)[1] : undefined;
};
const has = (name: string) => {
  const i = args.indexOf(name);
  if (i >= 0) args.splice(i, 1);
  return i >= 0;
};
const jsonOut = flag('--json');
const baselinePath = flag('--baseline');
const updateBaseline = has('--update-baseline');
const timeoutMs = Number(flag('--timeout') ?? 60_000);
const jobs = Number(flag('--jobs') ?? Math.max(1, Math.min(availableParallelism(), 4)));
const nativeBin = resolve(flag('--native-bin') ?? 'build/native/valo-native-info');
const native = has('--native');
const dir = resolve(args[0] ?? '../shared/corpus');
if (native && !existsSync(nativeBin)) {
  console.error(
    `corpus: --native needs ${nativeBin}; build it with: cmake -S native -B build/native && cmake --build build/native --target valo-native-info`,
  );
  process.exit(2);
}

if (!existsSync(dir)) {
  console.log(`corpus: ${dir} does not exist; nothing to run.`);
  process.exit(0);
}

function walk(d: string): string[] {
  return readdirSync(d).flatMap((f) => {
    const p = join(d, f);
    return statSync(p).isDirectory() ? walk(p) : /\.fbx$/i.test(f) ? [p] : [];
  });
}

// Reference .obj files from MANIFEST.tsv: a static reference, or an animated one at time 0,
// which is compared with the scene posed as its animation stack has it then.
const references = new Map<string, string>();
const animations = new Map<string, { stack?: string; time: number }>();
/** Every frame reference of a file (ufbx/_frame_refs.tsv), checked through the playback path. */
const frameJobs = new Map<string, { reference: string; stack?: string; time: number }[]>();
const frameRows: { obj: string; stack?: string; time: number }[] = [];
const manifest = join(dir, 'MANIFEST.tsv');
if (existsSync(manifest)) {
  const frames = new Map<string, number>();
  const stacks = new Map<string, string>();
  const framesFile = join(dir, 'ufbx/_frame_refs.tsv');
  if (existsSync(framesFile)) {
    for (const line of readFileSync(framesFile, 'utf8').trim().split('\n').slice(1)) {
      const [obj, stack, , seconds, , flags] = line.split('\t');
      const named = stack && stack !== '(default stack)' ? stack : undefined;
      // Rows with load flags (unit scaling, axis changes) test ufbx's options, not the frame.
      if (flags === '0' && !frameRows.some((r) => r.obj === obj && r.stack === named))
        frameRows.push({ obj: obj!, ...(named ? { stack: named } : {}), time: Number(seconds) });
      // The first row of an .obj wins (later rows repeat it with other load flags).
      if (frames.has(obj!)) continue;
      frames.set(obj!, Number(seconds));
      if (stack && stack !== '(default stack)') stacks.set(obj!, stack);
    }
  }
  for (const line of readFileSync(manifest, 'utf8').trim().split('\n').slice(1)) {
    const cols = line.split('\t');
    const refs = (cols[7] ?? '').split(/\s+/).filter(Boolean);
    // `<base>.obj` is the static reference of `<base>_<version>_<ascii|binary>.fbx`;
    // `<base>_<N>.obj` and `<base>_<stack>_<N>.obj` are animated frames, used only at time 0.
    const m = /^(.*)_\d+_(?:ascii|binary)\.fbx$/i.exec(cols[0]!);
    if (!m) continue;
    const base = m[1]!;
    const own = (r: string) =>
      r === `${base}.obj` || (r.startsWith(`${base}_`) && /^[A-Za-z0-9]*_?\d+\.obj$/.test(r.slice(base.length + 1)));
    const candidates = refs.filter(own);
    const pick =
      candidates.find((r) => r === `${base}.obj`) ?? candidates.find((r) => frames.get(r.split('/').pop()!) === 0);
    if (pick && existsSync(join(dir, pick))) {
      references.set(cols[0]!, join(dir, pick));
      const obj = pick.split('/').pop()!;
      const stack = stacks.get(obj);
      if (frames.has(obj)) animations.set(cols[0]!, { ...(stack ? { stack } : {}), time: frames.get(obj)! });
    }
  }
}

// Frame references by file, as ufbx's tests pair them: `<base>_<version>_<format>.fbx` has
// `<base>_<N>.obj` of its default stack and `<base>_<stack>_<N>.obj` of a named one;
// a variant `…_<format>_<name>.fbx` has `<base>_<name>_<N>.obj` of its default stack, and
// `…_combined.fbx` the named stacks' frames.
const manifestPaths = existsSync(manifest)
  ? readFileSync(manifest, 'utf8')
      .trim()
      .split('\n')
      .slice(1)
      .map((l) => l.split('\t')[0]!)
  : [];
// Where a `_combined` variant holds the named stacks, the plain file has none of them.
const combined = new Set(manifestPaths.flatMap((p) => /^(.*)_combined\.fbx$/i.exec(p)?.[1] ?? []));
for (const path of manifestPaths) {
  const m = /^(.*)_\d+_(?:ascii|binary)(?:_(\w+))?\.fbx$/i.exec(path);
  if (!m) continue;
  const [base, variant] = [m[1]!.slice(m[1]!.lastIndexOf('/') + 1), m[2]];
  const folder = path.slice(0, path.lastIndexOf('/') + 1);
  const list = frameRows.flatMap((f) => {
    const own =
      variant === undefined
        ? f.stack === undefined
          ? new RegExp(`^${base}_\\d+\\.obj$`).test(f.obj)
          : !combined.has(path.replace(/\.fbx$/i, '')) &&
            f.obj.toLowerCase().startsWith(`${base}_${f.stack.toLowerCase()}_`)
        : variant === 'combined'
          ? f.stack !== undefined && f.obj.toLowerCase().startsWith(`${base}_${f.stack.toLowerCase()}_`)
          : f.stack === undefined && new RegExp(`^${base}_${variant}_\\d+\\.obj$`).test(f.obj);
    const reference = join(dir, folder, f.obj);
    return own && existsSync(reference) ? [{ reference, ...(f.stack ? { stack: f.stack } : {}), time: f.time }] : [];
  });
  if (list.length) frameJobs.set(path, list);
}

const files = walk(dir).sort();
const rows: Row[] = [];
const started = Date.now();
const workerUrl = new URL('../tests/corpus/corpus-worker.mjs', import.meta.url);

async function pool(): Promise<void> {
  let next = 0;
  const lane = async (): Promise<void> => {
    let worker = spawn();
    while (next < files.length) {
      const abs = files[next++]!;
      const path = relative(dir, abs);
      const ref = references.get(path);
      const anim = animations.get(path);
      const frames = frameJobs.get(path);
      const job: CorpusJob = {
        path,
        abs,
        ...(ref ? { reference: ref } : {}),
        ...(anim ? { animation: anim } : {}),
        ...(frames ? { frames } : {}),
        ...(native ? { bounds: true } : {}),
      };
      const t0 = Date.now();
      const outcome = await new Promise<CorpusOutcome | 'timeout' | Error>((res) => {
        const timer = setTimeout(() => res('timeout'), timeoutMs);
        const done = (v: CorpusOutcome | Error) => {
          clearTimeout(timer);
          worker.off('message', done);
          worker.off('error', done);
          res(v);
        };
        worker.on('message', done);
        worker.on('error', done);
        worker.postMessage(job);
      });
      const ms = Date.now() - t0;
      if (outcome === 'timeout' || outcome instanceof Error) {
        // A hung or dead worker is replaced; the file is recorded as such.
        await worker.terminate();
        worker = spawn();
        rows.push(
          outcome === 'timeout'
            ? { path, status: 'timeout', ms }
            : { path, status: 'crash', error: outcome.message, ms },
        );
      } else rows.push({ ...outcome, ms });
    }
    await worker.terminate();
  };
  await Promise.all(Array.from({ length: jobs }, lane));
}

function spawn(): Worker {
  return new Worker(workerUrl, { resourceLimits: { maxOldGenerationSizeMb: 4096 } });
}

await pool();
rows.sort((a, b) => a.path.localeCompare(b.path));
const seconds = (Date.now() - started) / 1000;

const count = (s: string) => rows.filter((r) => r.status === s).length;
const withRef = rows.filter((r) => r.reference);
const refOk = withRef.filter((r) => r.reference!.ok);
const lines = [
  `# Corpus conformance: ${dir}`,
  '',
  `${rows.length} files in ${seconds.toFixed(0)} s.`,
  '',
  '| status | files |',
  '|---|---|',
  ...['ok', 'error', 'crash', 'timeout'].map((s) => `| ${s} | ${count(s)} |`),
  '',
  `Reference geometry: ${refOk.length} of ${withRef.length} ok files with a reference .obj match within tolerance (${withRef.length ? ((100 * refOk.length) / withRef.length).toFixed(1) : '0'}%).`,
];
/** A frame check's name in the baseline: the file, the reference and the time. */
function frameId(f: { file: string; path: string; time: number }): string {
  return `${f.file} @ ${f.path.split('/').pop()} @ ${f.time}`;
}

// Frame references through the playback path (AnimationPlayer), file by file.
const frameChecks = rows.flatMap((r) => (r.frames ?? []).map((f) => ({ file: r.path, ...f })));
const framesMissed = [...frameJobs].filter(([p]) => !rows.find((r) => r.path === p)?.frames);
if (frameChecks.length || framesMissed.length) {
  const okFrames = frameChecks.filter((f) => f.ok).length;
  lines.push(
    '',
    '## Animation frames (playback path)',
    '',
    `${okFrames} of ${frameChecks.length + framesMissed.reduce((n, [, list]) => n + list.length, 0)} frame references match through the AnimationPlayer (${framesMissed.length} file(s) with frames did not load).`,
    '',
    '| file | clip | time (s) | reference | ok | aabb | max dist |',
    '|---|---|---|---|---|---|---|',
    ...frameChecks.map(
      (f) =>
        `| ${f.file} | ${f.clip ?? f.error ?? ''} | ${f.time} | ${f.path.split('/').pop()} | ${f.ok ? 'yes' : 'no'} | ${f.aabbRelErr?.toExponential(2) ?? ''} | ${f.maxDistRel?.toExponential(2) ?? ''} |`,
    ),
    ...framesMissed.map(([p, list]) => `| ${p} | (did not load) | ${list.map((f) => f.time).join(', ')} | | no | | |`),
  );
}
const crashes = rows.filter((r) => r.status === 'crash' || r.status === 'timeout');
if (crashes.length)
  lines.push(
    '',
    '## Crashes and time-outs',
    '',
    ...crashes.map((r) => `- ${r.path}: ${r.status} ${r.error?.split('\n')[0] ?? ''}`),
  );
const mismatches = withRef.filter((r) => !r.reference!.ok);
if (mismatches.length) {
  lines.push('', '## Reference mismatches', '', '| file | aabb | area | max dist |', '|---|---|---|---|');
  for (const r of mismatches)
    lines.push(
      `| ${r.path} | ${r.reference!.aabbRelErr.toExponential(2)} | ${r.reference!.areaRelErr.toExponential(2)} | ${r.reference!.maxDistRel.toExponential(2)} |`,
    );
}
if (native) lines.push(...nativeSection());
const slow = [...rows].sort((a, b) => b.ms - a.ms).slice(0, 5);
lines.push('', `Slowest: ${slow.map((r) => `${r.path} ${r.ms} ms`).join(', ')}`);

/** The twin beside the TS bridge: who loads what, and where both load, whether they agree. */
function nativeSection(): string[] {
  const t0 = Date.now();
  const results = runNative(nativeBin, files);
  const secs = ((Date.now() - t0) / 1000).toFixed(0);
  const meta = new Map<string, { category: string; gate: string; version: string }>();
  if (existsSync(manifest))
    for (const line of readFileSync(manifest, 'utf8').trim().split('\n').slice(1)) {
      const c = line.split('\t');
      meta.set(c[0]!, { version: c[4]!, category: c[5]!, gate: c[6]! });
    }
  const table = (title: string, subset: Row[]) => {
    const pairs = subset.map(
      (r) => [r, results.get(join(dir, r.path)) ?? ({ ok: false, crash: 'no result' } as NativeOutcome)] as const,
    );
    const both = pairs.filter(([t, n]) => t.status === 'ok' && n.ok);
    const agreements = both.map(([t, n]) => agreement(t, n));
    const tri = agreements.filter((a) => a.triangles).length;
    const box = agreements.filter((a) => a.bounds).length;
    const all = agreements.filter((a) => a.triangles && a.bounds).length;
    const pct = (n: number) => (both.length ? ((100 * n) / both.length).toFixed(1) : '0');
    return [
      '',
      `### ${title}`,
      '',
      '| | files |',
      '|---|---|',
      `| load in both | ${both.length} |`,
      `| TS only | ${pairs.filter(([t, n]) => t.status === 'ok' && !n.ok).length} |`,
      `| native only | ${pairs.filter(([t, n]) => t.status !== 'ok' && n.ok).length} |`,
      `| neither | ${pairs.filter(([t, n]) => t.status !== 'ok' && !n.ok).length} |`,
      `| native crash or time-out | ${pairs.filter(([, n]) => n.crash).length} |`,
      `| triangles agree | ${tri} (${pct(tri)}%) |`,
      `| bounds agree | ${box} (${pct(box)}%) |`,
      `| both agree | ${all} (${pct(all)}%) |`,
    ];
  };
  const valid = rows.filter((r) => meta.get(r.path)?.category === 'valid');
  const gate = valid.filter((r) => meta.get(r.path)?.gate === 'accept');
  const out = [
    '',
    `## The C++ twin beside the TS bridge (--native, ${secs} s)`,
    '',
    `Triangles must be equal; bounds agree when each corner is within ${BOUNDS_TOLERANCE} of the TS box's diagonal.`,
    ...table('All files', rows),
    ...(valid.length ? table('Valid files', valid) : []),
    ...(gate.length ? table("Valid files FBXLoader's version gate accepts", gate) : []),
  ];
  const disagree = rows.flatMap((r) => {
    const n = results.get(join(dir, r.path));
    if (r.status !== 'ok' || !n?.ok) return [];
    const a = agreement(r, n);
    return a.triangles && a.bounds ? [] : [{ r, n, a }];
  });
  if (disagree.length)
    out.push(
      '',
      '### Where both load and disagree',
      '',
      '| file | version | TS triangles | native triangles | bounds error |',
      '|---|---|---|---|---|',
      ...disagree.map(
        ({ r, n, a }) =>
          `| ${r.path} | ${meta.get(r.path)?.version ?? ''} | ${r.triangles} | ${n.triangles} | ${Number.isFinite(a.boundsErr) ? a.boundsErr.toExponential(2) : 'one is empty'} |`,
      ),
    );
  const crashed = rows.filter((r) => results.get(join(dir, r.path))?.crash);
  if (crashed.length)
    out.push(
      '',
      '### Native crashes and time-outs',
      '',
      ...crashed.map((r) => `- ${r.path}: ${results.get(join(dir, r.path))!.crash}`),
    );
  return out;
}

let regressions: string[] = [];
if (baselinePath && existsSync(baselinePath) && !updateBaseline) {
  const base = JSON.parse(readFileSync(baselinePath, 'utf8')) as {
    ok: string[];
    referenceOk: string[];
    framesOk?: string[];
  };
  const framesNow = new Set(frameChecks.filter((f) => f.ok).map(frameId));
  const now = new Map(rows.map((r) => [r.path, r]));
  regressions = [
    ...base.ok
      .filter((p) => now.get(p)?.status !== 'ok')
      .map((p) => `${p}: was ok, now ${now.get(p)?.status ?? 'missing'} ${now.get(p)?.error?.split('\n')[0] ?? ''}`),
    ...base.referenceOk
      .filter((p) => now.get(p) && !now.get(p)!.reference?.ok)
      .map((p) => `${p}: matched its reference before, not now`),
    ...(base.framesOk ?? [])
      .filter((id) => now.has(id.split(' @ ')[0]!) && !framesNow.has(id))
      .map((id) => `${id}: matched its frame before, not now`),
  ];
  lines.push(
    '',
    regressions.length
      ? `## Regressions against ${baselinePath}\n\n${regressions.map((r) => `- ${r}`).join('\n')}`
      : `No regressions against ${baselinePath}.`,
  );
}
console.log(lines.join('\n'));

if (jsonOut) {
  const report = {
    files: rows.map((r) => ({
      path: r.path,
      status: r.status,
      ms: r.ms,
      ...(r.error ? { error: r.error } : {}),
      ...(r.code ? { code: r.code } : {}),
      ...(r.triangles !== undefined ? { triangles: r.triangles } : {}),
      ...(r.reference ? { reference: { ...r.reference, path: relative(dir, r.reference.path) } } : {}),
    })),
  };
  writeFileSync(jsonOut, JSON.stringify(report, null, 1));
}
if (baselinePath && updateBaseline) {
  writeFileSync(
    baselinePath,
    JSON.stringify(
      {
        ok: rows.filter((r) => r.status === 'ok').map((r) => r.path),
        referenceOk: refOk.map((r) => r.path),
        framesOk: frameChecks.filter((f) => f.ok).map(frameId),
      },
      null,
      1,
    ) + '\n',
  );
  console.log(`\nBaseline written to ${baselinePath}.`);
}
const nativeCrashes = native ? lines.some((l) => l === '### Native crashes and time-outs') : false;
process.exit(crashes.length || regressions.length || nativeCrashes ? 1 : 0);

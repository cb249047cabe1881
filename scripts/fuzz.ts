// The fuzz harness: `npm run fuzz -- [--seconds N] [--count N] [--seed S] [--target a,b,…]
//   [--corpus DIR] [--replay FILE] [--docs]`. Every target by default (tests/fuzz/fuzz.ts,
// FUZZ_TARGETS), the seconds shared among them. --docs writes the run's figures into
// docs/reliability.md, between its fuzz markers.
// Failures are written as recipes to build/fuzz/failures.json; `--replay` runs those again.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join, resolve } from 'node:path';
import { buildNativeSanitized, ROOT } from '../tests/native-build.ts';
import { FUZZ_TARGETS, formatReport, fuzz, kindOf, type FuzzFailure, type FuzzTarget } from '../tests/fuzz/fuzz.ts';
import { sourcesFor } from '../tests/fuzz/sources.ts';
import { writeFileAtomicSync } from '../src/node/write-file.ts';

const args = process.argv.slice(2);
const flag = (name: string) => {
  const i = args.indexOf(name);
  return i >= 0 ? args.splice(i, 2)[1] : undefined;
};
const seconds = Number(flag('--seconds') ?? 60);
const countFlag = flag('--count');
const seed = Number(flag('--seed') ?? 1);
const targetFlag = flag('--target');
const corpus = resolve(flag('--corpus') ?? join(ROOT, '../shared/corpus'));
const replay = flag('--replay');
const docsAt = args.indexOf('--docs');
const docs = docsAt >= 0 && args.splice(docsAt, 1).length > 0;
if (args.length) {
  console.error(
    `fuzz: unknown arguments ${args.join(' ')}\nusage: npm run fuzz -- [--seconds N] [--count N] [--seed S] [--target ${FUZZ_TARGETS.join(',')}] [--corpus DIR] [--replay FILE]`,
  );
  process.exit(2);
}
const replayed: FuzzFailure[] = replay
  ? (JSON.parse(readFileSync(replay, 'utf8')) as { failures: FuzzFailure[] }).failures
  : [];
const targets: FuzzTarget[] = replay
  ? [...new Set(replayed.map((f) => f.target))]
  : targetFlag
    ? targetFlag.split(',').map((t) => t as FuzzTarget)
    : [...FUZZ_TARGETS];
for (const t of targets)
  if (!FUZZ_TARGETS.includes(t)) throw new Error(`fuzz: unknown target ${t}; targets are ${FUZZ_TARGETS.join(', ')}`);

const hasCorpus = existsSync(join(corpus, 'MANIFEST.tsv'));
console.log(`fuzz: seed ${seed}${hasCorpus ? `; corpus ${corpus}` : '; no corpus: own sources only'}`);
const nativeBuild = targets.some((t) => t.startsWith('native'))
  ? buildNativeSanitized(['valo-fuzz-target'])
  : undefined;

const failures: FuzzFailure[] = [];
const lines: string[] = [];
for (const target of targets) {
  const report = await fuzz({
    target,
    sources: await sourcesFor(kindOf(target), hasCorpus ? corpus : null, 24),
    seed,
    ...(countFlag ? { count: Number(countFlag) } : { seconds: seconds / targets.length }),
    ...(nativeBuild ? { nativeBuild } : {}),
    ...(replay ? { only: replayed.filter((f) => f.target === target).map((f) => f.recipe) } : {}),
    ...(process.stdout.isTTY ? { onProgress: (r) => void process.stdout.write(`\r${formatReport(r)}`) } : {}),
  });
  console.log(`${process.stdout.isTTY ? '\r' : ''}${formatReport(report)}`);
  lines.push(formatReport(report));
  for (const f of report.failures)
    console.log(
      `  ${f.verdict}: ${f.recipe.source} seed ${f.recipe.seed} index ${f.recipe.index} (${f.mutation}): ${f.detail}`,
    );
  failures.push(...report.failures);
}
mkdirSync(join(ROOT, 'build/fuzz'), { recursive: true });
const out = join(ROOT, 'build/fuzz/failures.json');
writeFileSync(out, JSON.stringify({ seed, failures }, null, 2));
const verdict = failures.length
  ? `fuzz: ${failures.length} failures, recipes in ${out} (replay: npm run fuzz -- --replay ${out})`
  : 'fuzz: no crash, hang, untyped exception, memory-cap kill, sanitizer report, leak or disagreement';
console.log(verdict);
if (docs) writeFigures([...lines, verdict.replace(ROOT, '.')]);
process.exit(failures.length ? 1 : 0);

/** The run's figures into docs/reliability.md, between its markers, written whole or not at all. */
function writeFigures(report: string[]): void {
  const file = join(ROOT, 'docs/reliability.md');
  const text = readFileSync(file, 'utf8');
  const begin = '<!-- fuzz:begin (npm run fuzz -- --docs writes this) -->';
  const end = '<!-- fuzz:end -->';
  const a = text.indexOf(begin);
  const b = text.indexOf(end);
  if (a < 0 || b < a) throw new Error(`fuzz: ${file} has no fuzz markers`);
  const what = replay
    ? 'A replay'
    : `A run of ${countFlag ? `${countFlag} inputs a target` : `${seconds} s`} over ${targets.length === FUZZ_TARGETS.length ? 'every target' : targets.join(', ')}`;
  const block = [
    begin,
    `${what} (seed ${seed}, ${hasCorpus ? 'with' : 'without'} the corpus; ${cpus().length} cores, ${new Date().toISOString().slice(0, 10)}):`,
    '',
    '```',
    ...report,
    '```',
    end,
  ].join('\n');
  writeFileAtomicSync(file, text.slice(0, a) + block + text.slice(b + end.length));
  console.log(`fuzz: figures written to ${file}`);
}

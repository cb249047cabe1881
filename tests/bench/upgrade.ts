// FBX 6.x load times (issue #22): each valid 6.x corpus file loaded as it is, through the
// preflight's upgrade (src/fbx/upgrade.ts), against the same scene's 7.x rewrite (the
// upgraded tree written as FBX 7.4 in the file's own format, binary or ASCII, which loads
// with no upgrade), by the package's
// built loadInProcess (dist/fbx.js, as users run it) in this Node process, alternating,
// medians of the rounds. The upgrade pass is also timed alone on the parsed tree, from a
// production build of upgrade-entry.ts.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { writeFBXAscii } from './fbx-ascii.ts';

/** The tree functions, as a production build of upgrade-entry.ts exports them. */
export type TreeLib = typeof import('./upgrade-entry.ts');

export interface UpgradeRow {
  path: string;
  format: string;
  bytes: number;
  /** The file as it is, upgrade included. */
  legacyMs: number;
  /** Its 7.x rewrite. */
  rewriteMs: number;
  /** The upgrade pass alone, on the parsed tree. */
  upgradeMs: number;
  /** valo's read of the file's node tree (readFBXTree), as 6.x and as its rewrite: the part of a load that is the file's text or bytes, not the upgrade. */
  readMs: number;
  rewriteReadMs: number;
}

const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)]!;

/** The loader timed: dist/fbx.js's loadInProcess. */
export type Load = (
  files: { name: string; data: Uint8Array }[],
  options: { decodeImages: boolean },
) => Promise<unknown>;

/** The valid 6.x files of MANIFEST.tsv (versions 6000 to 6999). */
export function legacyFiles(corpus: string): { path: string; format: string }[] {
  const lines = readFileSync(join(corpus, 'MANIFEST.tsv'), 'utf8').trim().split('\n').slice(1);
  return lines.flatMap((l) => {
    const c = l.split('\t');
    const v = Number(c[4]);
    return c[5] === 'valid' && v >= 6000 && v < 7000 ? [{ path: c[0]!, format: c[3]! }] : [];
  });
}

export async function measureUpgrade(
  corpus: string,
  rounds: number,
  load: Load,
  { readFBXTree, upgradeTree, writeFBXBinary }: TreeLib,
): Promise<UpgradeRow[]> {
  const loadMs = async (name: string, data: Uint8Array) => {
    const t = performance.now();
    const result = (await load([{ name, data }], { decodeImages: false })) as { files: { triangles: number }[] };
    return { ms: performance.now() - t, triangles: result.files[0]!.triangles };
  };
  const rows: UpgradeRow[] = [];
  for (const { path, format } of legacyFiles(corpus)) {
    const bytes = new Uint8Array(readFileSync(join(corpus, path)));
    const nodes = readFBXTree(bytes).nodes;
    const upgraded = upgradeTree(nodes).nodes;
    const rewrite =
      format === 'ascii' ? new TextEncoder().encode(writeFBXAscii(upgraded)) : writeFBXBinary(upgraded, 7400);
    const name = path.split('/').pop()!;
    const legacy: number[] = [];
    const seven: number[] = [];
    const pass: number[] = [];
    const read: number[] = [];
    const rewriteRead: number[] = [];
    const readMs = (data: Uint8Array) => {
      const t = performance.now();
      readFBXTree(data);
      return performance.now() - t;
    };
    // One warm-up of each, which must make the same scene, then the rounds, alternating.
    const a = await loadMs(name, bytes);
    const b = await loadMs(name, rewrite);
    if (a.triangles !== b.triangles)
      throw new Error(`${path}: ${a.triangles} triangles as 6.x, ${b.triangles} as its 7.x rewrite`);
    for (let r = 0; r < rounds; r++) {
      legacy.push((await loadMs(name, bytes)).ms);
      seven.push((await loadMs(name, rewrite)).ms);
      const t = performance.now();
      upgradeTree(nodes);
      pass.push(performance.now() - t);
      read.push(readMs(bytes));
      rewriteRead.push(readMs(rewrite));
    }
    rows.push({
      path,
      format,
      bytes: bytes.length,
      legacyMs: median(legacy),
      rewriteMs: median(seven),
      upgradeMs: median(pass),
      readMs: median(read),
      rewriteReadMs: median(rewriteRead),
    });
  }
  return rows;
}

const BUCKETS: [string, number][] = [
  ['under 16 KiB', 16 << 10],
  ['16 to 64 KiB', 64 << 10],
  ['64 to 256 KiB', 256 << 10],
  ['256 KiB to 1 MiB', 1 << 20],
  ['1 MiB and over', Infinity],
];

/** By size: medians of each bucket's files, and the largest share the upgrade pass takes. */
export function upgradeTable(rows: UpgradeRow[]): string {
  const out = [
    "| size | format | files | median size | load as 6.x | load of its 7.x rewrite | ratio | upgrade pass | pass / rewrite load (median, largest) | valo's read of the file, as 6.x / as rewrite |",
    '|---|---|---|---|---|---|---|---|---|---|',
  ];
  let low = 0;
  for (const [label, high] of BUCKETS) {
    for (const format of ['binary', 'ascii']) {
      const b = rows.filter((r) => r.bytes >= low && r.bytes < high && r.format === format);
      if (!b.length) continue;
      const share = b.map((r) => r.upgradeMs / r.rewriteMs);
      out.push(
        `| ${label} | ${format} | ${b.length} | ${(median(b.map((r) => r.bytes)) / 1024).toFixed(1)} KiB | ${median(b.map((r) => r.legacyMs)).toFixed(1)} ms | ${median(b.map((r) => r.rewriteMs)).toFixed(1)} ms | ${median(b.map((r) => r.legacyMs / r.rewriteMs)).toFixed(2)} | ${median(b.map((r) => r.upgradeMs)).toFixed(2)} ms | ${(100 * median(share)).toFixed(1)}%, ${(100 * Math.max(...share)).toFixed(1)}% | ${median(b.map((r) => r.readMs)).toFixed(2)} ms / ${median(b.map((r) => r.rewriteReadMs)).toFixed(2)} ms |`,
      );
    }
    low = high;
  }
  const all = rows.map((r) => r.upgradeMs / r.rewriteMs);
  const sum = (f: (r: UpgradeRow) => number) => rows.reduce((n, r) => n + f(r), 0);
  out.push(
    '',
    `${rows.length} files. All of them: ${sum((r) => r.legacyMs).toFixed(0)} ms as 6.x, ${sum((r) => r.rewriteMs).toFixed(0)} ms as 7.x rewrites (ratio ${(sum((r) => r.legacyMs) / sum((r) => r.rewriteMs)).toFixed(2)}); the upgrade pass ${sum((r) => r.upgradeMs).toFixed(0)} ms, ${((100 * sum((r) => r.upgradeMs)) / sum((r) => r.rewriteMs)).toFixed(1)}% of the rewrites' load, at most ${(100 * Math.max(...all)).toFixed(1)}% for one file (${rows[all.indexOf(Math.max(...all))]!.path}); valo's read of the files ${sum((r) => r.readMs).toFixed(0)} ms as 6.x, ${sum((r) => r.rewriteReadMs).toFixed(0)} ms as rewrites.`,
  );
  return out.join('\n');
}

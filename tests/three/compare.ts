// valo against three.js on corpus files: each drawn by three.js (FBXLoader's materials,
// WebGLRenderer) and by valo's `three` mode in one Chromium, with the viewer's two lights,
// the viewer's framing of valo's bounds and no antialiasing, and the foreground compared
// (page.ts). The test samples the corpus (tests/parity/three.test.ts); scripts/three-compare.ts
// runs every file and writes docs/three-comparison.md.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright';
import { createServer, type ViteDevServer } from 'vite';
import { PREBUNDLED, VALO_ALIASES } from '../../aliases.ts';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../chromium.ts';
import { noOutcome, type CompareJob, type CompareOutcome } from './outcome.ts';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const CORPUS = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));
/** A foreground pixel agrees when every channel is within this of three.js's, out of 255. */
export const TOLERANCE = 16;
/** A file agrees when this share of its foreground pixels does. */
export const FILE_AGREES = 0.9;

export interface Row extends CompareOutcome {
  path: string;
  error?: string;
}

/** The corpus files three.js's own FBXLoader reads: valid, and past its version gate. */
export function candidates(): string[] {
  const lines = readFileSync(join(CORPUS, 'MANIFEST.tsv'), 'utf8').trim().split('\n').slice(1);
  return lines
    .map((l) => l.split('\t'))
    .filter((c) => c[5] === 'valid' && c[6] === 'accept' && c[0]!.toLowerCase().endsWith('.fbx'))
    .map((c) => c[0]!)
    .sort();
}

/** Every `step`-th candidate, after one in `step` has been taken from each exporter's files. */
export function sample(paths: string[], count: number): string[] {
  const groups = new Map<string, string[]>();
  for (const p of paths) {
    const name = p.split('/').pop()!;
    const key = `${p.split('/')[0]}:${name.split(/[_\-. ]/)[0]!.toLowerCase()}`;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key)!.push(p);
  }
  // Round-robin over exporters (ufbx's names start with theirs), so each is in the sample.
  const out: string[] = [];
  const lists = [...groups.values()];
  for (let i = 0; out.length < count && lists.some((l) => l.length > i); i++)
    for (const l of lists) if (l.length > i && out.length < count) out.push(l[Math.floor((i * 7919) % l.length)]!);
  return [...new Set(out)].sort();
}

export async function runComparison(
  paths: string[],
  o: { width?: number; height?: number; onRow?: (r: Row, i: number) => void; images?: boolean } = {},
): Promise<Row[]> {
  const server: ViteDevServer = await createServer({
    root: join(ROOT, 'tests/three'),
    configFile: false,
    logLevel: 'silent',
    resolve: { alias: VALO_ALIASES },
    optimizeDeps: {
      include: [...PREBUNDLED, 'three/examples/jsm/loaders/FBXLoader.js', 'three/examples/jsm/loaders/TGALoader.js'],
    },
    server: { port: 0, hmr: false, fs: { allow: [ROOT] } },
    plugins: [
      {
        name: 'corpus-files',
        configureServer(s) {
          s.middlewares.use('/__corpus/', (req, res, next) => {
            const path = join(CORPUS, decodeURIComponent((req.url ?? '').split('?')[0]!));
            if (!path.startsWith(CORPUS) || !existsSync(path)) {
              res.statusCode = 404;
              return res.end();
            }
            res.setHeader('content-type', 'application/octet-stream');
            res.end(readFileSync(path));
          });
        },
      },
    ],
  });
  await server.listen();
  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
  const rows: Row[] = [];
  try {
    let page = await browser.newPage();
    await page.goto(server.resolvedUrls!.local[0]!);
    await page.waitForFunction(() => document.title === 'ready', undefined, { timeout: 120_000 });
    for (const [i, path] of paths.entries()) {
      const job: CompareJob = {
        url: `/__corpus/${path.split('/').map(encodeURIComponent).join('/')}`,
        width: o.width ?? 256,
        height: o.height ?? 192,
        tolerance: TOLERANCE,
        ...(o.images ? { images: true } : {}),
      };
      let row: Row;
      try {
        const out = await Promise.race([
          page.evaluate(
            (j) => (window as unknown as { compare: (j: CompareJob) => Promise<CompareOutcome> }).compare(j),
            job,
          ),
          new Promise<never>((_, reject) => setTimeout(() => reject(new Error('timed out after 60 s')), 60_000)),
        ]);
        row = { path, ...out };
      } catch (e) {
        row = { path, ...noOutcome(), skipped: 'error', error: (e as Error).message.split('\n')[0]! };
        // A page that threw or hung is replaced, so one file cannot spoil the next.
        await page.close().catch(() => undefined);
        page = await browser.newPage();
        await page.goto(server.resolvedUrls!.local[0]!);
        await page.waitForFunction(() => document.title === 'ready', undefined, { timeout: 120_000 });
      }
      rows.push(row);
      o.onRow?.(row, i);
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return rows;
}

export const share = (r: Row) => (r.foreground ? r.within / r.foreground : 0);

/**
 * Where valo says, in its diagnostics, that it draws other geometry or other input than
 * three.js's FBXLoader on purpose: then the two pictures differ by design, and the file
 * says nothing about shading. Each reason names the diagnostic.
 */
export function byDesign(r: Row): string | null {
  const has = (code: string, text?: RegExp) =>
    r.diagnostics.some(
      (d) =>
        (code.endsWith('*') ? d.code.startsWith(code.slice(0, -1)) : d.code === code) &&
        (!text || text.test(d.message)),
    );
  if (r.missingTextures) return 'the corpus lacks its textures: valo draws its checker, three.js its own placeholders';
  if (has('FBX_REPAIR_*'))
    return 'valo repairs the file before FBXLoader reads it (FBX_REPAIR_*); three.js reads it as stored';
  if (has('FBX_SUBDIVISION'))
    return 'valo subdivides the mesh as the file asks (FBX_SUBDIVISION); FBXLoader draws the cage';
  if (has('FBX_NURBS')) return 'valo tessellates NURBS surfaces (FBX_NURBS); FBXLoader draws none';
  if (has('FBX_BLEND_SHAPES', /[1-9]\d*%/))
    return 'valo applies the blend shapes at their stored weights (FBX_BLEND_SHAPES); FBXLoader at 0';
  if (has('FBX_TRANSFORM_FIXED'))
    return 'valo places nodes as the FBX SDK does (FBX_TRANSFORM_FIXED); FBXLoader places them otherwise';
  if (has('FBX_SKIN_POSE', /no cluster weights/))
    return 'vertices no cluster weights stay with the mesh in valo (FBX_SKIN_POSE); three.js binds them to the first bone';
  return null;
}

/** Why a compared file is under FILE_AGREES, for the table: what the figures show. */
export function why(r: Row): string {
  if (r.foreground && r.coverageOnly / r.foreground > 0.05)
    return `the two cover different pixels (${((100 * r.coverageOnly) / r.foreground).toFixed(1)}% of the foreground)`;
  return `the shading differs (mean ${r.meanDiff.toFixed(1)}/255 a channel)`;
}

export interface Summary {
  files: number;
  /** Drawn by both, with some foreground, and not different by design. */
  compared: Row[];
  agreeing: Row[];
  designed: { row: Row; reason: string }[];
  skipped: Map<string, Row[]>;
}

export function summarize(rows: Row[]): Summary {
  const s: Summary = { files: rows.length, compared: [], agreeing: [], designed: [], skipped: new Map() };
  for (const r of rows) {
    const reason = r.skipped ?? (r.foreground ? null : 'neither draws a pixel in the frame');
    if (reason) {
      const key = reason.startsWith('three.js:')
        ? "three.js's FBXLoader throws"
        : reason.startsWith('valo:')
          ? 'valo refuses it'
          : reason;
      s.skipped.set(key, [...(s.skipped.get(key) ?? []), r]);
      continue;
    }
    const d = byDesign(r);
    if (d) s.designed.push({ row: r, reason: d });
    else {
      s.compared.push(r);
      if (share(r) >= FILE_AGREES) s.agreeing.push(r);
    }
  }
  return s;
}

const pct = (x: number) => `${(100 * x).toFixed(1)}%`;

/** The Markdown for docs/three-comparison.md. */
export function markdown(s: Summary, o: { width: number; height: number }): string {
  const out: string[] = [];
  out.push(
    `${s.files} corpus files that three.js's FBXLoader reads (valid, FBX 7.x), at ${o.width}×${o.height}. ` +
      `Of the ${s.compared.length} compared, **${s.agreeing.length} (${pct(s.agreeing.length / Math.max(1, s.compared.length))}) have ${pct(FILE_AGREES)} or more of their foreground within ${TOLERANCE}/255** in every channel.`,
    '',
    '| | files |',
    '|---|---|',
    `| compared | ${s.compared.length} |`,
    `| of those at ${pct(FILE_AGREES)} or more | ${s.agreeing.length} |`,
    `| different by design (below) | ${s.designed.length} |`,
    ...[...s.skipped].map(([k, v]) => `| not compared: ${k} | ${v.length} |`),
    '',
    `### Compared files under ${pct(FILE_AGREES)}`,
    '',
  );
  const under = s.compared.filter((r) => share(r) < FILE_AGREES);
  if (!under.length) out.push('None.');
  else {
    out.push('| file | within | coverage differs | mean difference | why |', '|---|---|---|---|---|');
    for (const r of under)
      out.push(
        `| ${r.path} | ${pct(share(r))} | ${r.coverageOnly} px | ${r.meanDiff.toFixed(1)} | ${NOTES[r.path] ?? why(r)} |`,
      );
  }
  out.push(
    '',
    '### Different by design',
    '',
    'valo says so in a diagnostic of the file; the share is given for what it is.',
    '',
  );
  out.push('| file | within | why |', '|---|---|---|');
  for (const { row, reason } of s.designed) out.push(`| ${row.path} | ${pct(share(row))} | ${reason} |`);
  out.push('', '### Every compared file', '', '| file | foreground | within |', '|---|---|---|');
  for (const r of s.compared) out.push(`| ${r.path} | ${r.foreground} | ${pct(share(r))} |`);
  return out.join('\n');
}

/** What was found on looking at a compared file under the bound, by path. */
export const NOTES: Record<string, string> = {};

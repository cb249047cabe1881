// Every corpus file three.js's FBXLoader reads, drawn by three.js and by valo's `three` mode
// (tests/three/compare.ts); writes the table to docs/three-comparison.md.
//   npm run compare:three [-- --out docs/three-comparison.md]
import { renameSync, writeFileSync, readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { CORPUS, ROOT, candidates, markdown, runComparison, share, summarize } from '../tests/three/compare.ts';

const args = process.argv.slice(2);
const out = args.includes('--out') ? args[args.indexOf('--out') + 1]! : join(ROOT, 'docs/three-comparison.md');
if (!existsSync(CORPUS)) {
  console.log(`compare:three: ${CORPUS} is absent; nothing to compare.`);
  process.exit(0);
}
const size = { width: 256, height: 192 };
const files = candidates();
const t0 = Date.now();
const rows = await runComparison(files, {
  ...size,
  onRow: (r, i) => {
    if (i % 50 === 0) console.log(`${i}/${files.length} ${r.path} ${r.skipped ?? `${(100 * share(r)).toFixed(1)}%`}`);
  },
});
const s = summarize(rows);
const table = markdown(s, size);
console.log(table.split('\n').slice(0, 12).join('\n'));
// The generated part sits between markers; the prose around it is the page's own.
const START = '<!-- three-comparison:start -->';
const END = '<!-- three-comparison:end -->';
const page = existsSync(out) ? readFileSync(out, 'utf8') : `${START}\n${END}\n`;
const [head, rest] = page.split(START);
const tail = rest?.split(END)[1] ?? '\n';
const stamp = `_Written by \`npm run compare:three\` in ${((Date.now() - t0) / 1000).toFixed(0)} s._`;
const tmp = `${out}.tmp`;
writeFileSync(tmp, `${head}${START}\n${stamp}\n\n${table}\n${END}${tail}`);
renameSync(tmp, out);
console.log(`wrote ${out}`);

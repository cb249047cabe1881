import { expect, test } from 'vitest';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Object3D } from 'three';
import { runFBXLoader } from '../../src/fbx/fbxloader';
import { inflateArrays } from '../../src/fbx/inflate';
import { preflight } from '../../src/fbx/preflight';

const corpus = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));

/** What FBXLoader made: every object's name and matrix, geometry, groups, materials and clips. */
function digest(group: Object3D & { animations?: { name: string; duration: number; tracks: { name: string; times: ArrayLike<number>; values: ArrayLike<number> }[] }[] }): string {
  const h = createHash('sha1');
  group.traverse((o) => {
    h.update(`${o.type}|${o.name}|${o.matrix.elements.join(',')}`);
    const g = (o as { geometry?: { attributes: Record<string, { array: ArrayBufferView }>; groups: unknown } }).geometry;
    if (g) {
      for (const [k, a] of Object.entries(g.attributes)) h.update(k).update(new Uint8Array(a.array.buffer, a.array.byteOffset, a.array.byteLength));
      h.update(JSON.stringify(g.groups));
    }
    const m = (o as { material?: unknown }).material;
    if (m) {
      // Embedded images become blob: URLs, new on every parse.
      const list = ([] as { type: string; name: string; map?: { userData: { valoUrl?: string } } }[]).concat(m as never);
      h.update(JSON.stringify(list.map((x) => [x.type, x.name, String(x.map?.userData.valoUrl).replace(/^blob:.*/, 'blob')])));
    }
  });
  for (const c of group.animations ?? []) h.update(JSON.stringify([c.name, c.duration, c.tracks.map((t) => [t.name, Array.from(t.times), Array.from(t.values)])]));
  return h.digest('hex');
}

function parse(bytes: ArrayBuffer): string {
  try {
    return digest(runFBXLoader(bytes).group);
  } catch (e) {
    return `error: ${(e as Error).message}`;
  }
}

// Every corpus file the preflight accepts: FBXLoader must make exactly the same of the
// rewrite with its arrays inflated as of the file itself (or fail in the same way).
test.skipIf(!existsSync(corpus))('FBXLoader reads every corpus file the same with its arrays inflated beforehand', async () => {
  const files = readFileSync(`${corpus}/MANIFEST.tsv`, 'utf8').split('\n').slice(1).map((l) => l.split('\t')[0]!).filter(Boolean);
  let rewritten = 0;
  const differ: string[] = [];
  for (const file of files) {
    let pre;
    try {
      pre = preflight(readFileSync(`${corpus}/${file}`), file);
    } catch {
      continue; // refused with a message of its own: never reaches FBXLoader
    }
    const inflated = await inflateArrays(pre.bytes);
    if (!inflated) continue;
    rewritten++;
    if (parse(inflated.bytes) !== parse(pre.bytes)) differ.push(file);
  }
  console.log(`inflate: ${rewritten} corpus files rewritten, ${differ.length} read differently`);
  expect(differ).toEqual([]);
  expect(rewritten).toBeGreaterThan(400);
}, 10 * 60_000);

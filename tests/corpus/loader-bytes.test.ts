import { expect, test } from 'vitest';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Object3D } from 'three';
import { runFBXLoader } from '../../src/fbx/fbxloader';
import { loaderBytes, unreadByFBXLoader } from '../../src/fbx/loader-bytes';
import { checkArrays, preflight } from '../../src/fbx/preflight';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';
import { loaderTree } from '../../src/fbx/loader-tree';
import { BinaryParser, type FBXTree } from '../../src/fbx/third_party/FBXLoader.js';
import { isDeepStrictEqual } from 'node:util';

const corpus = fileURLToPath(new URL('../../../shared/corpus', import.meta.url));

/** What FBXLoader made that valo reads: every object's name and matrix, geometry, groups and materials (not its clips). */
function digest(group: Object3D): string {
  const h = createHash('sha1');
  group.traverse((o) => {
    h.update(`${o.type}|${o.name}|${o.matrix.elements.join(',')}`);
    const g = (
      o as {
        geometry?: {
          attributes: Record<string, { array: ArrayBufferView }>;
          morphAttributes: Record<string, { name: string; array: ArrayBufferView }[]>;
          groups: unknown;
        };
      }
    ).geometry;
    if (g) {
      for (const [k, a] of Object.entries(g.attributes))
        h.update(k).update(new Uint8Array(a.array.buffer, a.array.byteOffset, a.array.byteLength));
      for (const [k, list] of Object.entries(g.morphAttributes))
        for (const a of list)
          h.update(`${k}:${a.name}`).update(new Uint8Array(a.array.buffer, a.array.byteOffset, a.array.byteLength));
      h.update(JSON.stringify(g.groups));
    }
    const m = (o as { material?: unknown }).material;
    if (m) {
      // Embedded images become blob: URLs, new on every parse.
      type Colour = { getHex(): number } | undefined;
      const list = (
        [] as {
          type: string;
          name: string;
          color?: Colour;
          specular?: Colour;
          emissive?: Colour;
          shininess?: number;
          opacity?: number;
          map?: { userData: { valoUrl?: string } };
        }[]
      ).concat(m as never);
      h.update(
        JSON.stringify(
          list.map((x) => [
            x.type,
            x.name,
            x.color?.getHex(),
            x.specular?.getHex(),
            x.emissive?.getHex(),
            x.shininess,
            x.opacity,
            String(x.map?.userData.valoUrl).replace(/^blob:.*/, 'blob'),
          ]),
        ),
      );
    }
  });
  return h.digest('hex');
}

function parse(input: ArrayBuffer | FBXTree): string {
  try {
    return digest(runFBXLoader(input).group);
  } catch (e) {
    return `error: ${(e as Error).message}`;
  }
}

// Every corpus file the preflight accepts: FBXLoader must make exactly the same of the
// prepared file (arrays inflated, unread records left out) as of the file itself, and of
// the tree valo hands it for a file the preflight rewrote as of the whole rewritten tree. A
// file it could not read may read now, or fail elsewhere: its damage can have been in a
// record it no longer parses. Either way valo goes on to hand it its tree (src/fbx/parse.ts).
test.skipIf(!existsSync(corpus))(
  'FBXLoader reads every corpus file the same from the bytes valo prepares for it',
  async () => {
    const files = readFileSync(`${corpus}/MANIFEST.tsv`, 'utf8')
      .split('\n')
      .slice(1)
      .map((l) => l.split('\t'))
      .filter((c) => c[0]);
    const valid = new Set(files.filter((c) => c[5] === 'valid').map((c) => c[0]!));
    let rewritten = 0;
    let checked = 0;
    let mended = 0;
    const differ: string[] = [];
    const refused: string[] = [];
    for (const [file] of files as [string][]) {
      let pre;
      try {
        pre = preflight(readFileSync(`${corpus}/${file}`), file);
      } catch {
        continue; // refused with a message of its own: never reaches FBXLoader
      }
      if (pre.rewrite) {
        // Files the preflight rewrites (upgraded, repaired, ASCII, big-endian) go to FBXLoader
        // as valo's tree: it must be the very tree FBXLoader's binary parser reads from that
        // tree written out, and, without the unread records, read as the whole tree reads.
        try {
          checkArrays(pre, file);
        } catch {
          continue; // a damaged array: FBX_DAMAGED before FBXLoader reads anything
        }
        checked++;
        const handed = loaderTree(pre.tree.nodes);
        const written = writeFBXBinary(pre.tree.nodes, 7400, { compress: false, leaveOut: unreadByFBXLoader });
        if (!isDeepStrictEqual(handed, new BinaryParser().parse(written.buffer))) differ.push(`${file} (tree)`);
        const whole = writeFBXBinary(pre.tree.nodes, 7400, { compress: false });
        const a = parse(whole.buffer);
        if (!a.startsWith('error') && a !== parse(handed)) differ.push(`${file} (preflight rewrite)`);
        continue;
      }
      let prepared: Awaited<ReturnType<typeof loaderBytes>>;
      try {
        prepared = await loaderBytes(pre.bytes);
      } catch {
        // An array that does not inflate to its stated size: damage, refused before FBXLoader.
        refused.push(file);
        continue;
      }
      if (!prepared) continue;
      rewritten++;
      const before = parse(pre.bytes);
      const after = parse(prepared.bytes);
      if (before.startsWith('error')) mended += after.startsWith('error') ? 0 : 1;
      else if (after !== before) differ.push(file);
    }
    console.log(
      `loader bytes: ${rewritten} corpus files rewritten, ${checked} preflight rewrites checked, ${differ.length} read differently, ${mended} read where FBXLoader failed before, ${refused.length} refused as damaged`,
    );
    expect(differ).toEqual([]);
    // Only damaged files have arrays that do not inflate to their stated sizes.
    expect(refused.filter((f) => valid.has(f))).toEqual([]);
    expect(rewritten).toBeGreaterThan(350);
    expect(checked).toBeGreaterThan(300);
  },
  10 * 60_000,
);

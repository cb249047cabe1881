import { describe, expect, test } from 'vitest';
import { boxMesh, buildFBX, type BuildScene } from '../../src/fbx/fbx-build';
import { readFBXTree, type FBXNode } from '../../src/fbx/fbx-tree';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';
import { runFBXLoader } from '../../src/fbx/fbxloader';
import { platformInflater, sizedInflate, streamInflate } from '../../src/fbx/inflate';
import { loaderBytes } from '../../src/fbx/loader-bytes';
import { FBXFormatError } from '../../src/fbx/fbx-tree';
import { loadFBX } from '../../src/fbx/index';
import { unzlibSync, zlibSync } from 'fflate';

function scene(): BuildScene {
  return {
    materials: [
      { name: 'red', diffuse: [0.8, 0.1, 0.1] },
      { name: 'blue', diffuse: [0.1, 0.1, 0.8] },
    ],
    nodes: [
      { name: 'Box', mesh: { ...boxMesh(2, 2, 2), materialIndices: [0, 0, 0, 1, 1, 1] }, materials: ['red', 'blue'] },
      { name: 'Other', translation: [3, 0, 0], mesh: boxMesh(1, 2, 3), materials: ['blue'] },
    ],
  };
}

/** Every node's name, props (arrays as plain lists) and children: what a reader makes of a file. */
function values(nodes: readonly FBXNode[]): unknown {
  return nodes.map((n) => ({
    name: n.name,
    props: n.props.map((p) => (ArrayBuffer.isView(p) ? Array.from(p as ArrayLike<number | bigint>, String) : p)),
    children: values(n.children),
  }));
}

/** Whether every array in the file is stored plain: our reader defers only compressed ones, behind a getter. */
function allPlain(bytes: ArrayBuffer): boolean {
  // By index, never by value: reading a deferred array would settle it into a plain one.
  const plain = (props: FBXNode['props']) => {
    for (let i = 0; i < props.length; i++) if (Object.getOwnPropertyDescriptor(props, i)?.get) return false;
    return true;
  };
  const walk = (nodes: readonly FBXNode[]): boolean => nodes.every((n) => plain(n.props) && walk(n.children));
  return walk(readFBXTree(bytes).nodes);
}

/** FBXLoader's meshes: names, positions, normals, UVs and groups. */
function loaderView(bytes: ArrayBuffer): unknown {
  const out: unknown[] = [];
  runFBXLoader(bytes).group.traverse((o) => {
    const g = (o as { geometry?: { attributes: Record<string, { array: ArrayLike<number> }>; groups: unknown } })
      .geometry;
    out.push([
      o.name,
      o.matrix.elements,
      g ? Object.entries(g.attributes).map(([k, a]) => [k, Array.from(a.array)]) : null,
      g?.groups ?? null,
    ]);
  });
  return out;
}

describe('the file FBXLoader reads', () => {
  for (const version of [7400, 7500]) {
    test(`a ${version} file comes out with every array plain and the same values, for our reader and FBXLoader`, async () => {
      const bytes = writeFBXBinary(readFBXTree(buildFBX(scene())).nodes, version);
      const input = bytes.slice().buffer;
      const before = readFBXTree(input);
      expect(before.version).toBe(version);
      const out = await loaderBytes(input);
      expect(out).not.toBeNull();
      expect(out!.arrays.size).toBeGreaterThan(4);
      expect(out!.bytes.byteLength).toBeGreaterThan(input.byteLength);
      expect(allPlain(out!.bytes)).toBe(true);
      expect(values(readFBXTree(out!.bytes).nodes)).toEqual(values(before.nodes));
      expect(loaderView(out!.bytes)).toEqual(loaderView(input));
      // FBXLoader stops 176 bytes before the end: the footer is exactly that long.
      const u8 = new Uint8Array(out!.bytes);
      const nullRecord = version >= 7500 ? 25 : 13;
      expect(u8.subarray(u8.length - 176 - nullRecord, u8.length - 176).every((b) => b === 0)).toBe(true);
    });
  }

  test('each array is handed on, inflated, by the offset of its data in the input, for the preflight tree to take', async () => {
    const input = buildFBX(scene()).slice().buffer;
    const out = (await loaderBytes(input))!;
    const dv = new DataView(input);
    const u8 = new Uint8Array(input);
    for (const [at, raw] of out.arrays) {
      expect(dv.getUint32(at - 8, true)).toBe(1); // encoding: compressed
      const compressed = dv.getUint32(at - 4, true);
      expect(Array.from(raw)).toEqual(Array.from(unzlibSync(u8.subarray(at, at + compressed))));
      // A view of the prepared file, right where FBXLoader reads that array.
      expect(raw.buffer).toBe(out.bytes);
    }
    // The tree takes them in place of inflating its own: a marked copy shows which it read.
    const doc = readFBXTree(input);
    const vertices = doc.nodes
      .find((x) => x.name === 'Objects')!
      .children.find((x) => x.name === 'Geometry')!
      .children.find((x) => x.name === 'Vertices')!;
    const at = [...out.arrays.keys()].find((k) => out.arrays.get(k)!.length === 24 * 8)!;
    const marked = new Float64Array(24).fill(42);
    doc.inflated.set(at, new Uint8Array(marked.buffer));
    expect(Array.from(vertices.props[0] as Float64Array).every((x) => x === 42)).toBe(true);
    expect(doc.inflated.size).toBe(0);
  });

  test('a damaged or mis-sized array is refused as damage, never handed to FBXLoader raw', async () => {
    const input = buildFBX(scene());
    const doc = readFBXTree(input);
    // The first compressed array: corrupt its deflate data, then (separately) its stated count.
    const at = [...(await loaderBytes(input.slice().buffer))!.arrays.keys()][0]!;
    const damaged = input.slice();
    for (let i = at + 2; i < at + 12; i++) damaged[i] = 0xff;
    await expect(loaderBytes(damaged.buffer)).rejects.toThrow(
      /compressed array at byte \d+ does not inflate to its stated/,
    );
    const misSized = input.slice();
    new DataView(misSized.buffer).setUint32(
      at - 12,
      new DataView(input.buffer, input.byteOffset).getUint32(at - 12, true) + 1,
      true,
    );
    await expect(loaderBytes(misSized.buffer)).rejects.toThrow(/does not inflate to its stated/);
    expect(doc.nodes.length).toBeGreaterThan(0);
  });

  test('the writer stores arrays plain when told to, for rewrites only FBXLoader reads', () => {
    const nodes = readFBXTree(buildFBX(scene())).nodes;
    const packed = writeFBXBinary(nodes, 7400);
    const plain = writeFBXBinary(nodes, 7400, { compress: false });
    expect(allPlain(packed.slice().buffer)).toBe(false);
    expect(allPlain(plain.slice().buffer)).toBe(true);
    expect(values(readFBXTree(plain).nodes)).toEqual(values(nodes));
  });

  test('files it does not apply to are left alone: ASCII, truncated, no compressed arrays', async () => {
    expect(
      await loaderBytes(new TextEncoder().encode('; FBX 7.4.0 project file\nFBXHeaderExtension: {\n}\n').buffer),
    ).toBeNull();
    const bytes = buildFBX(scene());
    expect(await loaderBytes(bytes.slice(0, bytes.length >> 1).buffer)).toBeNull();
    const tiny = writeFBXBinary(
      [{ name: 'GlobalSettings', props: [], children: [{ name: 'Version', props: [1000], children: [] }] }],
      7400,
    );
    expect(await loaderBytes(tiny.slice().buffer)).toBeNull();
  });

  test('all three inflaters fill their target exactly, within it, and refuse a stream of any other size', async () => {
    const raw = new Uint8Array(20000).map((_, i) => (i * 7) & 0xff);
    const packed = zlibSync(raw);
    for (const inflate of [platformInflater(), sizedInflate, streamInflate]) {
      // A view into a larger buffer, as the prepared file gives: the bytes around it stay as they were.
      const file = new Uint8Array(raw.length + 8).fill(0xee);
      await inflate(packed, file.subarray(4, 4 + raw.length));
      expect(Array.from(file.subarray(4, 4 + raw.length))).toEqual(Array.from(raw));
      expect([...file.subarray(0, 4), ...file.subarray(4 + raw.length)].every((b) => b === 0xee)).toBe(true);
      await expect(async () => inflate(packed, new Uint8Array(raw.length + 1))).rejects.toThrow(/inflates to/);
    }
    // A stream that goes on past the stated size (a deflate bomb, in small) is refused by all three.
    for (const inflate of [platformInflater(), sizedInflate, streamInflate])
      await expect(async () => inflate(packed, new Uint8Array(raw.length - 1))).rejects.toThrow(/more than/);
  });

  test('animation curves are left out for FBXLoader, and valo still poses from them', async () => {
    const TICKS = 46186158000;
    const n = (name: string, props: FBXNode['props'] = [], children: FBXNode[] = []): FBXNode => ({
      name,
      props,
      children,
    });
    const p = (name: string, ...values: (number | string)[]) => n('P', [name, 'Number', '', 'A', ...values]);
    const doc = readFBXTree(buildFBX(scene()));
    const objects = doc.nodes.find((x) => x.name === 'Objects')!;
    const box = objects.children.find((x) => x.name === 'Model' && String(x.props[1]).startsWith('Box'))!;
    objects.children.push(
      n(
        'AnimationStack',
        [10n, 'Take\u0000\u0001AnimStack', ''],
        [n('Properties70', [], [p('LocalStart', 0), p('LocalStop', 0)])],
      ),
      n('AnimationLayer', [11n, 'Layer\u0000\u0001AnimLayer', '']),
      n(
        'AnimationCurveNode',
        [12n, 'T\u0000\u0001AnimCurveNode', ''],
        [n('Properties70', [], [p('d|X', 0), p('d|Y', 0), p('d|Z', 0)])],
      ),
      n(
        'AnimationCurve',
        [13n, '\u0000\u0001AnimCurve', ''],
        [
          n('Default', [0]),
          n('KeyVer', [4008]),
          n('KeyTime', [BigInt64Array.from([0n, BigInt(2 * TICKS)])]),
          n('KeyValueFloat', [Float32Array.from([0, 8])]),
          n('KeyAttrFlags', [Int32Array.from([0x104])]),
          n('KeyAttrDataFloat', [Float32Array.from([0, 0, 0, 0])]),
          n('KeyAttrRefCount', [Int32Array.from([2])]),
        ],
      ),
    );
    const connections = doc.nodes.find((x) => x.name === 'Connections')!;
    connections.children.push(
      n('C', ['OO', 11n, 10n]),
      n('C', ['OO', 12n, 11n]),
      n('C', ['OP', 12n, box.props[0]!, 'Lcl Translation']),
      n('C', ['OP', 13n, 12n, 'd|X']),
    );
    const input = writeFBXBinary(doc.nodes, 7400);
    const out = (await loaderBytes(input.slice().buffer))!;
    const kept = readFBXTree(out.bytes)
      .nodes.find((x) => x.name === 'Objects')!
      .children.map((x) => x.name);
    expect(kept).not.toContain('AnimationCurve');
    expect(kept.filter((x) => x.startsWith('Animation'))).toEqual([
      'AnimationStack',
      'AnimationLayer',
      'AnimationCurveNode',
    ]);
    expect((runFBXLoader(input.slice().buffer).group as { animations: unknown[] }).animations.length).toBe(1);
    expect((runFBXLoader(out.bytes).group as { animations: unknown[] }).animations.length).toBe(0);
    expect(loaderView(out.bytes)).toEqual(loaderView(input.slice().buffer));
    const r = await loadFBX([{ name: 'animated.fbx', data: input }], { decodeImages: false, animation: { time: 1 } });
    let x: number | undefined;
    r.scene.traverse((node) => void (node.name === 'Box' && (x = node.matrix?.[12])));
    expect(x).toBeCloseTo(4, 4);
  });

  for (const version of [7400, 7500]) {
    test(`geometry records FBXLoader never reads are left out of a ${version} file; the rest reads the same`, async () => {
      const doc = readFBXTree(buildFBX(scene()));
      const geometry = doc.nodes.find((x) => x.name === 'Objects')!.children.find((x) => x.name === 'Geometry')!;
      const normals = geometry.children.find((x) => x.name === 'LayerElementNormal')!;
      normals.children.splice(1, 0, { name: 'NormalsW', props: [new Float64Array(36).fill(1)], children: [] });
      // Between kept records, so what follows each one moves.
      geometry.children.splice(1, 0, {
        name: 'Edges',
        props: [Int32Array.from({ length: 18 }, (_, i) => i)],
        children: [],
      });
      geometry.children.push({
        name: 'LayerElementTangent',
        props: [0],
        children: [{ name: 'Tangents', props: [new Float64Array(108)], children: [] }],
      });
      const input = writeFBXBinary(doc.nodes, version).slice().buffer;
      const out = (await loaderBytes(input))!;
      const after = readFBXTree(out.bytes)
        .nodes.find((x) => x.name === 'Objects')!
        .children.find((x) => x.name === 'Geometry')!;
      const kept = geometry.children.filter((x) => x.name !== 'Edges' && x.name !== 'LayerElementTangent');
      expect(after.children.map((x) => x.name)).toEqual(kept.map((x) => x.name));
      expect(after.children.find((x) => x.name === 'LayerElementNormal')!.children.map((x) => x.name)).not.toContain(
        'NormalsW',
      );
      expect(values(after.children.filter((x) => x.name !== 'LayerElementNormal'))).toEqual(
        values(kept.filter((x) => x.name !== 'LayerElementNormal')),
      );
      expect(loaderView(out.bytes)).toEqual(loaderView(input));
    });
  }

  test('damaged files never make it crash or hang: it prepares them, leaves them be, or refuses their damaged arrays', async () => {
    const good = buildFBX(scene());
    let seed = 7;
    const rnd = (n: number) => (seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) % n;
    let prepared = 0;
    for (let k = 0; k < 400; k++) {
      const bad = good.slice();
      // A few bytes changed, or the file cut short.
      if (k % 5 === 0) bad.fill(0, good.length - 1 - rnd(good.length - 30));
      else for (let j = 0, n = 1 + rnd(4); j < n; j++) bad[27 + rnd(bad.length - 27)] = rnd(256);
      let out: Awaited<ReturnType<typeof loaderBytes>>;
      try {
        out = await loaderBytes(bad.buffer);
      } catch (e) {
        // An array that does not inflate to its stated size: damage, named as such.
        expect(e).toBeInstanceOf(FBXFormatError);
        continue;
      }
      if (!out) continue;
      prepared++;
      // What it made is a file our own reader reads end to end, as FBXLoader will.
      expect(() => readFBXTree(out.bytes)).not.toThrow();
    }
    expect(prepared).toBeGreaterThan(50);
  });

  test('a load through the rewrite gives the scene it gave before', async () => {
    const bytes = buildFBX(scene());
    const r = await loadFBX([{ name: 'boxes.fbx', data: bytes }], { decodeImages: false });
    const meshes: string[] = [];
    r.scene.traverse(
      (n) => void (n.mesh && meshes.push(`${n.name} ${n.mesh.geometry.vertexCount} ${n.mesh.geometry.triangleCount}`)),
    );
    expect(meshes).toEqual(['Box 24 12', 'Other 24 12']);
  });
});

// The tree handed to FBXLoader for a file the preflight rewrote (src/fbx/loader-tree.ts) must be
// the one FBXLoader's own binary parser reads from that tree written out as binary FBX 7.4.
// tests/corpus/loader-bytes.test.ts holds every such corpus file to the same.
import { readFileSync } from 'node:fs';
import { isDeepStrictEqual } from 'node:util';
import { describe, expect, test } from 'vitest';
import { readFBXTree, type FBXNode } from '../../src/fbx/fbx-tree';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';
import { unreadByFBXLoader } from '../../src/fbx/loader-bytes';
import { loaderTree } from '../../src/fbx/loader-tree';
import { runFBXLoader } from '../../src/fbx/fbxloader';
import { loadFBX } from '../../src/fbx/index';
import { BinaryParser } from '../../src/fbx/third_party/FBXLoader.js';

const node = (name: string, props: FBXNode['props'], children: FBXNode[] = [], types?: string): FBXNode => ({
  name,
  props,
  children,
  ...(types ? { types } : {}),
});

type LeaveOut = (ancestors: readonly string[], name: string) => boolean;

/** What BinaryParser reads from the tree written with the records FBXLoader never reads left out. */
function fromBytes(nodes: FBXNode[], leaveOut: boolean | LeaveOut = true) {
  const skip = leaveOut === true ? unreadByFBXLoader : leaveOut === false ? undefined : leaveOut;
  const bytes = writeFBXBinary(nodes, 7400, { compress: false, ...(skip ? { leaveOut: skip } : {}) });
  return new BinaryParser().parse(bytes.buffer);
}

describe('loaderTree', () => {
  test('every property type reads back as the written file reads', () => {
    const nodes = [
      node('FBXHeaderExtension', [], [node('FBXVersion', [7400]), node('Creator', ['valo \u00e9t\u00e9 \u{1f600}'])]),
      node(
        'Objects',
        [],
        [
          node(
            'Model',
            [123456789012345n, 'Cube\u0000\u0001Model', 'Mesh'],
            [
              node('Version', [232]),
              node(
                'Properties70',
                [],
                [
                  node('P', ['Lcl Translation', 'Lcl Translation', '', 'A', 1.5, -2, 3]),
                  node('P', ['Visibility', 'Visibility', '', 'A', 1]),
                  node('P', ['Color', 'ColorRGB', 'Color', '', 0.1, 0.2, 0.3], [], 'SSSSFFF'),
                  node('P', ['Show', 'bool', '', '', true]),
                ],
              ),
              node('Small', [70000, -40000, 3.7], [], 'YYY'),
              node('Wide', [-1n, 2n ** 63n - 1n, 2n ** 64n + 5n, 7]),
              node('Ints', [2 ** 31 + 5, -1.9], [], 'II'),
              node('Floats', [1 / 3, Number.NaN], [], 'FD'),
              node('Flag', [0], [], 'C'),
              node('Raw', [Uint8Array.of(1, 2, 3)]),
              node('NotRaw', [5], [], 'R'),
            ],
          ),
          node(
            'Geometry',
            [2n, 'Geo\u0000\u0001Geometry', 'Mesh'],
            [
              node('Vertices', [Float64Array.of(0, 1, -0, 2.5)]),
              node('PolygonVertexIndex', [Int32Array.of(0, 1, -3)]),
              node('AsFloats', [[1.1, 2.2]], [], 'f'),
              node('AsInts', [[1.9, -(2 ** 31) - 1]], [], 'i'),
              node('AsLongs', [BigInt64Array.of(-5n, 2n ** 60n)]),
              node('LongsFromNumbers', [[3, -4.5]], [], 'l'),
              node('Bools', [Uint8Array.of(0, 1, 2, 3, 255)], [], 'b'),
              node('BoolsFromNumbers', [[0, 1, 2, -1]], [], 'c'),
              node('Edges', [Int32Array.of(1, 2, 3)]),
              node(
                'LayerElementNormal',
                [0],
                [node('Normals', [Float64Array.of(0, 0, 1)]), node('NormalsW', [[1]], [], 'd')],
              ),
              node('LayerElementTangent', [0], [node('Tangents', [Float64Array.of(1, 0, 0)])]),
            ],
          ),
          node(
            'Pose',
            [3n, 'Bind\u0000\u0001Pose', 'BindPose'],
            [node('PoseNode', [], [node('Node', [123456789012345n])]), node('PoseNode', [], [node('Node', [2n])])],
          ),
          node('AnimationCurve', [4n, '', ''], [node('KeyTime', [BigInt64Array.of(0n, 46186158000n)])]),
          node('Model', [123456789012345n, 'Duplicate\u0000\u0001Model', 'Null']),
          node('', [9]),
        ],
      ),
      node(
        'Connections',
        [],
        [
          node('C', ['OO', 123456789012345n, 0n]),
          node('C', ['OO', 2n, 123456789012345n]),
          node('C', ['OP', 5n, 2n, 'DiffuseColor']),
        ],
      ),
      node('Empty', []),
      node('Childless', [1], [node('Gone', [2])]),
    ];
    for (const leaveOut of [true, false]) {
      const handed = loaderTree(nodes, leaveOut ? undefined : null);
      expect(isDeepStrictEqual(handed, fromBytes(nodes, leaveOut))).toBe(true);
    }
    // Spot checks of what those equal trees hold.
    const tree = loaderTree(nodes) as unknown as Record<string, Record<string, unknown>>;
    const model = (tree.Objects!.Model as Record<string, Record<string, unknown>>)['123456789012345']!;
    expect(model.attrName).toBe('Cube');
    expect(model.Lcl_Translation).toEqual({ type: 'Lcl_Translation', type2: '', flag: 'A', value: [1.5, -2, 3] });
    // A record whose first value is a number is kept under it, as an object's id would be.
    expect((model.Small as Record<string, { propertyList: unknown[] }>)['4464']!.propertyList).toEqual([
      4464, 25536, 3,
    ]);
    const geometry = (tree.Objects!.Geometry as Record<string, Record<string, unknown>>)['2']!;
    expect((geometry.Vertices as { a: unknown[] }).a).toEqual([0, 1, -0, 2.5]);
    expect(geometry.Edges).toBeUndefined();
    expect(tree.Objects!.AnimationCurve).toBeUndefined();
    expect(tree.Connections!.connections).toEqual([
      [123456789012345, 0],
      [2, 123456789012345],
      [5, 2, 'DiffuseColor'],
    ]);
  });

  test('odd names and strings, and records left out at the top level', () => {
    const nodes = [
      node('Caf\u00e9', ['lone \ud800 surrogate', 'NUL\u0000after', '\u00fcber \u4e2d']),
      node('N'.repeat(300), [1]),
      node('Takes', [], [node('Take', ['Take 001'])]),
      node('Objects', [], [node('Model', [1n, 'M\u0000\u0001Model', 'Null'])]),
    ];
    expect(isDeepStrictEqual(loaderTree(nodes), fromBytes(nodes))).toBe(true);
    const noTakes: LeaveOut = (ancestors, name) => ancestors.length === 0 && name === 'Takes';
    const handed = loaderTree(nodes, noTakes);
    expect(isDeepStrictEqual(handed, fromBytes(nodes, noTakes))).toBe(true);
    expect((handed as Record<string, unknown>).Takes).toBeUndefined();
    const odd = (loaderTree(nodes) as unknown as Record<string, { propertyList: unknown[] }>)['Caf\ufffd']!;
    expect(odd.propertyList).toEqual(['lone \ufffd surrogate', 'NUL', '\u00fcber \u4e2d']);
  });

  test('a damaged compressed array in a file handed as a tree is FBX_DAMAGED, with its byte', async () => {
    // Big-endian, so the preflight hands FBXLoader the tree; its arrays are read as it is shaped.
    const doc = readFBXTree(readFileSync(new URL('../../public/default/valo-default.fbx', import.meta.url)));
    const bytes = writeFBXBinary(doc.nodes, 7400, { bigEndian: true });
    // A compressed array: encoding 1 (big-endian), its length, then zlib's first byte.
    let at = -1;
    for (let i = 27; i < bytes.length - 48 && at < 0; i++)
      if (bytes[i + 3] === 1 && !bytes[i] && !bytes[i + 1] && !bytes[i + 2] && bytes[i + 8] === 0x78) at = i + 8;
    expect(at).toBeGreaterThan(0);
    for (let i = at + 2; i < at + 34; i++) bytes[i] = bytes[i]! ^ 0x5a;
    const load = loadFBX([{ name: 'damaged.fbx', data: bytes }], { decodeImages: false });
    await expect(load).rejects.toMatchObject({ code: 'FBX_DAMAGED' });
    await expect(load).rejects.toThrow(/damaged.fbx.*compressed array at byte \d+ is damaged/s);
  });

  test('a type FBXLoader cannot read throws as its parser does', () => {
    const nodes = [node('Objects', [], [node('Audio', [7], [], 'B')])];
    expect(() => fromBytes(nodes)).toThrow('THREE.FBXLoader: Unknown property type B');
    expect(() => loaderTree(nodes)).toThrow('THREE.FBXLoader: Unknown property type B');
  });

  test('the default scene: the same tree, and FBXLoader makes the same of it', () => {
    const doc = readFBXTree(readFileSync(new URL('../../public/default/valo-default.fbx', import.meta.url)));
    const handed = loaderTree(doc.nodes);
    expect(isDeepStrictEqual(handed, fromBytes(doc.nodes))).toBe(true);
    const a = runFBXLoader(handed);
    const b = runFBXLoader(writeFBXBinary(doc.nodes, 7400, { compress: false }).buffer);
    const names = (g: typeof a.group) => {
      const out: string[] = [];
      g.traverse((o) => void out.push(`${o.type} ${o.name} ${o.matrix.elements.join(',')}`));
      return out;
    };
    expect(names(a.group).length).toBeGreaterThan(3);
    expect(names(a.group)).toEqual(names(b.group));
  });
});

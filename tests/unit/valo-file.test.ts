import { describe, expect, test } from 'vitest';
import { readFileSync } from 'node:fs';
import { loadInProcess } from '../../src/fbx/parse';
import { isValoFile, readValo, writeValo, VALO_MAGIC } from '../../src/format/valo-file';
import { decodeImageNode } from '../../src/cli/node-images';
import { Node } from '../../src/scene/node';
import type { Scene } from '../../src/scene/scene';

async function defaultScene(): Promise<Scene> {
  const r = await loadInProcess(
    [
      { name: 'valo-default.fbx', data: readFileSync('public/default/valo-default.fbx') },
      { name: 'crate.tga', data: readFileSync('public/default/crate.tga') },
    ],
    { imageDecoder: decodeImageNode },
  );
  return r.scene;
}

function flatten(scene: Node): Node[] {
  const out: Node[] = [];
  scene.traverse((n) => void out.push(n));
  return out;
}

describe('.valo scene files', () => {
  test('a round trip keeps the hierarchy, world matrices, buffers, materials, textures and lights exactly', async () => {
    const scene = await defaultScene();
    const bytes = new Uint8Array(writeValo(scene, { source: 'valo-default.fbx' }));
    expect(isValoFile(bytes)).toBe(true);
    // Every buffer view starts on a 16-byte boundary of the binary chunk.
    const view = new DataView(bytes.buffer);
    const binOffset = view.getUint32(24, true);
    expect(binOffset % 16).toBe(0);
    const { scene: back, document } = readValo(bytes, 'default.valo');
    for (const m of document.meshes) expect([m.vertices.offset % 16, m.indices.offset % 16]).toEqual([0, 0]);
    expect(document.textures.map((t) => [t.name, t.width, t.height])).toEqual([['crate.tga', 64, 64]]);

    const a = flatten(scene);
    const b = flatten(back);
    expect(b.map((n) => n.name)).toEqual(a.map((n) => n.name));
    for (let i = 0; i < a.length; i++) {
      const [x, y] = [a[i]!, b[i]!];
      expect(Array.from(y.worldMatrix)).toEqual(Array.from(x.worldMatrix));
      expect(!!y.light).toBe(!!x.light);
      if (x.light) expect(y.light).toEqual(x.light);
      if (!x.mesh) {
        expect(y.mesh).toBeUndefined();
        continue;
      }
      const [gm, gn] = [x.mesh.geometry, y.mesh!.geometry];
      expect(Buffer.compare(Buffer.from(gn.vertices), Buffer.from(gm.vertices))).toBe(0);
      expect(Array.from(gn.indices)).toEqual(Array.from(gm.indices));
      expect(gn.indices.constructor).toBe(gm.indices.constructor);
      expect(gn.layout).toEqual(gm.layout);
      expect(y.mesh!.submeshes).toEqual(x.mesh.submeshes);
      for (const [k, m] of x.mesh.materials.entries()) {
        const n = y.mesh!.materials[k]!;
        expect([n.name, n.ambient, n.diffuse, n.specular, n.emissive, n.shininess, n.opacity, n.doubleSided]).toEqual([
          m.name,
          m.ambient,
          m.diffuse,
          m.specular,
          m.emissive,
          m.shininess,
          m.opacity,
          m.doubleSided,
        ]);
        expect(Object.keys(n.maps)).toEqual(Object.keys(m.maps));
        if (m.maps.diffuse) {
          const [p, q] = [m.maps.diffuse.image as { data: Uint8Array }, n.maps.diffuse!.image as { data: Uint8Array }];
          expect(Buffer.compare(Buffer.from(q.data), Buffer.from(p.data))).toBe(0);
        }
      }
    }
  });

  test('meshes that share a geometry share its bytes in the file and one Geometry when read', async () => {
    const { Mesh } = await import('../../src/scene/mesh');
    const { Material } = await import('../../src/scene/material');
    const { createBox } = await import('../../src/scene/primitives');
    const { Scene } = await import('../../src/scene/scene');
    const box = createBox(1, 1, 1);
    const make = (geometry: () => ReturnType<typeof createBox>) => {
      const s = new Scene();
      for (let i = 0; i < 10; i++)
        s.add(
          new Node({
            name: `b${i}`,
            mesh: new Mesh(geometry(), [new Material({ diffuse: [i / 10, 0, 0] })]),
            position: [i, 0, 0],
          }),
        );
      return new Uint8Array(writeValo(s));
    };
    const ten = make(() => box);
    // Ten geometries of their own cost nine more copies of the vertex and index bytes.
    expect(make(() => createBox(1, 1, 1)).byteLength - ten.byteLength).toBeGreaterThanOrEqual(
      9 * (box.vertices.byteLength + box.indices.byteLength),
    );
    const nodes = flatten(readValo(ten, 'ten.valo').scene).filter((n) => n.mesh);
    expect(nodes).toHaveLength(10);
    expect(new Set(nodes.map((n) => n.mesh!.geometry)).size).toBe(1);
    expect(new Set(nodes.map((n) => n.mesh!.materials[0]!.diffuse[0])).size).toBe(10);
  });

  test('loadInProcess takes .valo bytes directly, skipping the FBX parser', async () => {
    const bytes = writeValo(await defaultScene());
    const r = await loadInProcess([{ name: 'scene.valo', data: bytes }]);
    expect(r.files[0]!.info.format).toBe('valo');
    expect(r.files[0]!.triangles).toBe(174);
    expect(r.scene.find('House')!.mesh!.materials.map((m) => m.name)).toEqual(['plaster', 'roof tiles']);
  });

  test('damaged files get typed errors that name the file and the problem', async () => {
    const good = new Uint8Array(writeValo(await defaultScene()));
    const expectCode = (bytes: Uint8Array, code: string, text: RegExp) => {
      let err: unknown;
      try {
        readValo(bytes, 'bad.valo');
      } catch (e) {
        err = e;
      }
      expect((err as { code: string }).code).toBe(code);
      expect((err as Error).message).toMatch(/^bad\.valo: /);
      expect((err as Error).message).toMatch(text);
    };
    expectCode(new TextEncoder().encode('Kaydara FBX Binary  \0'), 'VALO_NOT_VALO', /not a \.valo file/);
    // A text-mode transfer turns CR LF into LF.
    const mangled = new Uint8Array([...VALO_MAGIC.slice(0, 5), 0x0a, 0x1a, ...good.subarray(8)]);
    expectCode(mangled, 'VALO_DAMAGED', /transferred as text/);
    expectCode(good.subarray(0, good.byteLength - 100), 'VALO_TRUNCATED', /truncated/);
    const future = good.slice();
    new DataView(future.buffer).setUint32(8, 99, true);
    expectCode(future, 'VALO_VERSION', /version 99/);
    const badJson = good.slice();
    badJson[33] = 0x7b; // {{ ...
    expectCode(badJson, 'VALO_JSON', /not valid JSON/);
    // A view that leaves the binary chunk.
    const json = JSON.parse(
      new TextDecoder().decode(good.subarray(32, 32 + new DataView(good.buffer).getUint32(20, true))),
    );
    json.meshes[0].vertices.offset = 1 << 30;
    const text = new TextEncoder().encode(JSON.stringify(json));
    const shifted = new Uint8Array(good.byteLength + 64);
    shifted.set(good.subarray(0, 32));
    const jsonLength = Math.ceil(text.byteLength / 16) * 16;
    shifted.fill(0x20, 32, 32 + jsonLength);
    shifted.set(text, 32);
    const oldBin = new DataView(good.buffer).getUint32(24, true);
    const binLength = new DataView(good.buffer).getUint32(28, true);
    shifted.set(good.subarray(oldBin, oldBin + binLength), 32 + jsonLength);
    const hv = new DataView(shifted.buffer);
    hv.setUint32(20, jsonLength, true);
    hv.setUint32(24, 32 + jsonLength, true);
    expectCode(
      shifted.subarray(0, 32 + jsonLength + binLength),
      'VALO_RANGE',
      /mesh 0 \(Ground\) vertices points outside/,
    );
  });
});

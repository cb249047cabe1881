import { describe, expect, test } from 'vitest';
import { readFileSync } from 'node:fs';
import { loadInProcess } from '../../src/fbx/parse';
import { isValoFile, readValo, writeValo, VALO_MAGIC } from '../../src/format/valo-file';
import { decodeImageNode } from '../../src/node/images';
import { Node } from '../../src/scene/node';
import type { Scene } from '../../src/scene/scene';
import { AnimationPlayer } from '../../src/scene/animation-player';
import { animatedScene } from '../fuzz/animated-scene';
import { shadowScene } from '../fuzz/shadow-scene';
import { NATIVE_BUILD, buildNative, run } from '../native-build';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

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

  test('the writer refuses, with VALO_LIMIT, what both readers would refuse: a texture side past 16384, a hierarchy past 1024 levels', async () => {
    const { Mesh } = await import('../../src/scene/mesh');
    const { Material, TextureSource } = await import('../../src/scene/material');
    const { createBox } = await import('../../src/scene/primitives');
    const { Scene } = await import('../../src/scene/scene');
    const wide = { width: 16385, height: 1, data: new Uint8Array(16385 * 4) };
    const s = new Scene();
    const map = new TextureSource(wide, { name: 'wide.png', mipLevels: [] });
    s.add(new Node({ name: 'b', mesh: new Mesh(createBox(1, 1, 1), [new Material({ maps: { diffuse: map } })]) }));
    expect(() => writeValo(s)).toThrow(
      expect.objectContaining({
        code: 'VALO_LIMIT',
        message: expect.stringMatching(/wide\.png's width is 16385.*16384/),
      }),
    );
    const deep = new Scene();
    let at: Node = deep;
    for (let i = 0; i < 1025; i++) {
      const n = new Node({ name: `n${i}` });
      at.add(n);
      at = n;
    }
    expect(() => writeValo(deep)).toThrow(
      expect.objectContaining({ code: 'VALO_LIMIT', message: expect.stringMatching(/depth in the hierarchy is 1025/) }),
    );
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

  test('version 2 keeps skins, blend shapes, rigs and clips: both scenes pose alike at any time', () => {
    const scene = animatedScene();
    const bytes = new Uint8Array(writeValo(scene));
    expect(new DataView(bytes.buffer).getUint32(8, true)).toBe(2);
    const { scene: back, document } = readValo(bytes, 'animated.valo');
    expect(document.meshes[0]!.skin!.bones).toEqual([1, 2]);
    expect(document.meshes[0]!.morphs!.map((m) => [m.name, m.weight])).toEqual([
      ['bulge', 0],
      ['flat', 0.25],
    ]);
    expect(back.clips.map((c) => [c.name, c.start, c.duration, c.frameRate, c.channels])).toEqual(
      scene.clips.map((c) => [c.name, c.start, c.duration, c.frameRate, c.channels]),
    );
    const [a, b] = [flatten(scene), flatten(back)];
    expect(b.map((n) => n.rig)).toEqual(a.map((n) => n.rig && { ...n.rig }));
    // Past the ends too: extrapolation is in the file.
    for (const time of [-0.5, 0, 0.3, 0.75, 1.2, 2, 3.7]) {
      const pa = new AnimationPlayer(scene, scene.clips, { deform: true });
      const pb = new AnimationPlayer(back, back.clips, { deform: true });
      for (const p of [pa, pb]) {
        p.loop = 'once';
        p.time = time;
        p.apply();
      }
      for (let i = 0; i < a.length; i++)
        expect(Array.from(b[i]!.worldMatrix), `${a[i]!.name} at ${time}`).toEqual(Array.from(a[i]!.worldMatrix));
      const [ga, gb] = [a.find((n) => n.mesh)!.mesh!, b.find((n) => n.mesh)!.mesh!];
      expect(
        Buffer.compare(Buffer.from(gb.geometry.vertices), Buffer.from(ga.geometry.vertices)),
        `vertices at ${time}`,
      ).toBe(0);
      expect(b.find((n) => n.light)!.light).toEqual(a.find((n) => n.light)!.light);
      expect(b.find((n) => n.camera)!.camera!.fov).toBe(a.find((n) => n.camera)!.camera!.fov);
    }
    // The pose moves: the strip's top is elsewhere at two times.
    const top = (t: number) => {
      const p = new AnimationPlayer(back, back.clips, { deform: true });
      p.time = t;
      p.apply();
      return back.bounds().max[1];
    };
    expect(top(0.2)).not.toBe(top(1.1));
  });

  test('shadows: which lights cast, which meshes cast and receive, and the catcher, through both readers', () => {
    const bytes = new Uint8Array(writeValo(shadowScene(), { source: 'shadows.fbx' }));
    const { scene, document } = readValo(bytes, 'shadows.valo');
    // Written only where they differ from the defaults, so files without shadows are as they were.
    expect(document.nodes.filter((n) => 'castShadow' in n || 'receiveShadow' in n).map((n) => n.name)).toEqual([
      'casts only',
      'receives only',
      'shadow catcher',
    ]);
    const nodes = flatten(scene).filter((n) => n.mesh);
    const ts = {
      castNone: nodes.filter((n) => !n.castShadow).map((n) => n.name),
      receiveNone: nodes.filter((n) => !n.receiveShadow).map((n) => n.name),
      lights: flatten(scene)
        .filter((n) => n.light)
        .map((n) => [n.name, 'castShadow' in n.light! && n.light.castShadow]),
      catchers: [...new Set(nodes.flatMap((n) => n.mesh!.materials))].filter((m) => m.shadowCatcher).map((m) => m.name),
    };
    expect(ts).toEqual({
      castNone: ['receives only', 'shadow catcher'],
      receiveNone: ['casts only'],
      lights: [
        ['sun', true],
        ['spot', true],
      ],
      catchers: ['shadow catcher'],
    });
    // The twin reads the same.
    buildNative();
    const file = join(mkdtempSync(join(tmpdir(), 'valo-shadows-')), 'shadows.valo');
    writeFileSync(file, bytes);
    const r = run(join(NATIVE_BUILD, 'valo-native-info'), [file]);
    expect(r.status, r.stderr).toBe(0);
    const info = JSON.parse(r.stdout) as {
      castNone: string[];
      receiveNone: string[];
      lights: { name: string; castShadow: boolean }[];
      materials: { name: string; shadowCatcher: boolean }[];
    };
    expect({
      castNone: info.castNone,
      receiveNone: info.receiveNone,
      lights: info.lights.map((l) => [l.name, l.castShadow]),
      catchers: info.materials.filter((m) => m.shadowCatcher).map((m) => m.name),
    }).toEqual(ts);
  }, 300_000);

  test('version 1 files still read; version 2 rules name what is wrong', () => {
    const edit = (f: (doc: Record<string, any>) => void, version = 2): Uint8Array => {
      const good = new Uint8Array(writeValo(animatedScene()));
      const v = new DataView(good.buffer);
      const [jsonLength, binOffset, binLength] = [v.getUint32(20, true), v.getUint32(24, true), v.getUint32(28, true)];
      const doc = JSON.parse(new TextDecoder().decode(good.subarray(32, 32 + jsonLength)));
      f(doc);
      const text = new TextEncoder().encode(JSON.stringify(doc));
      const padded = Math.ceil(text.byteLength / 16) * 16;
      const out = new Uint8Array(32 + padded + binLength).fill(0x20, 32, 32 + padded);
      out.set(good.subarray(0, 32));
      out.set(text, 32);
      out.set(good.subarray(binOffset, binOffset + binLength), 32 + padded);
      const h = new DataView(out.buffer);
      h.setUint32(8, version, true);
      h.setUint32(20, padded, true);
      h.setUint32(24, 32 + padded, true);
      return out;
    };
    const v1 = readValo(
      edit((d) => {
        delete d.clips;
        for (const m of d.meshes) delete m.skin, delete m.morphs;
        for (const n of d.nodes) delete n.rig;
      }, 1),
      'old.valo',
    );
    expect([v1.version, v1.scene.clips.length, v1.scene.find('body')!.mesh!.skin]).toEqual([1, 0, undefined]);
    const expectCode = (bytes: Uint8Array, code: string, text: RegExp) =>
      expect(() => readValo(bytes, 'bad.valo')).toThrow(
        expect.objectContaining({ code, message: expect.stringMatching(text) }),
      );
    expectCode(
      edit((d) => void (d.meshes[0].skin.bones[1] = 99)),
      'VALO_RANGE',
      /mesh 0 \(strip\) bone 1 is 99/,
    );
    expectCode(
      edit((d) => void (d.meshes[0].skin.method = 'blend')),
      'VALO_JSON',
      /skin method/,
    );
    expectCode(
      edit((d) => void (d.meshes[0].morphs[0].positions.length -= 12)),
      'VALO_RANGE',
      /blend shape 0 \(bulge\)/,
    );
    expectCode(
      edit((d) => void (d.nodes[1].rig.inheritType = 3)),
      'VALO_RANGE',
      /inheritType is 3/,
    );
    expectCode(
      edit((d) => void delete d.nodes[1].rig),
      'VALO_RANGE',
      /names node hips, which has no rig/,
    );
    expectCode(
      edit((d) => void (d.clips[0].weights[0].target = 2)),
      'VALO_RANGE',
      /target is 2/,
    );
    expectCode(
      edit((d) => void (d.clips[0].transforms[0].translation[0].keys = 3)),
      'VALO_RANGE',
      /bytes of keys/,
    );
    expectCode(
      edit((d) => void (d.clips[0].frameRate = 0)),
      'VALO_RANGE',
      /frameRate is 0/,
    );
    expectCode(
      edit((d) => void (d.clips = {})),
      'VALO_JSON',
      /"clips"/,
    );
    // Many meshes naming one skinned geometry would each deform a copy: the deform budget stops them.
    expectCode(
      edit(
        (d) =>
          void d.meshes.push(
            ...Array.from({ length: 50 }, () => ({
              ...d.meshes[0],
              morphs: undefined,
              skin: { bones: [], bindTransforms: { offset: 0, length: 0 }, method: 'linear' },
            })),
          ),
      ),
      'VALO_LIMIT',
      /each copied to deform/,
    );
  });
});

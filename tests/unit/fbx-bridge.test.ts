import { describe, expect, test } from 'vitest';
import { vec3 } from 'gl-matrix';
import { FBXLoadError, loadFBX, type LoadResult } from '../../src/fbx/index';
import { boxMesh, buildFBX, type BuildScene } from '../../src/fbx/fbx-build';
import { readFBXTree } from '../../src/fbx/fbx-tree';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';
import { axisConversion, Z_UP } from '../../src/fbx/axes';
import type { PointLight } from '../../src/scene/light';

const PNG_MAGIC = Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0]);

function scene(over: Partial<BuildScene> = {}): BuildScene {
  return {
    materials: [
      { name: 'red', diffuse: [0.8, 0.1, 0.1] },
      { name: 'blue', diffuse: [0.1, 0.1, 0.8], diffuseMap: { path: 'C:\\Users\\artist\\maps\\Wood.PNG' } },
    ],
    nodes: [
      { name: 'Box', mesh: { ...boxMesh(2, 2, 2), materialIndices: [0, 0, 0, 1, 1, 1] }, materials: ['red', 'blue'] },
    ],
    ...over,
  };
}

async function load(
  s: BuildScene,
  extra: { name: string; data: Uint8Array }[] = [],
  options = {},
): Promise<LoadResult> {
  return loadFBX([{ name: 'test.fbx', data: buildFBX(s) }, ...extra], { decodeImages: false, ...options });
}

function meshNodes(r: LoadResult) {
  const out: import('../../src/index').Node[] = [];
  r.scene.traverse((n) => void (n.mesh && out.push(n)));
  return out;
}

describe('FBX bridge', () => {
  test('our writer and reader round-trip a node tree', () => {
    const bytes = buildFBX(scene());
    const doc = readFBXTree(bytes);
    expect(doc.format).toBe('binary');
    expect(doc.version).toBe(7400);
    const again = writeFBXBinary(doc.nodes, 7400);
    expect(Buffer.from(again).equals(Buffer.from(bytes))).toBe(true);
  });

  test('normals stay per polygon-vertex: a hard-edged box welds to 24 vertices, not 8', async () => {
    const r = await load(scene());
    const [node] = meshNodes(r);
    const g = node!.mesh!.geometry;
    expect(g.triangleCount).toBe(12);
    expect(g.vertexCount).toBe(24);
    expect(g.indices).toBeInstanceOf(Uint16Array);
    const normals = g.attribute('aNormal')!;
    const distinct = new Set<string>();
    for (let i = 0; i < normals.length; i += 3)
      distinct.add(Array.from(normals.subarray(i, i + 3), (x) => x.toFixed(3)).join());
    expect(distinct.size).toBe(6);
    expect(r.diagnostics.entries.find((d) => d.code === 'FBX_MESH')!.message).toMatch(
      /36 corners welded to 24 vertices, 12 triangles, 2 submesh/,
    );
  });

  test('copies of one object with their own geometries share one welded geometry; a different one does not', async () => {
    const r = await load({
      nodes: [
        { name: 'A', mesh: boxMesh(), translation: [-3, 0, 0] },
        { name: 'B', mesh: boxMesh(), translation: [3, 0, 0] },
        { name: 'C', mesh: boxMesh(1, 2, 1) },
      ],
    });
    const [a, b, c] = meshNodes(r).sort((x, y) => (x.name < y.name ? -1 : 1));
    expect(a!.mesh!.geometry).toBe(b!.mesh!.geometry);
    expect(c!.mesh!.geometry).not.toBe(a!.mesh!.geometry);
    expect(r.diagnostics.entries.some((d) => d.code === 'FBX_SHARED_GEOMETRY' && d.message.startsWith('1 mesh'))).toBe(
      true,
    );
  });

  test('a mesh with two materials gets one submesh per material group', async () => {
    const r = await load(scene());
    const mesh = meshNodes(r)[0]!.mesh!;
    expect(mesh.materials.map((m) => m.name)).toEqual(['red', 'blue']);
    expect(mesh.submeshes).toEqual([
      { start: 0, count: 18, materialIndex: 0 },
      { start: 18, count: 18, materialIndex: 1 },
    ]);
    // FBX colours are sRGB; valo's materials are linear.
    expect(mesh.materials[0]!.diffuse[0]).toBeCloseTo(0.6038, 3);
  });

  test('textures resolve by base name, whatever the path in the file', async () => {
    const r = await load(scene(), [{ name: 'textures/wood.png', data: PNG_MAGIC }]);
    const t = r.files[0]!.textures;
    expect(t).toEqual([
      { name: 'Wood.PNG', status: 'resolved', from: 'wood.png', tried: ['embedded:wood.png', 'given files:wood.png'] },
    ]);
    expect(meshNodes(r)[0]!.mesh!.materials[1]!.maps.diffuse?.name).toBe('Wood.PNG');
  });

  test('embedded textures come first', async () => {
    const s = scene();
    s.materials![1]!.diffuseMap = { path: 'wood.png', embedded: PNG_MAGIC };
    const r = await load(s);
    expect(r.files[0]!.textures[0]!.status).toBe('embedded');
  });

  test('a missing texture becomes a checker, and the diagnostics list the paths tried', async () => {
    const r = await load(scene(), [], { resolveFile: async () => null });
    const t = r.files[0]!.textures[0]!;
    expect(t.status).toBe('missing');
    const d = r.diagnostics.entries.find((e) => e.code === 'FBX_TEXTURE_MISSING')!;
    expect(d.level).toBe('warning');
    expect(d.subject).toBe('Wood.PNG');
    expect(d.message).toContain('embedded:wood.png');
    expect(d.message).toContain('given files:wood.png');
    expect(d.message).toContain('disk:Wood.PNG');
    const map = meshNodes(r)[0]!.mesh!.materials[1]!.maps.diffuse!;
    expect(map.image.width).toBe(64);
  });

  test('a texture URL a server answers with its web page is missing, with the URL tried, not an unknown image format', async () => {
    const { createServer } = await import('node:http');
    // As a dev server or single-page host does: every path gets the page.
    const server = createServer((_, res) =>
      res.writeHead(200, { 'content-type': 'text/html' }).end('<!doctype html><html><body>viewer</body></html>'),
    );
    await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
    const base = `http://127.0.0.1:${(server.address() as { port: number }).port}/models/`;
    try {
      const r = await load(scene(), [], {
        baseUrl: base,
        decodeImages: true,
        imageDecoder: async () => {
          throw new Error('never decoded');
        },
      });
      expect(r.files[0]!.textures[0]!.status).toBe('missing');
      expect(r.diagnostics.entries.some((e) => e.code === 'FBX_TEXTURE_DECODE')).toBe(false);
      const d = r.diagnostics.entries.find((e) => e.code === 'FBX_TEXTURE_MISSING')!;
      expect(d.message).toContain(`${base}Wood.PNG (the server answered with a web page)`);
    } finally {
      server.close();
    }
  });

  test('an out-of-range material index is reported', async () => {
    const s = scene();
    s.nodes[0]!.mesh!.materialIndices = [0, 0, 0, 1, 1, 5];
    const r = await load(s);
    const d = r.diagnostics.entries.find((e) => e.code === 'FBX_MATERIAL_INDEX')!;
    expect(d.level).toBe('warning');
    expect(d.message).toMatch(/material index 5 but the model has 2/);
    // The polygons still draw, with the default FBXLoader gives them: a new MeshPhongMaterial.
    const mesh = meshNodes(r)[0]!.mesh!;
    expect(mesh.submeshes.reduce((n, x) => n + x.count, 0)).toBe(36);
    const fallback = mesh.materials[mesh.submeshes.at(-1)!.materialIndex]!;
    expect([fallback.diffuse, fallback.shininess]).toEqual([[1, 1, 1], 30]);
  });

  test('a model with one material draws every polygon with it, whatever its index, as FBXLoader does', async () => {
    const s = scene();
    s.nodes[0]!.materials = ['red'];
    s.nodes[0]!.mesh!.materialIndices = [0, 0, 0, 1, 1, 5];
    const r = await load(s);
    expect(r.diagnostics.entries.find((e) => e.code === 'FBX_MATERIAL_INDEX')!.message).toMatch(
      /drawn with the model's one material/,
    );
    const mesh = meshNodes(r)[0]!.mesh!;
    expect(new Set(mesh.submeshes.map((x) => x.materialIndex))).toEqual(new Set([0]));
  });

  test('Z-up files are turned into the Y-up world; the override keeps them as they are', async () => {
    const s: BuildScene = { upAxis: 'z', nodes: [{ name: 'Up', translation: [0, 0, 5], mesh: boxMesh() }] };
    const r = await load(s);
    r.scene.updateWorldMatrix();
    const node = meshNodes(r)[0]!;
    const p = vec3.transformMat4(vec3.create(), [0, 0, 0], node.worldMatrix);
    expect(Array.from(p).map((x) => +x.toFixed(5))).toEqual([0, 5, 0]);
    expect(r.files[0]!.info.axes.up).toBe('z');
    expect(r.diagnostics.entries.find((d) => d.code === 'FBX_AXES')!.message).toMatch(/\+Z up, -Y front, \+X right/);

    const kept = await load(s, [], { upAxis: 'y' });
    kept.scene.updateWorldMatrix();
    const q = vec3.transformMat4(vec3.create(), [0, 0, 0], meshNodes(kept)[0]!.worldMatrix);
    expect(Array.from(q).map((x) => +x.toFixed(5))).toEqual([0, 0, 5]);
  });

  test('the axis conversion for Z-up is a -90° turn about X', () => {
    const m = axisConversion(Z_UP);
    expect(Array.from(vec3.transformMat4(vec3.create(), [0, 0, 1], m)).map((x) => Math.round(x))).toEqual([0, 1, 0]);
    expect(Array.from(vec3.transformMat4(vec3.create(), [0, 1, 0], m)).map((x) => Math.round(x))).toEqual([0, 0, -1]);
  });

  test('unit scale is reported and can be applied', async () => {
    const r = await load({ unitScale: 2.54, nodes: [{ name: 'A', mesh: boxMesh() }] }, [], { unitScale: 0.01 });
    expect(r.files[0]!.info.unitScale).toBeCloseTo(2.54);
    expect(r.diagnostics.entries.find((d) => d.code === 'FBX_UNITS')!.message).toMatch(
      /1 file unit = 2.54 cm; scaled by 0.01/,
    );
    const b = r.scene.bounds();
    expect(b.max[0]! - b.min[0]!).toBeCloseTo(0.01, 6);
  });

  test('nested transforms, lights and cameras come through', async () => {
    const r = await load({
      nodes: [
        {
          name: 'Parent',
          translation: [10, 0, 0],
          rotation: [0, 90, 0],
          children: [{ name: 'Child', translation: [0, 0, 2], mesh: boxMesh() }],
        },
        { name: 'Lamp', translation: [0, 5, 0], light: { type: 'point', color: [1, 1, 1], intensity: 0.5 } },
        { name: 'Cam', translation: [0, 0, 10], camera: { fov: 40 } },
      ],
    });
    r.scene.updateWorldMatrix();
    const child = r.scene.find('Child')!;
    expect(child.worldMatrix[12]).toBeCloseTo(12, 4); // z = 2 turned 90° about Y lands on +X
    expect(r.scene.find('Lamp')!.light!.kind).toBe('point');
    // FBXLoader's 0.5 in three.js's physical units is 0.5/π in valo's, falling off as 1/d (its decay 1).
    const lamp = r.scene.find('Lamp')!.light! as PointLight;
    expect(lamp.intensity).toBeCloseTo(0.5 / Math.PI, 6);
    expect(lamp.attenuation).toEqual([0, 1, 0]);
    expect(r.scene.find('Cam')!.camera!.projection).toBe('perspective');
  });

  test('missing normals are computed and reported', async () => {
    const { normals: _drop, ...noNormals } = boxMesh();
    const r = await load({ nodes: [{ name: 'Bare', mesh: noNormals }] });
    expect(r.diagnostics.has('FBX_NORMALS_COMPUTED')).toBe(true);
    expect(meshNodes(r)[0]!.mesh!.geometry.hasAttribute('aNormal')).toBe(true);
  });

  test('several files overlay or sit side by side', async () => {
    const a = buildFBX({ nodes: [{ name: 'A', mesh: boxMesh() }] });
    const b = buildFBX({ nodes: [{ name: 'B', mesh: boxMesh() }] });
    const overlay = await loadFBX(
      [
        { name: 'a.fbx', data: a },
        { name: 'b.fbx', data: b },
      ],
      { decodeImages: false },
    );
    expect(overlay.files.length).toBe(2);
    expect(overlay.scene.bounds().max[0]).toBeCloseTo(0.5);
    const side = await loadFBX(
      [
        { name: 'a.fbx', data: a },
        { name: 'b.fbx', data: b },
      ],
      { decodeImages: false, arrange: 'side-by-side' },
    );
    expect(side.scene.bounds().max[0]! - side.scene.bounds().min[0]!).toBeGreaterThan(2);
  });

  test('bad input gets a typed error naming the file and the cause', async () => {
    await expect(loadFBX([{ name: 'notes.fbx', data: new TextEncoder().encode('hello') }])).rejects.toThrowError(
      FBXLoadError,
    );
    await expect(loadFBX([{ name: 'notes.fbx', data: new TextEncoder().encode('hello') }])).rejects.toThrow(
      /^notes\.fbx: this is not an FBX file/,
    );
    const truncated = buildFBX(scene()).slice(0, 300);
    await expect(loadFBX([{ name: 'cut.fbx', data: truncated }])).rejects.toMatchObject({
      code: 'FBX_DAMAGED',
      file: 'cut.fbx',
    });
    const old = new TextEncoder().encode('; FBX 2.0.0 project file\nFBXHeaderExtension:  {\n\tFBXVersion: 2000\n}\n');
    await expect(loadFBX([{ name: 'old.fbx', data: old }])).rejects.toMatchObject({ code: 'FBX_VERSION' });
    await expect(loadFBX([{ name: 'old.fbx', data: old }])).rejects.toThrow(
      /re-export it as FBX 2011 or later, binary/,
    );
  });

  test('a big-endian binary file loads as its little-endian twin does, and says it was big-endian', async () => {
    const little = buildFBX(scene());
    const tree = readFBXTree(little);
    for (const version of [7400, 7500]) {
      const big = writeFBXBinary(tree.nodes, version, { bigEndian: true });
      expect(readFBXTree(big).format).toBe('binary-be');
      const [a, b] = await Promise.all([
        loadFBX([{ name: 'le.fbx', data: little }], { decodeImages: false }),
        loadFBX([{ name: 'be.fbx', data: big }], { decodeImages: false }),
      ]);
      expect(b.diagnostics.entries.find((e) => e.code === 'FBX_BIG_ENDIAN')).toMatchObject({ level: 'info' });
      expect(b.files[0]!.triangles).toBe(a.files[0]!.triangles);
      expect(b.scene.bounds()).toEqual(a.scene.bounds());
    }
  });

  test('a non-finite transform property takes its default, with a warning naming the model', async () => {
    const r = await load(
      scene({ nodes: [{ ...scene().nodes[0]!, rotation: [Infinity, 0, 0], translation: [1, 2, 3] }] }),
    );
    const d = r.diagnostics.entries.find((e) => e.code === 'FBX_NONFINITE')!;
    expect(d).toMatchObject({ level: 'warning', subject: 'Box' });
    expect(d.message).toMatch(/non-finite rotation/);
    r.scene.updateWorldMatrix();
    expect(Array.from(meshNodes(r)[0]!.worldMatrix).every(Number.isFinite)).toBe(true);
    expect([...r.scene.bounds().min, ...r.scene.bounds().max].every(Number.isFinite)).toBe(true);
  });

  test('cancelling stops the load with a typed error', async () => {
    const c = new AbortController();
    c.abort();
    await expect(loadFBX([{ name: 'a.fbx', data: buildFBX(scene()) }], { signal: c.signal })).rejects.toMatchObject({
      code: 'ABORTED',
    });
  });
});

describe('zip input', () => {
  test('a zip with the model and its textures loads as if the files were dropped together', async () => {
    const { zipSync } = await import('fflate');
    const zip = zipSync({
      'model/test.fbx': buildFBX(scene()),
      'model/textures/WOOD.png': PNG_MAGIC,
      '__MACOSX/junk': new Uint8Array(3),
    });
    const r = await loadFBX([{ name: 'bundle.zip', data: zip }], { decodeImages: false });
    expect(r.files.map((f) => f.file)).toEqual(['model/test.fbx']);
    expect(r.files[0]!.textures[0]!.status).toBe('resolved');
  });

  test('a damaged zip is a typed error', async () => {
    await expect(
      loadFBX([{ name: 'bundle.zip', data: Uint8Array.from([0x50, 0x4b, 0x03, 0x04, 1, 2, 3]) }]),
    ).rejects.toMatchObject({ code: 'ZIP_DAMAGED' });
  });
});

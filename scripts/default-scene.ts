// Writes the viewer's default scene: public/default/valo-default.fbx and its texture
// public/default/crate.tga, with valo's own FBX writer, so the repository holds no one
// else's model. It echoes the original engine's low-poly scenario: several objects with
// their own materials, one mesh with several materials, a textured object, a Z-up root
// with nested transforms, two lights and a camera. The same scene is also written as
// public/default/valo-default.valo for the C++ twin. Run: npx tsx scripts/default-scene.ts
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { buildFBX, boxMesh, type BuildMesh, type BuildScene } from '../src/fbx/fbx-build.ts';
import { loadInProcess } from '../src/fbx/parse.ts';
import { writeValo } from '../src/format/valo-file.ts';
import { decodeImageNode } from '../src/node/images.ts';

const out = fileURLToPath(new URL('../public/default/', import.meta.url));

/** Flat normals for every polygon corner. */
function withFlatNormals(m: Omit<BuildMesh, 'normals'>): BuildMesh {
  const p = m.positions;
  const normals = m.polygons.flatMap((poly) => {
    const [a, b, c] = poly.map((i) => [p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!]) as [number[], number[], number[]];
    const u = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!];
    const v = [c[0]! - a[0]!, c[1]! - a[1]!, c[2]! - a[2]!];
    const n = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
    const len = Math.hypot(n[0]!, n[1]!, n[2]!) || 1;
    return poly.flatMap(() => n.map((x) => x / len));
  });
  return { ...m, normals };
}

/** A house in Z-up coordinates: walls (material 0) and a gabled roof (material 1) in one mesh. */
function house(): BuildMesh {
  const w = 1.2,
    d = 1,
    h = 1,
    r = 0.7;
  const positions = [
    -w,
    -d,
    0,
    w,
    -d,
    0,
    w,
    d,
    0,
    -w,
    d,
    0, // base
    -w,
    -d,
    h,
    w,
    -d,
    h,
    w,
    d,
    h,
    -w,
    d,
    h, // eaves
    -w,
    0,
    h + r,
    w,
    0,
    h + r, // ridge
  ];
  const polygons = [
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7], // walls
    [4, 5, 9, 8],
    [6, 7, 8, 9], // roof slopes
    [5, 6, 9],
    [7, 4, 8], // gables (walls)
  ];
  return withFlatNormals({ positions, polygons, materialIndices: [0, 0, 0, 0, 1, 1, 0, 0] });
}

/** An icosahedron subdivided once and pushed onto the sphere: a low-poly ball, flat-shaded. */
function ball(radius: number): BuildMesh {
  const t = (1 + Math.sqrt(5)) / 2;
  const v: number[][] = [
    [-1, t, 0],
    [1, t, 0],
    [-1, -t, 0],
    [1, -t, 0],
    [0, -1, t],
    [0, 1, t],
    [0, -1, -t],
    [0, 1, -t],
    [t, 0, -1],
    [t, 0, 1],
    [-t, 0, -1],
    [-t, 0, 1],
  ];
  let faces = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  const mid = new Map<string, number>();
  const midpoint = (a: number, b: number) => {
    const key = a < b ? `${a},${b}` : `${b},${a}`;
    if (!mid.has(key)) mid.set(key, v.push(v[a]!.map((x, i) => (x + v[b]![i]!) / 2)) - 1);
    return mid.get(key)!;
  };
  faces = faces.flatMap(([a, b, c]) => {
    const ab = midpoint(a!, b!),
      bc = midpoint(b!, c!),
      ca = midpoint(c!, a!);
    return [
      [a!, ab, ca],
      [b!, bc, ab],
      [c!, ca, bc],
      [ab, bc, ca],
    ];
  });
  const positions = v.flatMap((p) => {
    const l = Math.hypot(p[0]!, p[1]!, p[2]!);
    return p.map((x) => (x / l) * radius);
  });
  return withFlatNormals({ positions, polygons: faces });
}

/** A cone standing on the XY plane along +Z. */
function cone(radius: number, height: number, sides: number): BuildMesh {
  const positions = [0, 0, height];
  for (let i = 0; i < sides; i++)
    positions.push(Math.cos((i / sides) * Math.PI * 2) * radius, Math.sin((i / sides) * Math.PI * 2) * radius, 0);
  const polygons = Array.from({ length: sides }, (_, i) => [0, 1 + i, 1 + ((i + 1) % sides)]);
  polygons.push(Array.from({ length: sides }, (_, i) => sides - i));
  return withFlatNormals({ positions, polygons });
}

/** A ground plane in Z-up coordinates, split into tiles. */
function ground(size: number, tiles: number): BuildMesh {
  const positions: number[] = [];
  const polygons: number[][] = [];
  const uvs: number[] = [];
  for (let y = 0; y <= tiles; y++)
    for (let x = 0; x <= tiles; x++) positions.push((x / tiles - 0.5) * size, (y / tiles - 0.5) * size, 0);
  for (let y = 0; y < tiles; y++)
    for (let x = 0; x < tiles; x++) {
      const a = y * (tiles + 1) + x;
      polygons.push([a, a + 1, a + tiles + 2, a + tiles + 1]);
      uvs.push(
        x / tiles,
        y / tiles,
        (x + 1) / tiles,
        y / tiles,
        (x + 1) / tiles,
        (y + 1) / tiles,
        x / tiles,
        (y + 1) / tiles,
      );
    }
  return { positions, polygons, uvs, normals: polygons.flatMap(() => [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]) };
}

/** 64×64 planks in uncompressed 24-bit TGA (bottom-left origin): valo decodes TGA itself. */
function crateTGA(): Uint8Array {
  const size = 64;
  const header = [0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, size, 0, size, 0, 24, 0];
  const pixels: number[] = [];
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const border = x < 5 || y < 5 || x >= size - 5 || y >= size - 5 || Math.abs(x - y) < 4;
      const grain = ((x * 7 + ((y * 13) % 11)) % 9) * 3;
      const [r, g, b] = border ? [96 + grain, 62 + grain / 2, 30] : [176 + grain, 128 + grain, 72 + grain / 2];
      pixels.push(b, g, r);
    }
  return Uint8Array.from([...header, ...pixels]);
}

export function defaultScene(): BuildScene {
  return {
    upAxis: 'z',
    creator: 'valo default scene',
    materials: [
      { name: 'plaster', diffuse: [0.86, 0.82, 0.72], specular: [0.1, 0.1, 0.1], shininess: 8 },
      { name: 'roof tiles', diffuse: [0.62, 0.16, 0.1], specular: [0.3, 0.3, 0.3], shininess: 20 },
      { name: 'red plastic', diffuse: [0.85, 0.1, 0.08], specular: [1, 1, 1], shininess: 80 },
      { name: 'leaves', diffuse: [0.16, 0.5, 0.2], specular: [0.05, 0.05, 0.05], shininess: 6, lambert: true },
      { name: 'bark', diffuse: [0.36, 0.24, 0.14], specular: [0.05, 0.05, 0.05], shininess: 6, lambert: true },
      {
        name: 'crate',
        diffuse: [1, 1, 1],
        specular: [0.2, 0.2, 0.2],
        shininess: 12,
        diffuseMap: { path: 'crate.tga' },
      },
      { name: 'grass', diffuse: [0.36, 0.46, 0.3], specular: [0.02, 0.02, 0.02], shininess: 4 },
    ],
    nodes: [
      {
        name: 'Scenario',
        children: [
          { name: 'Ground', mesh: ground(8, 4), materials: ['grass'] },
          {
            name: 'House',
            translation: [-1.6, 0.8, 0],
            rotation: [0, 0, 15],
            mesh: house(),
            materials: ['plaster', 'roof tiles'],
          },
          { name: 'Ball', translation: [0.9, -1.4, 0.55], mesh: ball(0.55), materials: ['red plastic'] },
          {
            name: 'Crate stack',
            translation: [2, 0.9, 0],
            rotation: [0, 0, -20],
            children: [
              { name: 'Crate', translation: [0, 0, 0.4], mesh: boxMesh(0.8, 0.8, 0.8), materials: ['crate'] },
              {
                name: 'Crate on top',
                translation: [0.1, 0, 1.2],
                rotation: [0, 0, 30],
                scale: [0.8, 0.8, 0.8],
                mesh: boxMesh(0.8, 0.8, 0.8),
                materials: ['crate'],
              },
            ],
          },
          {
            name: 'Tree',
            translation: [-0.4, -2.2, 0],
            children: [
              { name: 'Trunk', mesh: cone(0.12, 0.9, 6), materials: ['bark'] },
              { name: 'Crown', translation: [0, 0, 0.5], mesh: cone(0.6, 1.6, 8), materials: ['leaves'] },
            ],
          },
          {
            name: 'Sun',
            translation: [4, -3, 6],
            rotation: [35, 0, 50],
            light: { type: 'directional', color: [1, 0.96, 0.88], intensity: 0.8 },
          },
          { name: 'Lamp', translation: [-3, -3, 3], light: { type: 'point', color: [0.9, 0.95, 1], intensity: 0.5 } },
          {
            name: 'Camera',
            translation: [6, -7, 4.5],
            rotation: [65, 0, 40],
            camera: { fov: 40, near: 0.1, far: 100 },
          },
        ],
      },
    ],
  };
}

/**
 * Writes the FBX file and its texture, then the same scene as .valo through the TS bridge
 * (FBXLoader and conversion, as `npx valo convert` does), for the C++ twin.
 */
export async function writeDefaultScene(dir = out): Promise<void> {
  mkdirSync(dir, { recursive: true });
  const fbx = buildFBX(defaultScene());
  const tga = crateTGA();
  writeFileSync(`${dir}/valo-default.fbx`, fbx);
  writeFileSync(`${dir}/crate.tga`, tga);
  const { scene } = await loadInProcess(
    [
      { name: 'valo-default.fbx', data: fbx },
      { name: 'crate.tga', data: tga },
    ],
    { imageDecoder: decodeImageNode },
  );
  writeFileSync(`${dir}/valo-default.valo`, new Uint8Array(writeValo(scene, { source: 'valo-default.fbx' })));
}

export { crateTGA };

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await writeDefaultScene();
  console.log(`wrote ${out}valo-default.fbx, crate.tga and valo-default.valo`);
}

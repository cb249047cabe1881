// FBX 5.x and older (src/fbx/legacy.ts), given the 6.x structure and then upgraded to 7.x.
// The fixture is written here, in the layout of the FBX SDK's 5.x writers: models at the top
// level naming their children, geometry, materials and skin links inside the Model, the
// static transform as each channel's default, and normals and UVs in their old forms.
import { describe, expect, test } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { loadFBX } from '../../src/fbx/index';
import { loadMutants } from './mutants';
import { readFBXTree } from '../../src/fbx/fbx-tree';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';

const channel = (name: string, x: number, y: number, z: number) => `
			Channel: "${name}" {
				Channel: "X" {
					Default: ${x}
				}
				Channel: "Y" {
					Default: ${y}
				}
				Channel: "Z" {
					Default: ${z}
				}
			}`;

/** A root with a quad moved up Z and turned about Z with a red phong material, and a flag that a bone skins. */
function fbx50(): string {
  return `; FBX 5.0.0 project file
FBXHeaderExtension:  {
	FBXHeaderVersion: 1000
	FBXVersion: 5000
}
Creator: "valo's own 5.0 fixture"
Model: "Root" {
	Version: 194
	Type: "Null"
	Channel: "Transform" {${channel('T', 0, 0, 0)}${channel('R', 0, 0, 0)}${channel('S', 1, 1, 1)}
	}
	Children: "Quad", "Flag", "Bone"
}
Model: "Quad" {
	Version: 194
	Material: "Material::red" {
		Version: 100
		ShadingModel: "phong"
		Diffuse: 1,0,0
		Specular: 0,0,0
		Shininess: 8
		Alpha: 1
	}
	GeometryVersion: 123
	Vertices: -1,-1,0,1,-1,0,1,1,0,-1,1,0
	Normals: 0,0,1,0,0,1,0,0,1,0,0,1
	MaterialAssignation: "AllSame"
	Materials: 0
	PolygonVertexIndex: 0,1,2,-4
	GeometryUVInfo:  {
		Version: 240
		MappingInformationType: "ByPolygon"
		TextureUV: 0,0,1,0,1,1,0,1
		TextureUVVerticeIndex: 0,1,2,3
	}
	Channel: "Transform" {${channel('T', 0, 0, 2)}${channel('R', 0, 0, 90)}${channel('S', 1, 1, 1)}
	}
}
Model: "Flag" {
	Version: 194
	Vertices: -1,-1,0,1,-1,0,1,1,0,-1,1,0
	PolygonVertexIndex: 0,1,2,-4
	Link: "Bone" {
		Indexes: 0,1,2,3
		Weights: 1,1,1,1
		Transform: 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1
		TransformLink: 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1
	}
}
Model: "Bone" {
	Version: 194
	Type: "LimbNode"
	Channel: "Transform" {${channel('T', 0, 0, 0)}${channel('R', 0, 0, 0)}${channel('S', 1, 1, 1)}
	}
}
Takes:  {
	Current: "Take 001"
}
`;
}

/** The quad's corners in the file's own frame (the root's axis conversion undone), rounded. */
function corners(r: Awaited<ReturnType<typeof loadFBX>>): number[][] {
  const f = r.files[0]!;
  const quad = r.scene.find('Quad')!;
  f.root.matrix = mat4.create();
  f.root.updateWorldMatrix();
  const pos = quad.mesh!.geometry.attribute('aPosition')!;
  const out: number[][] = [];
  for (let i = 0; i < pos.length; i += 3) {
    const p = vec3.transformMat4(vec3.create(), [pos[i]!, pos[i + 1]!, pos[i + 2]!], quad.worldMatrix);
    out.push([...p].map((x) => Math.round(x * 1e6) / 1e6 + 0));
  }
  return out.sort((x, y) => x[0]! - y[0]! || x[1]! - y[1]!);
}

describe('FBX 5.x', () => {
  test('an ASCII 5.0 file loads: hierarchy, transform, geometry, UVs, material and skin, and says it was upgraded', async () => {
    const r = await loadFBX([{ name: 'quad.fbx', data: new TextEncoder().encode(fbx50()) }], { decodeImages: false });
    const f = r.files[0]!;
    expect(f.triangles).toBe(4);
    expect(r.diagnostics.entries.find((e) => e.code === 'FBX_UPGRADED')?.message).toMatch(
      /ASCII FBX 5000 upgraded to the FBX 7 structure.*4 models, 2 geometries, 1 materials, 0 textures, 2 deformers/,
    );
    const quad = r.scene.find('Quad')!;
    expect(quad.parent?.name).toBe('Root');
    const m = quad.mesh!;
    expect(m.materials[0]!.name).toBe('red');
    expect(m.materials[0]!.diffuse).toEqual([1, 0, 0]);
    expect(m.materials[0]!.shininess).toBe(8);
    expect(m.geometry.attribute('aUv')).toBeDefined();
    expect(r.scene.find('Flag')!.mesh!.skin?.bones.map((b) => b.name)).toEqual(['Bone']);
    // The corner (1, -1, 0) turned 90° about Z and raised 2 along Z, in the file's own frame.
    const world = corners(r);
    expect(world).toContainEqual([1, 1, 2]);
    expect(world.every((p) => p[2] === 2)).toBe(true);
  });

  test('a binary 5.0 file, with its arrays as lists of values, loads as its ASCII twin does', async () => {
    const tree = readFBXTree(new TextEncoder().encode(fbx50()));
    const scalars = (n: (typeof tree.nodes)[number]): (typeof tree.nodes)[number] => ({
      ...n,
      props: n.props.flatMap((p) => (p instanceof Float64Array ? Array.from(p) : [p])),
      children: n.children.map(scalars),
    });
    const binary = writeFBXBinary(tree.nodes.map(scalars), 3000);
    const [a, b] = await Promise.all([
      loadFBX([{ name: 'a.fbx', data: new TextEncoder().encode(fbx50()) }], { decodeImages: false }),
      loadFBX([{ name: 'b.fbx', data: binary }], { decodeImages: false }),
    ]);
    expect(b.diagnostics.entries.find((e) => e.code === 'FBX_UPGRADED')?.message).toMatch(/binary FBX 3000 upgraded/);
    expect(b.files[0]!.triangles).toBe(a.files[0]!.triangles);
    expect(corners(b)).toEqual(corners(a));
  });

  test('the current take holds the static transform where the model has none (as 5.8 writers put it)', async () => {
    // The Quad's channels moved from the model into the current take.
    const text = fbx50().replace(/(Model: "Quad" \{[\s\S]*?)\tChannel: "Transform" \{([\s\S]*?)\n\t\}\n\}/, '$1}');
    const moved = text.replace(
      'Current: "Take 001"\n',
      `Current: "Take 001"\n\tTake: "Take 001" {\n\t\tModel: "Model::Quad" {\n\t\t\tChannel: "Transform" {${channel('T', 0, 0, 2)}${channel('R', 0, 0, 90)}${channel('S', 1, 1, 1)}\n\t\t\t}\n\t\t}\n\t}\n`,
    );
    expect(text.split('Channel: "Transform"').length).toBe(fbx50().split('Channel: "Transform"').length - 1);
    const r = await loadFBX([{ name: 'q.fbx', data: new TextEncoder().encode(moved) }], { decodeImages: false });
    expect(corners(r)).toContainEqual([1, 1, 2]);
  });

  test('damaged 5.0 files, ASCII and binary, each load or fail with a typed error', async () => {
    const ascii = new TextEncoder().encode(fbx50());
    const binary = writeFBXBinary(readFBXTree(ascii).nodes, 3000);
    const outcomes = await loadMutants([ascii, binary], 50);
    expect(outcomes.ok + outcomes.typed).toBe(120);
    expect(outcomes.ok).toBeGreaterThan(0);
  });

  test('older than 3.0 is refused with what to do', async () => {
    const old = new TextEncoder().encode('; FBX 2.0.0 project file\nFBXHeaderExtension:  {\n\tFBXVersion: 2000\n}\n');
    await expect(loadFBX([{ name: 'old.fbx', data: old }])).rejects.toMatchObject({ code: 'FBX_VERSION' });
  });
});

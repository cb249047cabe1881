// FBX 6.x files, upgraded to the 7.x structure before FBXLoader reads them (src/fbx/upgrade.ts).
// The fixtures are written here, in the layout the FBX SDK's 6.1 writer uses.
import { describe, expect, test } from 'vitest';
import { loadFBX } from '../../src/fbx/index';
import { loadMutants } from './mutants';
import { readFBXTree } from '../../src/fbx/fbx-tree';
import { writeFBXBinary } from '../../src/fbx/fbx-writer';
import { sampleClip } from '../../src/scene/clip';

const TICKS = 46186158000;

/** A quad with a lambert material, moved along X by a take: linear from 0 to 1 s, cubic after. */
function fbx61(): string {
  const keys = [`0,0,L`, `${TICKS},4,U,s,0,0,n`, `${2 * TICKS},4,C,n`].join(',');
  return `; FBX 6.1.0 project file
FBXHeaderExtension:  {
	FBXHeaderVersion: 1003
	FBXVersion: 6100
	Creator: "valo's own 6.1 fixture"
}
Objects:  {
	Model: "Model::Quad", "Mesh" {
		Version: 232
		Properties60:  {
			Property: "Lcl Translation", "Lcl Translation", "A",0,0,0
			Property: "Lcl Rotation", "Lcl Rotation", "A",0,0,0
			Property: "Lcl Scaling", "Lcl Scaling", "A",1,1,1
		}
		MultiLayer: 0
		Shading: T
		Vertices: -1,-1,0,1,-1,0,1,1,0,-1,1,0
		PolygonVertexIndex: 0,1,2,-4
		GeometryVersion: 124
		LayerElementNormal: 0 {
			Version: 101
			Name: ""
			MappingInformationType: "ByPolygonVertex"
			ReferenceInformationType: "Direct"
			Normals: 0,0,1,0,0,1,0,0,1,0,0,1
		}
		LayerElementMaterial: 0 {
			Version: 101
			Name: ""
			MappingInformationType: "AllSame"
			ReferenceInformationType: "IndexToDirect"
			Materials: 0
		}
		Layer: 0 {
			Version: 100
			LayerElement:  {
				Type: "LayerElementNormal"
				TypedIndex: 0
			}
			LayerElement:  {
				Type: "LayerElementMaterial"
				TypedIndex: 0
			}
		}
	}
	Model: "Model::Producer Perspective", "Camera" {
		Version: 232
		Properties60:  {
			Property: "FieldOfView", "FieldOfView", "A",40
		}
	}
	Material: "Material::red", "" {
		Version: 102
		ShadingModel: "lambert"
		Properties60:  {
			Property: "DiffuseColor", "Color", "A",1,0,0
			Property: "DiffuseFactor", "Number", "A",1
		}
	}
	GlobalSettings:  {
		Version: 1000
		Properties60:  {
			Property: "UpAxis", "int", "",1
			Property: "UpAxisSign", "int", "",1
			Property: "UnitScaleFactor", "double", "",1
		}
	}
}
Connections:  {
	Connect: "OO", "Model::Quad", "Model::Scene"
	Connect: "OO", "Material::red", "Model::Quad"
}
Takes:  {
	Current: "Slide"
	Take: "Slide" {
		LocalTime: 0,${2 * TICKS}
		ReferenceTime: 0,${2 * TICKS}
		Model: "Model::Quad" {
			Version: 1.1
			Channel: "Transform" {
				Channel: "T" {
					Channel: "X" {
						Default: 0
						KeyVer: 4005
						KeyCount: 3
						Key: ${keys}
					}
					Channel: "Y" {
						Default: 0
					}
					Channel: "Z" {
						Default: 0
					}
				}
			}
		}
	}
}
`;
}

describe('FBX 6.x', () => {
  test('an ASCII 6.1 file loads through the upgrade: its mesh, material and take, and says it was upgraded', async () => {
    const r = await loadFBX([{ name: 'quad.fbx', data: new TextEncoder().encode(fbx61()) }], { decodeImages: false });
    expect(r.files[0]!.triangles).toBe(2);
    expect(r.diagnostics.entries.find((e) => e.code === 'FBX_UPGRADED')?.message).toMatch(
      /ASCII FBX 6100 upgraded to the FBX 7 structure.*1 models, 1 geometries, 1 materials.*1 take/,
    );
    // The application's own Producer camera, which no connection names, is not part of the scene.
    expect(r.scene.find('Producer Perspective')).toBeUndefined();
    const quad = r.scene.find('Quad')!;
    expect(quad.mesh!.materials[0]!.diffuse).toEqual([1, 0, 0]);
    // The take is a clip: linear to x = 4 at 1 s, then held.
    const clip = r.scene.clips.find((c) => c.name === 'Slide')!;
    expect(clip.duration).toBeCloseTo(2, 6);
    const x = (t: number) => {
      const pose = sampleClip(clip, t);
      const i = clip.transforms.findIndex((tr) => tr.node === quad);
      return pose.trs[i * 9]!;
    };
    expect(x(0.5)).toBeCloseTo(2, 5);
    expect(x(1)).toBeCloseTo(4, 5);
    expect(x(1.5)).toBeCloseTo(4, 5);
  });

  test('a binary 6.1 file, with its arrays stored as lists of values, loads as its ASCII twin does', async () => {
    // The ASCII tree written as binary 6100 as 6.1 writers wrote it: arrays as lists of values, names as name\0\x01Class.
    const tree = readFBXTree(new TextEncoder().encode(fbx61()));
    const scalars = (n: (typeof tree.nodes)[number]): (typeof tree.nodes)[number] => ({
      ...n,
      props: n.props.flatMap((p) =>
        p instanceof Float64Array
          ? Array.from(p)
          : typeof p === 'string' && /^\w+::/.test(p)
            ? [`${p.slice(p.indexOf('::') + 2)}\u0000\u0001${p.slice(0, p.indexOf('::'))}`]
            : [p],
      ),
      children: n.children.map(scalars),
    });
    const binary = writeFBXBinary(tree.nodes.map(scalars), 6100);
    const [a, b] = await Promise.all([
      loadFBX([{ name: 'a.fbx', data: new TextEncoder().encode(fbx61()) }], { decodeImages: false }),
      loadFBX([{ name: 'b.fbx', data: binary }], { decodeImages: false }),
    ]);
    expect(b.files[0]!.triangles).toBe(a.files[0]!.triangles);
    expect(b.scene.bounds()).toEqual(a.scene.bounds());
    expect(b.scene.clips.map((c) => [c.name, c.duration])).toEqual(a.scene.clips.map((c) => [c.name, c.duration]));
  });

  test('damaged 6.1 files, ASCII and binary, each load or fail with a typed error', async () => {
    const ascii = new TextEncoder().encode(fbx61());
    const binary = writeFBXBinary(readFBXTree(ascii).nodes, 6100);
    const outcomes = await loadMutants([ascii, binary], 61);
    expect(outcomes.ok + outcomes.typed).toBe(120);
    expect(outcomes.ok).toBeGreaterThan(0);
  });

  test('older than 3.0 is refused with what to do', async () => {
    const old = new TextEncoder().encode('; FBX 2.0.0 project file\nFBXHeaderExtension:  {\n\tFBXVersion: 2000\n}\n');
    await expect(loadFBX([{ name: 'old.fbx', data: old }])).rejects.toMatchObject({ code: 'FBX_VERSION' });
  });
});

import type { FBXNode, FBXValue } from './fbx-tree.js';
import { writeFBXBinary } from './fbx-writer.js';

/**
 * valo's own small FBX writer for scenes it generates: the default scene, test fixtures and
 * benchmark scenes. It writes binary FBX 7.4 the way the FBX SDK lays it out, with
 * per-polygon-vertex normals and UVs, per-polygon materials, Phong materials, textures
 * (by file name or embedded), lights and cameras.
 */

export interface BuildMesh {
  /** x, y, z per control point. */
  positions: number[];
  /** Control-point indices of each polygon (3 or more). */
  polygons: number[][];
  /** One x, y, z per polygon corner, in polygon order; omit for none. */
  normals?: number[];
  /** One u, v per polygon corner; omit for none. */
  uvs?: number[];
  /** One r, g, b, a per polygon corner. */
  colors?: number[];
  /** A material index (into the node's materials) per polygon. */
  materialIndices?: number[];
}

export interface BuildMaterial {
  name: string;
  diffuse: [number, number, number];
  specular?: [number, number, number];
  shininess?: number;
  emissive?: [number, number, number];
  opacity?: number;
  lambert?: boolean;
  /** A diffuse texture: the path written in the file, and its bytes if embedded. */
  diffuseMap?: { path: string; embedded?: Uint8Array };
}

export interface BuildNode {
  name: string;
  translation?: [number, number, number];
  /** Euler XYZ in degrees. */
  rotation?: [number, number, number];
  scale?: [number, number, number];
  mesh?: BuildMesh;
  /** Material names, in the order the mesh's material indices count them. */
  materials?: string[];
  light?: { type: 'point' | 'directional' | 'spot'; color: [number, number, number]; intensity: number };
  camera?: { fov: number; near?: number; far?: number };
  children?: BuildNode[];
}

export interface BuildScene {
  upAxis?: 'y' | 'z';
  /** Centimetres per unit. */
  unitScale?: number;
  creator?: string;
  materials?: BuildMaterial[];
  nodes: BuildNode[];
}

const n = (name: string, props: FBXValue[] = [], children: FBXNode[] = [], types?: string): FBXNode =>
  types ? { name, props, children, types } : { name, props, children };
/** A Properties70 entry; integer-typed properties are written as I, the rest as D. */
const P = (name: string, type: string, label: string, flags: string, ...values: FBXValue[]): FBXNode => {
  const integer = type === 'int' || type === 'enum' || type === 'bool';
  return n(
    'P',
    [name, type, label, flags, ...values],
    [],
    'SSSS' + values.map((v) => (typeof v === 'string' ? 'S' : integer ? 'I' : 'D')).join(''),
  );
};
const P3 = (name: string, type: string, v: [number, number, number], flags = 'A') =>
  P(name, type, '', flags, v[0], v[1], v[2]);
const objName = (name: string, cls: string) => `${name}\u0000\u0001${cls}`;

export function buildFBX(scene: BuildScene): Uint8Array<ArrayBuffer> {
  let nextId = 1000n;
  const id = () => nextId++;
  const objects: FBXNode[] = [];
  const connections: FBXNode[] = [];
  const OO = (child: bigint, parent: bigint) => connections.push(n('C', ['OO', child, parent], [], 'SLL'));
  const OP = (child: bigint, parent: bigint, prop: string) =>
    connections.push(n('C', ['OP', child, parent, prop], [], 'SLLS'));

  const materialIds = new Map<string, bigint>();
  for (const m of scene.materials ?? []) {
    const mid = id();
    materialIds.set(m.name, mid);
    objects.push(
      n(
        'Material',
        [mid, objName(m.name, 'Material'), ''],
        [
          n('Version', [102], [], 'I'),
          n('ShadingModel', [m.lambert ? 'lambert' : 'phong'], [], 'S'),
          n('MultiLayer', [0], [], 'I'),
          n(
            'Properties70',
            [],
            [
              P3('DiffuseColor', 'Color', m.diffuse),
              P('DiffuseFactor', 'Number', '', 'A', 1),
              P3('AmbientColor', 'Color', m.diffuse),
              ...(m.lambert
                ? []
                : [
                    P3('SpecularColor', 'Color', m.specular ?? [0.5, 0.5, 0.5]),
                    P('SpecularFactor', 'Number', '', 'A', 1),
                    P('Shininess', 'Number', '', 'A', m.shininess ?? 32),
                    P('ShininessExponent', 'Number', '', 'A', m.shininess ?? 32),
                  ]),
              P3('EmissiveColor', 'Color', m.emissive ?? [0, 0, 0]),
              P('EmissiveFactor', 'Number', '', 'A', 1),
              P('Opacity', 'Number', '', 'A', m.opacity ?? 1),
              P('TransparencyFactor', 'Number', '', 'A', 1 - (m.opacity ?? 1)),
            ],
          ),
        ],
      ),
    );
    if (m.diffuseMap) {
      const tid = id();
      const vid = id();
      const file = m.diffuseMap.path;
      objects.push(
        n(
          'Texture',
          [tid, objName(file.split(/[\\/]/).pop()!, 'Texture'), ''],
          [
            n('Type', ['TextureVideoClip'], [], 'S'),
            n('Version', [202], [], 'I'),
            n('TextureName', [objName(file, 'Texture')], [], 'S'),
            n('Media', [objName(file, 'Video')], [], 'S'),
            n('FileName', [file], [], 'S'),
            n('RelativeFilename', [file], [], 'S'),
            n('ModelUVTranslation', [0, 0], [], 'DD'),
            n('ModelUVScaling', [1, 1], [], 'DD'),
            n('Texture_Alpha_Source', ['None'], [], 'S'),
            n('Cropping', [0, 0, 0, 0], [], 'IIII'),
          ],
        ),
      );
      objects.push(
        n(
          'Video',
          [vid, objName(file, 'Video'), 'Clip'],
          [
            n('Type', ['Clip'], [], 'S'),
            n('Properties70', [], [P('Path', 'KString', 'XRefUrl', '', file)]),
            n('UseMipMap', [0], [], 'I'),
            n('Filename', [file], [], 'S'),
            n('RelativeFilename', [file], [], 'S'),
            ...(m.diffuseMap.embedded ? [n('Content', [m.diffuseMap.embedded], [], 'R')] : []),
          ],
        ),
      );
      OO(vid, tid);
      OP(tid, mid, 'DiffuseColor');
    }
  }

  const visit = (node: BuildNode, parent: bigint): void => {
    const mid = id();
    const kind = node.mesh ? 'Mesh' : node.light ? 'Light' : node.camera ? 'Camera' : 'Null';
    objects.push(
      n(
        'Model',
        [mid, objName(node.name, 'Model'), kind],
        [
          n('Version', [232], [], 'I'),
          n(
            'Properties70',
            [],
            [
              P('RotationOrder', 'enum', '', '', 0),
              P('InheritType', 'enum', '', '', 1),
              P3('Lcl Translation', 'Lcl Translation', node.translation ?? [0, 0, 0]),
              P3('Lcl Rotation', 'Lcl Rotation', node.rotation ?? [0, 0, 0]),
              P3('Lcl Scaling', 'Lcl Scaling', node.scale ?? [1, 1, 1]),
            ],
          ),
          n('Shading', [true], [], 'C'),
          n('Culling', ['CullingOff'], [], 'S'),
        ],
      ),
    );
    OO(mid, parent);
    if (node.mesh) {
      const gid = id();
      objects.push(geometry(gid, node.name, node.mesh));
      OO(gid, mid);
      for (const name of node.materials ?? []) {
        const matId = materialIds.get(name);
        if (matId === undefined) throw new Error(`buildFBX: node ${node.name} uses unknown material ${name}`);
        OO(matId, mid);
      }
    }
    if (node.light) {
      const aid = id();
      const type = { point: 0, directional: 1, spot: 2 }[node.light.type];
      objects.push(
        n(
          'NodeAttribute',
          [aid, objName(node.name, 'NodeAttribute'), 'Light'],
          [
            n(
              'Properties70',
              [],
              [
                P('LightType', 'enum', '', '', type),
                P3('Color', 'Color', node.light.color),
                P('Intensity', 'Number', '', 'A', node.light.intensity * 100),
                P('CastShadows', 'bool', '', '', 0),
              ],
            ),
            n('TypeFlags', ['Light'], [], 'S'),
            n('GeometryVersion', [124], [], 'I'),
          ],
        ),
      );
      OO(aid, mid);
    }
    if (node.camera) {
      const aid = id();
      objects.push(
        n(
          'NodeAttribute',
          [aid, objName(node.name, 'NodeAttribute'), 'Camera'],
          [
            n(
              'Properties70',
              [],
              [
                P('FieldOfView', 'FieldOfView', '', 'A', node.camera.fov),
                P('NearPlane', 'double', 'Number', '', node.camera.near ?? 1),
                P('FarPlane', 'double', 'Number', '', node.camera.far ?? 10000),
                P('AspectWidth', 'double', 'Number', '', 16),
                P('AspectHeight', 'double', 'Number', '', 9),
              ],
            ),
            n('TypeFlags', ['Camera'], [], 'S'),
            n('GeometryVersion', [124], [], 'I'),
          ],
        ),
      );
      OO(aid, mid);
    }
    for (const c of node.children ?? []) visit(c, mid);
  };
  for (const node of scene.nodes) visit(node, 0n);

  const z = scene.upAxis === 'z';
  const nodes: FBXNode[] = [
    n(
      'FBXHeaderExtension',
      [],
      [
        n('FBXHeaderVersion', [1003], [], 'I'),
        n('FBXVersion', [7400], [], 'I'),
        n('Creator', [scene.creator ?? 'valo fbx-build'], [], 'S'),
      ],
    ),
    n(
      'GlobalSettings',
      [],
      [
        n('Version', [1000], [], 'I'),
        n(
          'Properties70',
          [],
          [
            P('UpAxis', 'int', 'Integer', '', z ? 2 : 1),
            P('UpAxisSign', 'int', 'Integer', '', 1),
            P('FrontAxis', 'int', 'Integer', '', z ? 1 : 2),
            P('FrontAxisSign', 'int', 'Integer', '', z ? -1 : 1),
            P('CoordAxis', 'int', 'Integer', '', 0),
            P('CoordAxisSign', 'int', 'Integer', '', 1),
            P('UnitScaleFactor', 'double', 'Number', '', scene.unitScale ?? 1),
          ],
        ),
      ],
    ),
    n('Documents', [], [n('Count', [1], [], 'I')]),
    n('Objects', [], objects),
    n('Connections', [], connections),
  ];
  return writeFBXBinary(nodes, 7400);
}

function geometry(gid: bigint, name: string, m: BuildMesh): FBXNode {
  // The last index of each polygon is stored as -(i + 1).
  const pvi = m.polygons.flatMap((poly) => poly.map((v, k) => (k === poly.length - 1 ? -v - 1 : v)));
  const corners = pvi.length;
  const layers: FBXNode[] = [];
  const layerRefs: FBXNode[] = [];
  /** One layer element and its entry in Layer 0; `index` makes it IndexToDirect (identity). */
  const layer = (
    type: string,
    setName: string,
    mapping: string,
    data: [name: string, value: FBXValue, code: string],
    index?: string,
  ) => {
    const [dataName, value, code] = data;
    // Materials is itself an index array, into the model's materials.
    const reference = index || type === 'LayerElementMaterial' ? 'IndexToDirect' : 'Direct';
    layers.push(
      n(
        type,
        [0],
        [
          n('Version', [101], [], 'I'),
          n('Name', [setName], [], 'S'),
          n('MappingInformationType', [mapping], [], 'S'),
          n('ReferenceInformationType', [reference], [], 'S'),
          n(dataName, [value], [], code),
          ...(index ? [n(index, [Int32Array.from({ length: corners }, (_, i) => i)], [], 'i')] : []),
        ],
        'I',
      ),
    );
    layerRefs.push(n('LayerElement', [], [n('Type', [type], [], 'S'), n('TypedIndex', [0], [], 'I')]));
  };
  const check = (what: string, values: number[], per: number) => {
    if (values.length !== corners * per)
      throw new Error(`buildFBX: ${name} needs ${corners * per} ${what} values, got ${values.length}`);
  };
  if (m.normals) {
    check('normal', m.normals, 3);
    layer('LayerElementNormal', '', 'ByPolygonVertex', ['Normals', Float64Array.from(m.normals), 'd']);
  }
  if (m.uvs) {
    check('UV', m.uvs, 2);
    layer('LayerElementUV', 'UVMap', 'ByPolygonVertex', ['UV', Float64Array.from(m.uvs), 'd'], 'UVIndex');
  }
  if (m.colors) {
    check('colour', m.colors, 4);
    layer('LayerElementColor', 'Col', 'ByPolygonVertex', ['Colors', Float64Array.from(m.colors), 'd'], 'ColorIndex');
  }
  layer('LayerElementMaterial', '', m.materialIndices ? 'ByPolygon' : 'AllSame', [
    'Materials',
    Int32Array.from(m.materialIndices ?? [0]),
    'i',
  ]);
  return n(
    'Geometry',
    [gid, objName(name, 'Geometry'), 'Mesh'],
    [
      n('Vertices', [Float64Array.from(m.positions)], [], 'd'),
      n('PolygonVertexIndex', [Int32Array.from(pvi)], [], 'i'),
      n('GeometryVersion', [124], [], 'I'),
      ...layers,
      n('Layer', [0], [n('Version', [100], [], 'I'), ...layerRefs], 'I'),
    ],
    'LSS',
  );
}

/** A box as FBX polygons: 6 quads, hard edges (a normal per corner), UVs per face. */
export function boxMesh(w = 1, h = 1, d = 1): BuildMesh {
  const x = w / 2,
    y = h / 2,
    z = d / 2;
  const positions = [-x, -y, z, x, -y, z, x, y, z, -x, y, z, -x, -y, -z, x, -y, -z, x, y, -z, -x, y, -z];
  const faces: [number[], [number, number, number]][] = [
    [
      [0, 1, 2, 3],
      [0, 0, 1],
    ],
    [
      [5, 4, 7, 6],
      [0, 0, -1],
    ],
    [
      [1, 5, 6, 2],
      [1, 0, 0],
    ],
    [
      [4, 0, 3, 7],
      [-1, 0, 0],
    ],
    [
      [3, 2, 6, 7],
      [0, 1, 0],
    ],
    [
      [4, 5, 1, 0],
      [0, -1, 0],
    ],
  ];
  return {
    positions,
    polygons: faces.map((f) => f[0]),
    normals: faces.flatMap(([, nn]) => [...nn, ...nn, ...nn, ...nn]),
    uvs: faces.flatMap(() => [0, 0, 1, 0, 1, 1, 0, 1]),
  };
}

// FBX 5.x and older (the FBX SDK's 5.0 to 5.8 writers, whose binary files say version 3000),
// in the 6.x structure upgrade.ts takes on to 7.x. These files have no Objects or Connections:
// models sit at the top level and name their children, a mesh's geometry, materials and skin
// links sit inside its Model, normals are one list, UVs are a GeometryUVInfo block, and the
// static transform is the default of each transform channel. What the tree holds is moved,
// not reinterpreted.
import type { FBXNode, FBXValue } from './fbx-tree.js';

const node = (name: string, props: FBXValue[], children: FBXNode[] = []): FBXNode => ({ name, props, children });

/** A model's own name, from "Model::Box01", binary's "Box01\0\x01Model", or plain "Box01". */
function baseName(v: FBXValue | undefined): string | null {
  if (typeof v !== 'string') return null;
  const bin = v.indexOf('\u0000\u0001');
  if (bin >= 0) return v.slice(0, bin);
  return v.startsWith('Model::') ? v.slice(7) : v;
}

const find = (n: FBXNode, name: string) => n.children.find((c) => c.name === name);

/** A node's values as numbers: one typed array, or a list of scalars. */
function numbers(n: FBXNode | undefined): number[] {
  if (!n) return [];
  if (n.props.length === 1 && ArrayBuffer.isView(n.props[0]))
    return Array.from(n.props[0] as unknown as ArrayLike<number | bigint>, Number);
  return n.props.map(Number);
}

/**
 * The default of a transform channel's axes (`Channel: "Transform" { Channel: "T" { Channel:
 * "X" { Default } } }`): the model's own, else its entry in the current take, where 5.8
 * writers keep it.
 */
function channelDefaults(model: FBXNode, take: FBXNode | undefined, channel: string, fallback: number): number[] {
  const own = (n: FBXNode | undefined) => n?.children.find((c) => c.name === 'Channel' && c.props[0] === 'Transform');
  const transform = own(model) ?? own(take);
  const ch = transform?.children.find((c) => c.name === 'Channel' && c.props[0] === channel);
  return ['X', 'Y', 'Z'].map((axis) => {
    const a = ch?.children.find((c) => c.name === 'Channel' && c.props[0] === axis);
    const d = Number(a ? find(a, 'Default')?.props[0] : fallback);
    return Number.isFinite(d) ? d : fallback;
  });
}

const property = (name: string, type: string, values: FBXValue[]) => node('Property', [name, type, 'A+', ...values]);

/** What the conversion made, for the diagnostics. */
export interface LegacySummary {
  models: number;
}

/**
 * The top-level nodes of a 5.x tree in 6.x form: an `Objects` section with each Model (and its
 * materials and skin as objects of their own), `Connections` from the models' `Children`
 * lists, and the header, settings and `Takes` as they are (5.x takes are already 6.x's).
 */
export function legacyTree(nodes: readonly FBXNode[]): { nodes: FBXNode[]; summary: LegacySummary } {
  const objects: FBXNode[] = [];
  const connections: FBXNode[] = [];
  const models = nodes.filter((n) => n.name === 'Model' && baseName(n.props[0]));
  const names = new Set(models.map((m) => baseName(m.props[0])!));
  const parented = new Set<string>();
  const materials = new Map<string, string>();
  // Each model's entry in the current take (else the first).
  const takes = nodes.find((n) => n.name === 'Takes');
  const current = takes && find(takes, 'Current')?.props[0];
  const allTakes = takes?.children.filter((c) => c.name === 'Take') ?? [];
  const take = allTakes.find((t) => t.props[0] === current) ?? allTakes[0];
  const inTake = new Map<string, FBXNode>();
  for (const e of take?.children ?? []) {
    const n = e.name === 'Model' ? baseName(e.props[0]) : null;
    if (n && !inTake.has(n)) inTake.set(n, e);
  }

  for (const m of models) {
    const name = baseName(m.props[0])!;
    for (const c of m.children.filter((x) => x.name === 'Children'))
      for (const v of c.props) {
        const child = baseName(v);
        if (child && names.has(child) && child !== name && !parented.has(child)) {
          parented.add(child);
          connections.push(node('Connect', ['OO', `Model::${child}`, `Model::${name}`]));
        }
      }
  }

  for (const m of models) {
    const name = baseName(m.props[0])!;
    const vertices = find(m, 'Vertices');
    const index = find(m, 'PolygonVertexIndex');
    const type = String(find(m, 'Type')?.props[0] ?? (vertices ? 'Mesh' : 'Null'));
    const p60 = node(
      'Properties60',
      [],
      [
        property('Lcl Translation', 'Lcl Translation', channelDefaults(m, inTake.get(name), 'T', 0)),
        property('Lcl Rotation', 'Lcl Rotation', channelDefaults(m, inTake.get(name), 'R', 0)),
        property('Lcl Scaling', 'Lcl Scaling', channelDefaults(m, inTake.get(name), 'S', 1)),
      ],
    );
    const children: FBXNode[] = [p60, node('Version', [232])];
    if (vertices && index) {
      children.push(node('Vertices', vertices.props), node('PolygonVertexIndex', index.props));
      const controlPoints = numbers(vertices).length / 3;
      const corners = numbers(index).length;
      const normals = find(m, 'Normals');
      const n = numbers(normals).length / 3;
      // One list: by control point or by polygon corner, as its length says.
      if (normals && (n === controlPoints || n === corners))
        children.push(
          node(
            'LayerElementNormal',
            [0],
            [
              node('Version', [101]),
              node('Name', ['']),
              node('MappingInformationType', [n === corners && n !== controlPoints ? 'ByPolygonVertex' : 'ByVertice']),
              node('ReferenceInformationType', ['Direct']),
              node('Normals', normals.props),
            ],
          ),
        );
      const uv = find(m, 'GeometryUVInfo');
      const uvs = uv && find(uv, 'TextureUV');
      const uvIndex = uv && find(uv, 'TextureUVVerticeIndex');
      if (uvs) {
        // 5.x's "ByPolygon" UVs are indexed per polygon corner.
        const mapping = String(find(uv!, 'MappingInformationType')?.props[0] ?? 'ByPolygon');
        const perCorner = mapping === 'ByPolygon' || mapping === 'ByPolygonVertex';
        children.push(
          node(
            'LayerElementUV',
            [0],
            [
              node('Version', [101]),
              node('Name', ['UVChannel_1']),
              node('MappingInformationType', [perCorner ? 'ByPolygonVertex' : 'ByVertice']),
              node('ReferenceInformationType', [uvIndex ? 'IndexToDirect' : 'Direct']),
              node('UV', uvs.props),
              ...(uvIndex ? [node('UVIndex', uvIndex.props)] : []),
            ],
          ),
        );
      }
      // Materials: the model's own, in order; per polygon where it says so.
      const own = m.children.filter((c) => c.name === 'Material');
      own.forEach((mat, i) => {
        const matName = `Material::${String(mat.props[0] ?? `${name} ${i}`).replace(/^Material::/, '')}`;
        if (!materials.has(matName)) {
          materials.set(matName, matName);
          const colour = (key: string) => numbers(find(mat, key)).slice(0, 3);
          const p = [
            property('ShadingModel', 'KString', [String(find(mat, 'ShadingModel')?.props[0] ?? 'phong')]),
            ...(['Ambient', 'Diffuse', 'Specular', 'Emissive'] as const)
              .filter((k) => colour(k).length === 3)
              .map((k) => property(`${k}Color`, 'ColorRGB', colour(k))),
            ...(find(mat, 'Shininess')
              ? [property('Shininess', 'double', [Number(find(mat, 'Shininess')!.props[0])])]
              : []),
            ...(find(mat, 'Alpha') ? [property('Opacity', 'double', [Number(find(mat, 'Alpha')!.props[0])])] : []),
          ];
          objects.push(
            node(
              'Material',
              [matName, ''],
              [
                node('Version', [102]),
                node('ShadingModel', [String(find(mat, 'ShadingModel')?.props[0] ?? 'phong')]),
                node('Properties60', [], p),
              ],
            ),
          );
        }
        connections.push(node('Connect', ['OO', matName, `Model::${name}`]));
      });
      const assignation = String(find(m, 'MaterialAssignation')?.props[0] ?? 'AllSame');
      const indices = find(m, 'Materials');
      if (own.length && indices)
        children.push(
          node(
            'LayerElementMaterial',
            [0],
            [
              node('Version', [101]),
              node('Name', ['']),
              node('MappingInformationType', [assignation === 'AllSame' ? 'AllSame' : 'ByPolygon']),
              node('ReferenceInformationType', ['IndexToDirect']),
              node('Materials', indices.props),
            ],
          ),
        );
      // Skin links: a skin deformer, and a cluster per linked bone.
      const links = m.children.filter((c) => c.name === 'Link' && baseName(c.props[0]));
      if (links.length) {
        const skin = `Deformer::Skin ${name}`;
        objects.push(node('Deformer', [skin, 'Skin'], [node('Version', [100]), node('Link_DeformAcuracy', [50])]));
        connections.push(node('Connect', ['OO', skin, `Model::${name}`]));
        for (const l of links) {
          const bone = baseName(l.props[0])!;
          if (!names.has(bone)) continue;
          const cluster = `SubDeformer::Cluster ${name} ${bone}`;
          objects.push(
            node(
              'Deformer',
              [cluster, 'Cluster'],
              [
                node('Version', [100]),
                ...l.children.filter((c) => /^(Indexes|Weights|Transform|TransformLink)$/.test(c.name)),
              ],
            ),
          );
          connections.push(node('Connect', ['OO', cluster, skin]), node('Connect', ['OO', `Model::${bone}`, cluster]));
        }
      }
    }
    objects.push(node('Model', [`Model::${name}`, type === 'Null' && vertices ? 'Mesh' : type], children));
    if (!parented.has(name)) connections.push(node('Connect', ['OO', `Model::${name}`, 'Model::Scene']));
  }

  const out: FBXNode[] = [];
  for (const n of nodes)
    if (n.name === 'FBXHeaderExtension' || n.name === 'Creator' || n.name === 'CreationTime') out.push(n);
  out.push(node('Objects', [], objects), node('Connections', [], connections));
  if (takes) out.push(takes);
  return { nodes: out, summary: { models: models.length } };
}

// FBX 6.x, in the 7.x structure FBXLoader reads: objects get numeric ids in place of
// their names, connections go by id, a mesh's geometry leaves its Model for a Geometry object
// of its own, a light's and a camera's settings go to a NodeAttribute, a skin connects to the
// geometry rather than the model, and Properties60 become Properties70. What the tree holds
// is moved, not reinterpreted: the bridge then reads it as it reads any 7.x file.
import type { FBXNode, FBXValue } from './fbx-tree.js';

/** What the upgrade made, for the diagnostics. */
export interface UpgradeSummary {
  models: number;
  geometries: number;
  materials: number;
  textures: number;
  deformers: number;
  /** Takes that animate models, as animation stacks. */
  takes: number;
}

/** Nodes whose values are one array in 7.x, and a list of scalars (or one array) in 6.x. */
const ARRAYS = new Set([
  'Vertices',
  'PolygonVertexIndex',
  'Edges',
  'Normals',
  'NormalsW',
  'NormalsIndex',
  'Binormals',
  'BinormalsW',
  'BinormalsIndex',
  'Tangents',
  'TangentsW',
  'TangentsIndex',
  'UV',
  'UVIndex',
  'Colors',
  'ColorIndex',
  'Materials',
  'TextureId',
  'Smoothing',
  'Visibility',
  'Indexes',
  'Weights',
  'Transform',
  'TransformLink',
  'Matrix',
  'KnotVector',
  'KnotVectorU',
  'KnotVectorV',
  'Points',
  'MultiplicityU',
  'MultiplicityV',
  'EdgeCrease',
  'VertexCrease',
]);

/** 6.x light settings by their 7.x names. */
const LIGHT_NAMES: Record<string, string> = { HotSpot: 'InnerAngle', 'Cone angle': 'OuterAngle' };

const node = (name: string, props: FBXValue[], children: FBXNode[] = []): FBXNode => ({ name, props, children });

/** "Model::pCube1" from either form a 6.x file stores: that, or binary's "pCube1\0\x01Model". */
function objectName(v: FBXValue | undefined): string | null {
  if (typeof v !== 'string') return null;
  const bin = v.indexOf('\u0000\u0001');
  return bin >= 0 ? `${v.slice(bin + 2)}::${v.slice(0, bin)}` : v;
}

function asArray(n: FBXNode): FBXNode {
  if (n.props.length === 1 && ArrayBuffer.isView(n.props[0])) return { name: n.name, props: n.props, children: [] };
  // A plain loop: Float64Array.from with a map goes through the iterator, several times slower on long lists.
  const props = n.props;
  const a = new Float64Array(props.length);
  for (let i = 0; i < props.length; i++) {
    const x = props[i];
    a[i] = typeof x === 'number' ? x : Number(x);
  }
  return node(n.name, [a]);
}

/** A node with its array values as arrays, recursively (layer elements hold them one level down). */
function arrays(n: FBXNode): FBXNode {
  if (ARRAYS.has(n.name) && n.children.length === 0) return asArray(n);
  return { name: n.name, props: n.props, children: n.children.map(arrays) };
}

/** Properties60 → Properties70: `Property: name, type, flags, values…` → `P: name, type, "", flags, values…`. */
function properties70(p60: FBXNode | undefined, rename: Record<string, string> = {}): FBXNode {
  const out: FBXNode[] = [];
  for (const p of p60?.children ?? []) {
    if (p.name !== 'Property' || typeof p.props[0] !== 'string') continue;
    const v = p.props;
    const name = v[0] as string;
    const type = v[1];
    const flags = v[2];
    const props: FBXValue[] = [
      Object.hasOwn(rename, name) ? rename[name]! : name,
      typeof type === 'string' ? type : '',
      '',
      typeof flags === 'string' ? flags : '',
    ];
    for (let i = 3; i < v.length; i++) props.push(v[i]!);
    out.push(node('P', props));
  }
  return node('Properties70', [], out);
}

/** What a 6.x mesh Model holds that 7.x keeps on its Geometry: the mesh, its layers and its subdivision settings. */
const GEOMETRY_CHILDREN =
  /^(Vertices|PolygonVertexIndex|Edges|GeometryVersion|LayerElement\w+|Layer|Shape|Smoothness|PreviewDivisionLevels|RenderDivisionLevels|DisplaySubdivisions|BoundaryRule|PreserveBorders|PreserveHardEdges|PropagateEdgeHardness)$/;

/**
 * The top-level nodes of a 6.x tree in 7.x form. Objects without a name are dropped; so are
 * connections to names no object has. `Takes` are left out (UpgradeSummary.takes).
 */
export function upgradeTree(nodes: readonly FBXNode[]): { nodes: FBXNode[]; summary: UpgradeSummary } {
  const summary: UpgradeSummary = { models: 0, geometries: 0, materials: 0, textures: 0, deformers: 0, takes: 0 };
  const objects6 = nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const ids = new Map<string, bigint>([['Model::Scene', 0n]]);
  let next = 1_000_000n;
  const idOf = (name: string) => {
    let id = ids.get(name);
    if (id === undefined) ids.set(name, (id = next++));
    return id;
  };
  const objects: FBXNode[] = [];
  const connections: FBXNode[] = [];
  /** A model's geometry, for the skins that 6.x connects to the model. */
  const geometryOf = new Map<string, bigint>();
  let globalSettings: FBXNode | undefined;

  // Names the connections use: a camera no connection names is one of the FBX SDK's
  // "Producer" views (and its CameraSwitcher), which are the application's, not the scene's.
  const connected = new Set<string>();
  for (const c of nodes.find((n) => n.name === 'Connections')?.children ?? [])
    for (const v of c.props.slice(1, 3)) {
      const n = objectName(v);
      if (n) connected.add(n);
    }

  for (const o of objects6) {
    if (o.name === 'GlobalSettings') {
      globalSettings = node(
        'GlobalSettings',
        [],
        [
          ...o.children.filter((c) => c.name !== 'Properties60'),
          properties70(o.children.find((c) => c.name === 'Properties60')),
        ],
      );
      continue;
    }
    const name = objectName(o.props[0]);
    if (!name) continue;
    const kind = typeof o.props[1] === 'string' ? o.props[1] : '';
    const p60 = o.children.find((c) => c.name === 'Properties60');
    const rest = o.children.filter((c) => c.name !== 'Properties60');
    if (o.name === 'Model') {
      if ((kind === 'Camera' || kind === 'CameraSwitcher') && !connected.has(name)) continue;
      summary.models++;
      const id = idOf(name);
      const base = name.slice(name.indexOf('::') + 2);
      const type = kind === 'Limb' ? 'LimbNode' : kind;
      const own = rest.filter((c) => !GEOMETRY_CHILDREN.test(c.name) && c.name !== 'NodeAttributeName');
      if (kind === 'Light' || kind === 'Camera') {
        // 6.x keeps a light's and a camera's settings on the model; 7.x on a NodeAttribute.
        const aid = idOf(`NodeAttribute::${base}`);
        const attr = node(
          'NodeAttribute',
          [aid, `NodeAttribute::${base}`, kind],
          [
            properties70(p60, kind === 'Light' ? LIGHT_NAMES : {}),
            ...own.filter((c) => kind === 'Camera' && /^(Position|Up|LookAt|TypeFlags)$/.test(c.name)),
          ],
        );
        if (kind === 'Light') attr.children.push(node('TypeFlags', ['Light']));
        objects.push(attr);
        connections.push(node('C', ['OO', aid, id]));
      }
      objects.push(node('Model', [id, name, type], [properties70(p60), ...own.map(arrays)]));
      const geometry = rest.filter((c) => GEOMETRY_CHILDREN.test(c.name));
      if (kind === 'Mesh' && geometry.some((c) => c.name === 'Vertices')) {
        summary.geometries++;
        const gid = idOf(`Geometry::${base}`);
        geometryOf.set(name, gid);
        objects.push(node('Geometry', [gid, `Geometry::${base}`, 'Mesh'], geometry.map(arrays)));
        connections.push(node('C', ['OO', gid, id]));
      }
      continue;
    }
    if (/^(Material|Texture|Video|Deformer|Pose|Geometry|NodeAttribute)$/.test(o.name)) {
      // Later 6.1 writers (FBX SDK 2019) give NURBS and attributes objects of their own, as 7.x does.
      if (o.name === 'Geometry') summary.geometries++;
      if (o.name === 'Material') summary.materials++;
      if (o.name === 'Texture') summary.textures++;
      if (o.name === 'Deformer') summary.deformers++;
      const id = idOf(name);
      const children = rest
        .filter((c) => c.name !== 'NodeAttributeName')
        .map((c) => {
          if (o.name !== 'Pose' || c.name !== 'PoseNode') return arrays(c);
          // A bind pose names its nodes; 7.x numbers them.
          return node(
            'PoseNode',
            [],
            c.children.map((pc) => {
              const target = pc.name === 'Node' ? objectName(pc.props[0]) : null;
              return target ? node('Node', [idOf(target)]) : arrays(pc);
            }),
          );
        });
      objects.push(
        node(o.name, [id, name, o.name === 'Texture' ? '' : kind], [...(p60 ? [properties70(p60)] : []), ...children]),
      );
    }
  }

  const known = new Set(objects.map((o) => o.props[0] as bigint));
  known.add(0n);
  for (const c of nodes.find((n) => n.name === 'Connections')?.children ?? []) {
    if (c.name !== 'Connect') continue;
    const [type, from, to, prop] = c.props;
    const a = objectName(from);
    let b = objectName(to);
    if (!a || !b || !ids.has(a) || !ids.has(b)) continue;
    // 6.x connects a skin to its model; FBXLoader looks for it on the geometry.
    if (a.startsWith('Deformer::') && geometryOf.has(b)) b = `Geometry::${b.slice(b.indexOf('::') + 2)}`;
    const ia = ids.get(a)!;
    const ib = ids.get(b)!;
    if (!known.has(ia) || !known.has(ib)) continue;
    connections.push(node('C', typeof prop === 'string' ? [type ?? 'OP', ia, ib, prop] : [type ?? 'OO', ia, ib]));
  }
  for (const take of nodes.find((n) => n.name === 'Takes')?.children ?? [])
    if (take.name === 'Take' && upgradeTake(take, ids, idOf, objects, connections)) summary.takes++;

  const header = nodes.find((n) => n.name === 'FBXHeaderExtension');
  const out: FBXNode[] = [];
  if (header) out.push(header);
  for (const n of nodes) if (n.name === 'Creator' || n.name === 'Document' || n.name === 'Documents') out.push(n);
  if (globalSettings) out.push(globalSettings);
  out.push(node('Objects', [], objects), node('Connections', [], connections));
  return { nodes: out, summary };
}

const TICKS_PER_SECOND = 46186158000;
const KEY_CONSTANT = 0x2;
const KEY_LINEAR = 0x4;
const KEY_CUBIC = 0x8;
/** A cubic key's tangents as given (7.x "user" tangents): the slopes stand in KeyAttrDataFloat. */
const TANGENT_USER = 0x400;
const CHANNELS: Record<string, string> = { T: 'Lcl Translation', R: 'Lcl Rotation', S: 'Lcl Scaling' };

/** A 6.x `Key:` list as numbers: bare characters (ASCII) and the doubles binary files store them as alike. */
function keyData(n: FBXNode): number[] {
  const out: number[] = [];
  for (const v of n.props) {
    if (ArrayBuffer.isView(v)) {
      const a = v as unknown as ArrayLike<number | bigint>;
      for (let i = 0; i < a.length; i++) out.push(Number(a[i]));
    } else if (typeof v === 'string') out.push(v.length ? v.charCodeAt(0) : 0);
    else out.push(Number(v));
  }
  return out;
}

interface Curve {
  times: bigint[];
  values: number[];
  flags: number[];
  /** Four floats a key: right slope, next key's left slope, weights, velocity. */
  data: number[];
}

/**
 * One channel's keys. The list is heterogeneous: time, value, interpolation (`C`, `L`, `U`),
 * then for cubic keys a slope mode and its numbers and one or two weight modes and theirs,
 * as KeyVer 4003-4005 lay them out. Automatic slopes are solved here (clamped at extremes)
 * and written as given ones; weights are left at their default. Null where the list is
 * shorter than its KeyCount says or holds a mode no writer used.
 */
function readKeys(channel: FBXNode): Curve | null {
  const key = channel.children.find((c) => c.name === 'Key');
  const count = Number(channel.children.find((c) => c.name === 'KeyCount')?.props[0] ?? 0);
  if (!key || !(count > 0)) return null;
  const ver = Number(channel.children.find((c) => c.name === 'KeyVer')?.props[0] ?? 4005);
  const d = keyData(key);
  const c: Curve = { times: [], values: [], flags: [], data: [] };
  const auto: boolean[] = [];
  let at = 0;
  const left = (n: number) => d.length - at >= n;
  for (let i = 0; i < count; i++) {
    if (!left(3) || !Number.isFinite(d[at]) || !Number.isFinite(d[at + 1])) return null;
    c.times.push(BigInt(Math.round(d[at]!)));
    c.values.push(d[at + 1]!);
    const mode = String.fromCharCode(d[at + 2]!);
    at += 3;
    let right = 0;
    let nextLeft = 0;
    let isAuto = false;
    if (mode === 'U') {
      if (!left(1)) return null;
      const slope = String.fromCharCode(d[at++]!);
      let weights = 1;
      if (slope === 's' || slope === 'b') {
        if (!left(2)) return null;
        right = d[at]!;
        nextLeft = d[at + 1]!;
        at += 2;
        if (ver === 4003) weights = 0;
      } else if (slope === 'a') {
        isAuto = true;
        if (ver <= 4004) weights = 0;
      } else if (slope === 'p' || slope === 'q') {
        isAuto = true;
        at += 2;
        weights = ver <= 4004 ? 1 : 2;
      } else if (slope === 't') {
        isAuto = true;
        at += 3;
        weights = 0;
      } else if (slope === 'd') {
        isAuto = true;
        at += 1;
      } else return null;
      for (; weights > 0; weights--) {
        if (!left(1)) return null;
        const w = String.fromCharCode(d[at++]!);
        const extra = w === 'n' || w === 'c' ? 0 : w === 'a' ? 2 : w === 'l' || w === 'r' ? 1 : -1;
        if (extra < 0 || !left(extra)) return null;
        at += extra;
      }
      c.flags.push(KEY_CUBIC | TANGENT_USER);
    } else if (mode === 'L') c.flags.push(KEY_LINEAR);
    else if (mode === 'C') {
      // Constant keys name their variant (standard or next) from KeyVer 4004 on.
      if (ver >= 4004) at++;
      c.flags.push(KEY_CONSTANT);
    } else return null;
    auto.push(isAuto);
    c.data.push(right, nextLeft, 0, 0);
  }
  // Automatic slopes: flat at the ends and at extremes, else the slope between the neighbours.
  const t = (i: number) => Number(c.times[i]!) / TICKS_PER_SECOND;
  for (let i = 0; i < count; i++) {
    if (!auto[i]) continue;
    let slope = 0;
    if (i > 0 && i + 1 < count) {
      const [a, v, b] = [c.values[i - 1]!, c.values[i]!, c.values[i + 1]!];
      const span = t(i + 1) - t(i - 1);
      if ((v - a) * (b - v) > 0 && span > 0) slope = (b - a) / span;
    }
    c.data[i * 4] = slope;
    if (i > 0 && auto[i]) c.data[(i - 1) * 4 + 1] = slope;
  }
  return c;
}

/** A Take as an animation stack with one layer: its models' T, R and S channels as curve nodes and curves. */
function upgradeTake(
  take: FBXNode,
  ids: Map<string, bigint>,
  idOf: (name: string) => bigint,
  objects: FBXNode[],
  connections: FBXNode[],
): boolean {
  const name = typeof take.props[0] === 'string' ? take.props[0] : 'Take';
  const stack = idOf(`AnimStack::${name}`);
  const layer = idOf(`AnimLayer::${name} BaseLayer`);
  let animated = false;
  let curves = 0;
  for (const m of take.children) {
    const model = m.name === 'Model' ? objectName(m.props[0]) : null;
    const mid = model && (ids.get(model) ?? ids.get(`Model::${model}`));
    if (!mid) continue;
    for (const transform of m.children)
      for (const ch of transform.name === 'Channel' && transform.props[0] === 'Transform' ? transform.children : []) {
        const property = ch.name === 'Channel' ? CHANNELS[String(ch.props[0])] : undefined;
        if (!property) continue;
        const curveNode = idOf(`AnimCurveNode::${model} ${property} ${name}`);
        const defaults: FBXNode[] = [];
        const made: [bigint, string][] = [];
        for (const axis of ch.children) {
          const a = axis.name === 'Channel' ? String(axis.props[0]) : '';
          if (a !== 'X' && a !== 'Y' && a !== 'Z') continue;
          const def = Number(axis.children.find((c) => c.name === 'Default')?.props[0] ?? 0);
          defaults.push(node('P', [`d|${a}`, 'Number', '', 'A', def]));
          const k = readKeys(axis);
          if (!k) continue;
          const cid = idOf(`AnimCurve::${model} ${property} ${a} ${name} ${curves++}`);
          objects.push(
            node(
              'AnimationCurve',
              [cid, 'AnimCurve::', ''],
              [
                node('Default', [def]),
                node('KeyVer', [4009]),
                node('KeyTime', [BigInt64Array.from(k.times)]),
                node('KeyValueFloat', [Float32Array.from(k.values)]),
                node('KeyAttrFlags', [Int32Array.from(k.flags)]),
                node('KeyAttrDataFloat', [Float32Array.from(k.data)]),
                node('KeyAttrRefCount', [new Int32Array(k.times.length).fill(1)]),
              ],
            ),
          );
          made.push([cid, `d|${a}`]);
        }
        if (!made.length) continue;
        animated = true;
        objects.push(
          node(
            'AnimationCurveNode',
            [curveNode, `AnimCurveNode::${String(ch.props[0])}`, ''],
            [node('Properties70', [], defaults)],
          ),
        );
        connections.push(node('C', ['OO', curveNode, layer]), node('C', ['OP', curveNode, mid, property]));
        for (const [cid, prop] of made) connections.push(node('C', ['OP', cid, curveNode, prop]));
      }
  }
  if (!animated) return false;
  const time = take.children.find((c) => c.name === 'LocalTime')?.props ?? [];
  const ref = take.children.find((c) => c.name === 'ReferenceTime')?.props ?? time;
  const ktime = (v: FBXValue | undefined) => {
    const t = Number(v ?? 0);
    return BigInt(Number.isFinite(t) ? Math.round(t) : 0);
  };
  objects.push(
    node(
      'AnimationStack',
      [stack, `AnimStack::${name}`, ''],
      [
        node(
          'Properties70',
          [],
          [
            node('P', ['LocalStart', 'KTime', 'Time', '', ktime(time[0])]),
            node('P', ['LocalStop', 'KTime', 'Time', '', ktime(time[1])]),
            node('P', ['ReferenceStart', 'KTime', 'Time', '', ktime(ref[0])]),
            node('P', ['ReferenceStop', 'KTime', 'Time', '', ktime(ref[1])]),
          ],
        ),
      ],
    ),
    node('AnimationLayer', [layer, 'AnimLayer::BaseLayer', ''], []),
  );
  connections.push(node('C', ['OO', layer, stack]));
  return true;
}

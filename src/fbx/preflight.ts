import { activeStack, listClips, type ClipInfo } from './animation.js';
import { DEFAULT_LIMITS, LimitError, type Limits } from '../limits.js';
import {
  FBXFormatError,
  child,
  inflateAll,
  properties,
  readFBXTree,
  sniffFormat,
  type FBXDocument,
  type FBXFormat,
  type FBXNode,
  type FBXValue,
} from './fbx-tree.js';
import { Diagnostics, FBXLoadError } from './diagnostics.js';
import { legacyTree } from './legacy.js';
import { upgradeTree, type UpgradeSummary } from './upgrade.js';

/** FBXLoader reads binary from 6400 and ASCII from 7000, little-endian only. */
export const FBXLOADER_MIN_BINARY = 6400;
export const FBXLOADER_MIN_ASCII = 7000;
/** The oldest FBX valo upgrades to the 7.x structure: 6.0. (5.8 and older have no Objects or Connections sections.) */
export const UPGRADE_MIN = 3000;
/** Below this, files have no Objects section: legacy.ts gives them 6.x's structure first. */
export const LEGACY_BELOW = 6000;

export type Axis = 'x' | 'y' | 'z';

/** The file's coordinate system from GlobalSettings, each axis with its sign. */
export interface AxisSystem {
  up: Axis;
  upSign: 1 | -1;
  front: Axis;
  frontSign: 1 | -1;
  coord: Axis;
  coordSign: 1 | -1;
  /** True when GlobalSettings said nothing and these are FBX's defaults (Y up). */
  defaulted: boolean;
}

export interface FileInfo {
  file: string;
  /** `valo` for an already converted .valo scene. */
  format: FBXFormat | 'valo';
  version: number;
  exporter: string;
  axes: AxisSystem;
  /** Centimetres per file unit (FBX's UnitScaleFactor); 1 when absent. */
  unitScale: number;
  /** The file's animation stacks. */
  clips: ClipInfo[];
  /** The stack the file names active (ActiveAnimStackName), where it names one: the clip shown first. */
  activeClip?: string;
}

export interface GeometryInfo {
  id: string;
  name: string;
  normals: string | null;
  uvs: string[];
  colors: string | null;
  /** Largest material index the polygons use, and how many materials its model has. */
  maxMaterialIndex: number;
  minMaterialIndex: number;
  modelMaterials: number | null;
}

export interface PreflightResult {
  info: FileInfo;
  /** The file as messages name it: `binary FBX 7400`. */
  what: string;
  /** The file's bytes (with UpAxis patched to Y where that is the only change). */
  bytes: ArrayBuffer;
  /**
   * Whether FBXLoader is to read `tree` rather than `bytes` (src/fbx/loader-tree.ts): upgraded,
   * repaired, ASCII and big-endian files, and those whose UpAxis could not be patched in place.
   */
  rewrite: boolean;
  repaired: boolean;
  /** The node tree as read (and repaired). */
  tree: FBXDocument;
  geometries: GeometryInfo[];
  /** Embedded images (Video Content), by lower-case base file name. */
  embedded: Map<string, Uint8Array>;
  diagnostics: Diagnostics;
}

const AXES: Axis[] = ['x', 'y', 'z'];

export function baseName(path: string): string {
  return path.split(/[\\/]/).pop() ?? path;
}

function str(v: FBXValue | undefined): string {
  return typeof v === 'string' ? v : '';
}

function num(v: FBXValue | undefined, fallback: number): number {
  if (typeof v === 'number') return v;
  if (typeof v === 'bigint') return Number(v);
  return fallback;
}

/** Object ids are int64 in binary files and plain numbers in ASCII; compare them as strings. */
function id(v: FBXValue | undefined): string {
  return typeof v === 'bigint' || typeof v === 'number' ? String(v) : typeof v === 'string' ? v : '';
}

/** `Name::Class` in ASCII files, `Name\0\x01Class` in binary ones; FBXLoader keeps the name part. */
function objectName(v: FBXValue | undefined): string {
  const s = str(v);
  if (s.includes('\u0000\u0001')) return s.split('\u0000\u0001')[0]!;
  const i = s.indexOf('::');
  return i >= 0 ? s.slice(i + 2) : s;
}

/**
 * Reads a file before FBXLoader does. It names the format, version, exporter, axes and
 * units; refuses what FBXLoader cannot read with a message saying what to do; and removes
 * what would make FBXLoader throw, recording each repair. Throws FBXLoadError.
 */
/** A limit passed, as the load error that names the file. */
export function limitError(file: string, e: LimitError): FBXLoadError {
  return new FBXLoadError('FBX_LIMIT', file, e.message, [], { cause: e });
}

function damagedError(file: string, what: string, e: unknown): FBXLoadError {
  const why = e instanceof FBXFormatError ? e.message : String(e);
  return new FBXLoadError(
    'FBX_DAMAGED',
    file,
    `the ${what} file is damaged: ${why}. Export it again, and make sure it was copied as a binary file, not as text.`,
    [],
    { cause: e },
  );
}

/**
 * Compressed arrays are inflated when first read; when a later step fails, this reads
 * them all, so a damaged one is reported as such, with its byte, rather than as whatever
 * it broke downstream. Returns normally when the file's arrays are whole.
 */
export function checkArrays(pre: PreflightResult, file: string): void {
  try {
    inflateAll(pre.tree.nodes);
  } catch (e) {
    if (e instanceof FBXFormatError) throw damagedError(file, pre.what, e);
    throw e;
  }
}

export function preflight(
  input: ArrayBuffer | Uint8Array,
  file: string,
  limits: Limits = DEFAULT_LIMITS,
): PreflightResult {
  const bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
  const kind = sniffFormat(bytes);
  if (!kind) {
    throw new FBXLoadError(
      'FBX_NOT_FBX',
      file,
      'this is not an FBX file: it has neither the binary FBX header nor an ASCII FBX header. If it is a model in another format, export it from your modelling tool as FBX.',
    );
  }
  const plausible = kind.version >= 2000 && kind.version < 20000;
  const what = `${kind.format === 'ascii' ? 'ASCII' : kind.format === 'binary-be' ? 'big-endian binary' : 'binary'} FBX ${plausible ? kind.version : '(unreadable version)'}`;
  if (kind.format !== 'ascii' && looksUtf8Mangled(bytes)) {
    throw new FBXLoadError(
      'FBX_TEXT_MANGLED',
      file,
      'this binary FBX file was saved as text: every byte above 0x7F was re-encoded as UTF-8, which destroys the data. Download or copy the original again in binary mode (for git, mark *.fbx as binary in .gitattributes).',
    );
  }
  const advice =
    're-export it as FBX 2011 or later, binary (FBX 7.x), from your modelling tool or the Autodesk FBX Converter.';
  // 6.x files go to FBXLoader upgraded to the 7.x structure (upgrade.ts); 5.x and older
  // (binary ones say 3000) are given the 6.x structure first (legacy.ts).
  const upgrade = kind.version >= UPGRADE_MIN && kind.version < 7000;
  if (kind.version < UPGRADE_MIN) {
    throw new FBXLoadError(
      'FBX_VERSION',
      file,
      `${what} is older than valo reads (FBX 3.0 and later). To open it, ${advice}`,
    );
  }
  let doc: FBXDocument;
  try {
    doc = readFBXTree(bytes, limits);
  } catch (e) {
    if (e instanceof LimitError) throw limitError(file, e);
    throw damagedError(file, what, e);
  }
  let upgraded: UpgradeSummary | undefined;
  if (upgrade) {
    const u = upgradeTree(kind.version < LEGACY_BELOW ? legacyTree(doc.nodes).nodes : doc.nodes);
    doc = { ...doc, nodes: u.nodes };
    upgraded = u.summary;
  }
  if (!doc.nodes.some((n) => n.name === 'Objects' || n.name === 'FBXHeaderExtension' || n.name === 'GlobalSettings')) {
    throw new FBXLoadError(
      'FBX_DAMAGED',
      file,
      `the ${what} file is damaged: it holds no FBX header, settings or objects (it may be truncated). Export it again.`,
    );
  }
  try {
    return readTree(bytes, doc, file, what, upgraded);
  } catch (e) {
    // Arrays are inflated when first read: one damaged array surfaces here, where it is read.
    if (e instanceof FBXFormatError) throw damagedError(file, what, e);
    throw e;
  }
}

/** The preflight's reading and repairs of a tree the reader could parse. */
function readTree(
  bytes: Uint8Array,
  doc: FBXDocument,
  file: string,
  what: string,
  upgraded?: UpgradeSummary,
): PreflightResult {
  const diagnostics = new Diagnostics();
  const info = readInfo(doc, file);
  diagnostics.info('FBX_FILE', file, `${what}, exported by ${info.exporter || 'an unknown tool'}`);
  if (upgraded) {
    const u = upgraded;
    diagnostics.info(
      'FBX_UPGRADED',
      file,
      `${what} upgraded to the FBX 7 structure for FBXLoader: ${u.models} models, ${u.geometries} geometries, ${u.materials} materials, ${u.textures} textures, ${u.deformers} deformers, ${u.takes} take(s) as animation stacks.`,
    );
  }
  const { changed: repaired, graph: read } = repair(doc, file, diagnostics);
  // FBXLoader turns the whole scene when UpAxis is 2, and on a file with one top-level group
  // it does so by overwriting that group's own rotation. valo converts axes itself, so
  // FBXLoader is handed the file with UpAxis set to Y.
  const upAxisEntry = child(
    doc.nodes.find((n) => n.name === 'GlobalSettings'),
    'Properties70',
  )?.children.find((p) => p.name === 'P' && p.props[0] === 'UpAxis' && num(p.props[4], 1) === 2);
  // A binary file needs only its four bytes changed, and FBXLoader reads it as it is, with
  // the arrays inflated beforehand (loader-bytes.ts), which the handed tree would not give it.
  const patchAt =
    upAxisEntry && !repaired && doc.format === 'binary' && upAxisEntry.types?.[4] === 'I'
      ? upAxisEntry.at?.[4]
      : undefined;
  if (upAxisEntry) {
    upAxisEntry.props[4] = 1;
    if (upAxisEntry.types) upAxisEntry.types = upAxisEntry.types.slice(0, 4) + 'I' + upAxisEntry.types.slice(5);
  }
  const weighted =
    doc.format === 'binary' && /blender/i.test(info.exporter) && bakeShapeWeights(doc, file, diagnostics);
  // The graph repair read is still the file's when it changed nothing.
  const geometries = readGeometries(repaired ? graph(doc) : read);
  const embedded = readEmbedded(doc);
  // FBXLoader's ASCII parser is the weaker one (comments, line breaks, non-finite values);
  // ASCII files go to it as the tree we read, shaped as its binary parser shapes one.
  // FBXLoader reads little-endian binary only: a big-endian file goes to it as its tree too.
  if (doc.format === 'binary-be')
    diagnostics.info(
      'FBX_BIG_ENDIAN',
      file,
      `${what}: read big-endian, and handed to FBXLoader as the tree valo read.`,
    );
  const rewrite =
    repaired ||
    weighted ||
    upgraded !== undefined ||
    doc.format === 'ascii' ||
    doc.format === 'binary-be' ||
    (upAxisEntry !== undefined && patchAt === undefined);
  if (rewrite && (doc.format === 'ascii' || upgraded)) binaryNames(doc);
  let out = bytes;
  if (!rewrite && patchAt !== undefined) {
    out = bytes.slice();
    new DataView(out.buffer, out.byteOffset, out.byteLength).setInt32(patchAt + 1, 1, true);
  }
  return {
    info,
    what,
    bytes: (out.byteOffset === 0 && out.byteLength === out.buffer.byteLength
      ? out.buffer
      : out.buffer.slice(out.byteOffset, out.byteOffset + out.byteLength)) as ArrayBuffer,
    rewrite,
    repaired,
    tree: doc,
    geometries,
    embedded,
    diagnostics,
  };
}

/**
 * ASCII object names read `Class::Name`; binary files store `Name\0\x01Class`, which
 * FBXLoader cuts at the NUL. Rewritten ASCII files get the binary form, so names come
 * out as FBXLoader would give them for the ASCII file.
 */
function binaryNames(doc: FBXDocument): void {
  const objects = doc.nodes.find((n) => n.name === 'Objects');
  for (const o of objects?.children ?? []) {
    const name = o.props[1];
    if (typeof name !== 'string') continue;
    const m = /^(\w+)::([\s\S]*)$/.exec(name);
    if (m) o.props[1] = `${m[2]}\u0000\u0001${m[1]}`;
  }
}

/**
 * A binary file that went through a text conversion: as a whole it is valid UTF-8 (real
 * binary FBX, with its compressed arrays, practically never is) and holds replacement
 * characters or re-encoded Latin-1 bytes.
 */
function looksUtf8Mangled(b: Uint8Array): boolean {
  let text: string;
  try {
    // A real binary file fails within its header (the version's bytes); the decoder would
    // still read the whole file before saying so. Streaming, a sequence cut at the end of
    // the prefix is not an error, so a failure here is one for the whole file.
    if (b.length > 65536) new TextDecoder('utf-8', { fatal: true }).decode(b.subarray(0, 65536), { stream: true });
    text = new TextDecoder('utf-8', { fatal: true }).decode(b);
  } catch {
    return false;
  }
  let marks = 0;
  for (const ch of text) if (ch === '\uFFFD' || (ch >= '\u0080' && ch <= '\u00FF')) marks++;
  return marks > 16;
}

function readInfo(doc: FBXDocument, file: string): FileInfo {
  const header = doc.nodes.find((n) => n.name === 'FBXHeaderExtension');
  const scene = child(header, 'SceneInfo');
  const sp = properties(scene);
  const app = [
    str(sp.get('LastSaved|ApplicationVendor')?.[0]),
    str(sp.get('LastSaved|ApplicationName')?.[0]),
    str(sp.get('LastSaved|ApplicationVersion')?.[0]),
  ]
    .filter(Boolean)
    .join(' ');
  const creator = str(child(header, 'Creator')?.props[0]) || str(doc.nodes.find((n) => n.name === 'Creator')?.props[0]);
  const gp = properties(doc.nodes.find((n) => n.name === 'GlobalSettings'));
  const axis = (name: string, fallback: number): Axis => AXES[num(gp.get(name)?.[0], fallback)] ?? AXES[fallback]!;
  const sign = (name: string): 1 | -1 => (num(gp.get(name)?.[0], 1) < 0 ? -1 : 1);
  return {
    file,
    format: doc.format,
    version: doc.version,
    exporter: app || creator,
    axes: {
      up: axis('UpAxis', 1),
      upSign: sign('UpAxisSign'),
      front: axis('FrontAxis', 2),
      frontSign: sign('FrontAxisSign'),
      coord: axis('CoordAxis', 0),
      coordSign: sign('CoordAxisSign'),
      defaulted: !gp.has('UpAxis'),
    },
    unitScale: num(gp.get('UnitScaleFactor')?.[0], 1) || 1,
    clips: listClips(doc),
    ...(activeStack(doc) ? { activeClip: activeStack(doc) } : {}),
  };
}

interface Graph {
  objects: FBXNode;
  byId: Map<string, FBXNode>;
  connections: FBXNode | undefined;
  parents: Map<string, { parent: string; prop: string; node: FBXNode }[]>;
  children: Map<string, string[]>;
}

function graph(doc: FBXDocument): Graph | null {
  const objects = doc.nodes.find((n) => n.name === 'Objects');
  if (!objects) return null;
  const byId = new Map<string, FBXNode>();
  for (const o of objects.children) byId.set(id(o.props[0]), o);
  const connections = doc.nodes.find((n) => n.name === 'Connections');
  const parents = new Map<string, { parent: string; prop: string; node: FBXNode }[]>();
  const children = new Map<string, string[]>();
  for (const c of connections?.children ?? []) {
    if (c.name !== 'C' && c.name !== 'Connect') continue;
    const from = id(c.props[1]);
    const to = id(c.props[2]);
    (parents.get(from) ?? parents.set(from, []).get(from)!).push({ parent: to, prop: str(c.props[3]), node: c });
    (children.get(to) ?? children.set(to, []).get(to)!).push(from);
  }
  return { objects, byId, connections, parents, children };
}

/** Removes what FBXLoader would throw on; returns whether anything changed, and the graph it read. */
/**
 * Blender's binary exporter writes a shape key's vertex group as FullWeights, one percent per
 * shape vertex, where the FBX SDK keeps one weight per in-between shape; ufbx reads them as
 * Blender means them. FBXLoader ignores FullWeights, so the weights go into the shape's own
 * offsets (and normal offsets), and FBXLoader reads the weighted shape. True where one did.
 */
function bakeShapeWeights(doc: FBXDocument, file: string, d: Diagnostics): boolean {
  const objects = doc.nodes.find((n) => n.name === 'Objects')?.children ?? [];
  const byId = new Map(objects.map((o) => [id(o.props[0]), o]));
  let changed = false;
  for (const c of doc.nodes.find((n) => n.name === 'Connections')?.children ?? []) {
    const shape = byId.get(id(c.props[1]));
    const channel = byId.get(id(c.props[2]));
    if (shape?.name !== 'Geometry' || str(shape.props[2]) !== 'Shape' || str(channel?.props[2]) !== 'BlendShapeChannel')
      continue;
    const weights = child(channel, 'FullWeights')?.props[0];
    const indexes = child(shape, 'Indexes')?.props[0];
    if (!ArrayBuffer.isView(weights) || !ArrayBuffer.isView(indexes)) continue;
    const w = weights as unknown as ArrayLike<number>;
    const count = (indexes as unknown as ArrayLike<number>).length;
    if (w.length !== count || count < 2 || Array.prototype.every.call(w, (x: number) => x === 100)) continue;
    for (const name of ['Vertices', 'Normals']) {
      const node = child(shape, name);
      const v = node?.props[0];
      if (!node || !(v instanceof Float64Array || v instanceof Float32Array) || v.length !== count * 3) continue;
      const out = v.slice();
      for (let i = 0; i < count; i++) for (let k = 0; k < 3; k++) out[i * 3 + k] = out[i * 3 + k]! * (w[i]! / 100);
      node.props[0] = out;
    }
    changed = true;
    d.info(
      'FBX_SHAPE_WEIGHTS',
      file,
      `shape "${objectName(shape.props[1])}" weighted per vertex, as Blender writes a shape key's vertex group.`,
    );
  }
  return changed;
}

function repair(doc: FBXDocument, file: string, d: Diagnostics): { changed: boolean; graph: Graph | null } {
  const g = graph(doc);
  if (!g) return { changed: false, graph: null };
  const removeObjects = new Set<string>();
  const removeConnections = new Set<FBXNode>();
  let changed = false;
  const drop = (oid: string, code: string, message: string): void => {
    if (removeObjects.has(oid)) return;
    removeObjects.add(oid);
    d.warn(code, file, message, objectName(g.byId.get(oid)?.props[1]) || oid);
  };

  // Connections to objects that do not exist (0 is the scene root).
  for (const c of g.connections?.children ?? []) {
    if (c.name !== 'C') continue;
    const from = id(c.props[1]);
    const to = id(c.props[2]);
    if (!g.byId.has(from) || (to !== '0' && !g.byId.has(to))) {
      removeConnections.add(c);
      d.warn('FBX_REPAIR_CONNECTION', file, `removed a connection from ${from} to ${to}: one end is not in the file.`);
    }
  }
  const liveParents = (oid: string) => (g.parents.get(oid) ?? []).filter((p) => !removeConnections.has(p.node));
  const isClass = (oid: string, name: string) => g.byId.get(oid)?.name === name;

  // A connection from an object to itself: FBXLoader would make the node its own parent.
  for (const c of g.connections?.children ?? []) {
    if (c.name === 'C' && id(c.props[1]) === id(c.props[2]) && !removeConnections.has(c)) {
      removeConnections.add(c);
      d.warn('FBX_REPAIR_CONNECTION', file, `removed a connection from ${id(c.props[1])} to itself.`);
    }
  }
  // Objects that no connection names: FBXLoader looks every model and deformer up in its
  // connections and throws on one it cannot find. A model goes under the scene's root, as the
  // FBX SDK places it; a cluster without a skin, or anything else, is dropped.
  const added: FBXNode[] = [];
  for (const [oid, o] of g.byId) {
    const named = liveParents(oid).length > 0 || (g.children.get(oid)?.length ?? 0) > 0;
    if (o.name === 'Model' && !named) {
      added.push({ name: 'C', props: ['OO', o.props[0]!, typeof o.props[0] === 'bigint' ? 0n : 0], children: [] });
      d.warn(
        'FBX_REPAIR_UNCONNECTED',
        file,
        'a model that no connection names was put under the scene root.',
        objectName(o.props[1]) || oid,
      );
    } else if (
      o.name === 'Deformer' &&
      str(o.props[2]) === 'Cluster' &&
      !liveParents(oid).some((p) => isClass(p.parent, 'Deformer'))
    ) {
      drop(oid, 'FBX_REPAIR_SKIN', 'removed a skin cluster that belongs to no skin.');
    } else if (!named && (o.name === 'Deformer' || o.name === 'NodeAttribute' || o.name === 'Material')) {
      drop(oid, 'FBX_REPAIR_UNCONNECTED', `removed a ${o.name.toLowerCase()} that no connection names.`);
    }
  }
  if (added.length && g.connections) {
    g.connections.children.push(...added);
    changed = true;
  }

  for (const [oid, o] of g.byId) {
    const kind = str(o.props[2]);
    if (o.name === 'Geometry' && kind === 'Mesh' && !liveParents(oid).some((p) => isClass(p.parent, 'Model'))) {
      drop(
        oid,
        'FBX_REPAIR_ORPHAN_GEOMETRY',
        'removed a mesh geometry that no model uses (FBXLoader cannot place it).',
      );
    }
    if (o.name === 'AnimationCurve') {
      const first = liveParents(oid)[0];
      const curveNode = first && g.byId.get(first.parent);
      const kept =
        curveNode?.name === 'AnimationCurveNode' && /S|R|T|DeformPercent/.test(objectName(curveNode.props[1]));
      const hasKeys = child(o, 'KeyTime') !== undefined && child(o, 'KeyValueFloat') !== undefined;
      if (!hasKeys) drop(oid, 'FBX_REPAIR_ANIMATION', 'removed an animation curve without keys.');
      else if (first && !kept && /X|Y|Z/.test(first.prop)) {
        drop(
          oid,
          'FBX_REPAIR_ANIMATION',
          `removed an animation curve of ${objectName(curveNode?.props[1]) || 'a non-transform property'} (light, material or custom property animation is not supported).`,
        );
      }
    }
    if (o.name === 'Texture') {
      if (!g.children.has(oid) && !g.parents.has(oid))
        drop(oid, 'FBX_REPAIR_TEXTURE', 'removed a texture that nothing uses.');
      else if (!child(o, 'FileName')) {
        const rel = child(o, 'RelativeFilename');
        if (rel && typeof rel.props[0] === 'string') {
          o.children.push({ name: 'FileName', props: [rel.props[0]], children: [] });
          changed = true;
          d.warn(
            'FBX_REPAIR_TEXTURE',
            file,
            'texture had no FileName; used its RelativeFilename.',
            objectName(o.props[1]),
          );
        } else drop(oid, 'FBX_REPAIR_TEXTURE', 'removed a texture with no file name.');
      } else if (!g.children.has(oid)) {
        // FBXLoader looks up the texture's children (its image) unconditionally.
        drop(oid, 'FBX_REPAIR_TEXTURE', 'removed a texture with no connections.');
      }
    }
    if (o.name === 'Deformer' && kind === 'Skin' && !g.children.has(oid)) {
      drop(oid, 'FBX_REPAIR_SKIN', 'removed a skin deformer with no clusters.');
    }
    if (o.name === 'Geometry') {
      const required: Record<string, string> = {
        LayerElementNormal: 'Normals',
        LayerElementUV: 'UV',
        LayerElementColor: 'Colors',
        LayerElementMaterial: 'Materials',
        LayerElementBinormal: 'Binormals',
        LayerElementTangent: 'Tangents',
      };
      const indexOf: Record<string, string> = {
        LayerElementNormal: 'NormalsIndex',
        LayerElementUV: 'UVIndex',
        LayerElementColor: 'ColorIndex',
        LayerElementBinormal: 'BinormalsIndex',
        LayerElementTangent: 'TangentsIndex',
      };
      for (const layer of o.children) {
        const ref = child(layer, 'ReferenceInformationType');
        const index = indexOf[layer.name];
        if (index && ref && /^Index/.test(str(ref.props[0])) && !child(layer, index)) {
          // FBXLoader reads the index array unconditionally; without one, the data is direct.
          ref.props[0] = 'Direct';
          ref.types = 'S';
          changed = true;
          d.warn(
            'FBX_REPAIR_LAYER',
            file,
            `${layer.name} says IndexToDirect but has no ${index}; read it as Direct.`,
            objectName(o.props[1]),
          );
        }
      }
      const before = o.children.length;
      o.children = o.children.filter((c) => !(c.name in required) || child(c, required[c.name]!) !== undefined);
      if (o.children.length !== before) {
        changed = true;
        d.warn(
          'FBX_REPAIR_LAYER',
          file,
          `removed ${before - o.children.length} layer element(s) without data.`,
          objectName(o.props[1]),
        );
      }
    }
  }

  if (removeObjects.size) {
    g.objects.children = g.objects.children.filter((o) => !removeObjects.has(id(o.props[0])));
    for (const c of g.connections?.children ?? []) {
      if (removeObjects.has(id(c.props[1])) || removeObjects.has(id(c.props[2]))) removeConnections.add(c);
    }
  }
  if (g.connections && removeConnections.size)
    g.connections.children = g.connections.children.filter((c) => !removeConnections.has(c));

  // Property types FBXLoader does not know; they matter only where FBXLoader is handed our
  // tree anyway, but a file holding them cannot be parsed as it is.
  const unknownTypes = fixPropertyTypes(doc.nodes);
  if (unknownTypes)
    d.info(
      'FBX_REPAIR_TYPES',
      file,
      `rewrote ${unknownTypes} value(s) of byte-sized types that FBXLoader cannot read.`,
    );
  return { changed: changed || removeObjects.size > 0 || removeConnections.size > 0 || unknownTypes > 0, graph: g };
}

function fixPropertyTypes(nodes: FBXNode[]): number {
  let n = 0;
  const walk = (list: FBXNode[]) => {
    for (const node of list) {
      if (node.types && /[BZc]/.test(node.types)) {
        n += (node.types.match(/[BZc]/g) ?? []).length;
        node.types = node.types.replace(/[BZ]/g, 'I').replace(/c/g, 'b');
      }
      walk(node.children);
    }
  };
  walk(nodes);
  return n;
}

function readGeometries(g: Graph | null): GeometryInfo[] {
  if (!g) return [];
  const out: GeometryInfo[] = [];
  for (const [oid, o] of g.byId) {
    if (o.name !== 'Geometry' || str(o.props[2]) !== 'Mesh') continue;
    const mapping = (layer: FBXNode | undefined) =>
      layer
        ? `${str(child(layer, 'MappingInformationType')?.props[0]) || '?'}/${str(child(layer, 'ReferenceInformationType')?.props[0]) || '?'}`
        : null;
    const materials = child(child(o, 'LayerElementMaterial'), 'Materials')?.props[0];
    let maxIndex = -1;
    let minIndex = 0;
    if (materials && typeof materials === 'object' && 'length' in materials) {
      const list = materials as ArrayLike<number | bigint>;
      for (let i = 0; i < list.length; i++) {
        const x = Number(list[i]);
        if (x > maxIndex) maxIndex = x;
        if (x < minIndex) minIndex = x;
      }
    }
    const model = (g.parents.get(oid) ?? []).map((p) => p.parent).find((p) => g.byId.get(p)?.name === 'Model');
    const modelMaterials = model
      ? (g.children.get(model) ?? []).filter((c) => g.byId.get(c)?.name === 'Material').length
      : null;
    out.push({
      id: oid,
      name: objectName(g.byId.get(model ?? '')?.props[1]) || objectName(o.props[1]),
      normals: mapping(child(o, 'LayerElementNormal')),
      uvs: o.children.filter((c) => c.name === 'LayerElementUV').map((c) => mapping(c)!),
      colors: mapping(child(o, 'LayerElementColor')),
      maxMaterialIndex: maxIndex,
      minMaterialIndex: minIndex,
      modelMaterials,
    });
  }
  return out;
}

function readEmbedded(doc: FBXDocument): Map<string, Uint8Array> {
  const out = new Map<string, Uint8Array>();
  const objects = doc.nodes.find((n) => n.name === 'Objects');
  for (const o of objects?.children ?? []) {
    if (o.name !== 'Video') continue;
    const content = child(o, 'Content')?.props[0];
    let data: Uint8Array | null = null;
    if (content instanceof Uint8Array && content.length > 0) data = content;
    else if (typeof content === 'string' && content.length > 0) {
      try {
        data = Uint8Array.from(atob(content), (c) => c.charCodeAt(0));
      } catch {
        data = null;
      }
    }
    if (!data) continue;
    for (const key of ['RelativeFilename', 'Filename', 'FileName']) {
      const name = str(child(o, key)?.props[0]);
      if (name) out.set(baseName(name).toLowerCase(), data);
    }
  }
  return out;
}

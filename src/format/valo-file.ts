// The .valo scene file (native/FORMAT.md): a 32-byte header, a JSON scene description and
// one binary chunk of GPU-ready buffers, each aligned to 16 bytes. Both cores read it; the
// TS core writes it. Reading parses the JSON only: vertex and index data are views of the
// file's own bytes, uploaded as they are.
import { mat4 } from 'gl-matrix';
import { ValoError } from '../errors.js';
import { listsWritable, VALO_LIMITS, writableWithin } from './valo-limits.js';
import { imageSize, isRawImage, type ImageSource, type RawImage } from '../gl/image-source.js';
import { buildMipChain } from '../image/mipmaps.js';
import type { AttributeType, VertexAttribute } from '../gl/vertex-array.js';
import type { Bounds } from '../scene/bounds.js';
import { Camera } from '../scene/camera.js';
import { Clip, type CurveTriple, type TransformTrack, type WeightTrack } from '../scene/clip.js';
import { AnimationCurve, type CurveKeys, type Extrapolation, type ExtrapolationMode } from '../scene/curve.js';
import { deformAll } from '../scene/deform.js';
import { RIG_VECTORS, type TransformRig } from '../scene/transform-rig.js';
import { Geometry } from '../scene/geometry.js';
import { AmbientLight, DirectionalLight, PointLight, SpotLight, type Light } from '../scene/light.js';
import { Material, TextureSource, type MaterialMaps, type RGB } from '../scene/material.js';
import { Mesh, type MorphTarget, type SkinningMethod } from '../scene/mesh.js';
import { Node } from '../scene/node.js';
import { Scene } from '../scene/scene.js';

/** "VALO", NUL, CR, LF, SUB: like PNG's signature, it shows text-mode transfers that mangled the file. */
export const VALO_MAGIC = [0x56, 0x41, 0x4c, 0x4f, 0x00, 0x0d, 0x0a, 0x1a] as const;
export const VALO_VERSION = 2;
/** The versions this reader reads: version 1 has no skins, blend shapes, rigs or clips. */
export const VALO_READS = [1, 2] as const;
const HEADER_BYTES = 32;
const ALIGN = 16;

export type MapSlot = keyof MaterialMaps;
const MAP_SLOTS: readonly MapSlot[] = ['diffuse', 'normal', 'bump', 'specular', 'emissive', 'opacity'];
const ATTRIBUTE_TYPES: readonly AttributeType[] = ['float', 'byte', 'ubyte', 'short', 'ushort', 'int', 'uint', 'half'];

/** A byte range of the binary chunk. */
export interface ValoView {
  offset: number;
  length: number;
}

export interface ValoNode {
  name: string;
  /** Index of the parent node; -1 for the root. Parents come before their children. */
  parent: number;
  /** Local matrix, 16 numbers, column-major. */
  matrix: number[];
  visible: boolean;
  /** Whether its mesh casts and receives shadows; absent for true. */
  castShadow?: boolean;
  receiveShadow?: boolean;
  mesh?: number;
  light?: number;
  camera?: number;
  /** Version 2: the FBX transform the matrix was composed from, which clips recompose. */
  rig?: ValoRig;
}

/** A node's FBX transform (scene/transform-rig.ts), each member optional; never a rotation matrix. */
export type ValoRig = Omit<TransformRig, 'rotationMatrix'>;

/** Version 2: one animated number; `data` holds its keys (FORMAT.md, "Curves"). */
export interface ValoCurve {
  keys: number;
  data: ValoView;
  pre: Extrapolation;
  post: Extrapolation;
  default: number;
}

export type ValoTriple = (ValoCurve | null)[];

export interface ValoClip {
  name: string;
  start: number;
  duration: number;
  frameRate: number;
  transforms: { node: number; translation?: ValoTriple; rotation?: ValoTriple; scale?: ValoTriple }[];
  weights: { mesh: number; target: number; curve: ValoCurve }[];
  lights: { node: number; intensity?: ValoCurve; color?: ValoTriple }[];
  cameras: { node: number; fov: ValoCurve }[];
}

export interface ValoMesh {
  name: string;
  vertices: ValoView;
  stride: number;
  vertexCount: number;
  attributes: VertexAttribute[];
  indices: ValoView;
  indexType: 'uint16' | 'uint32';
  indexCount: number;
  bounds: { min: number[]; max: number[] };
  /** Ranges of the index buffer, in indices; `material` indexes `materials`. */
  submeshes: { start: number; count: number; material: number }[];
  /** Indices into the file's materials. */
  materials: number[];
  /** Version 2: bones (node indices) and bind transforms (16 floats each); aSkinIndex counts the bones. */
  skin?: { bones: number[]; bindTransforms: ValoView; method: SkinningMethod };
  /** Version 2: blend shapes, `positions` 3 floats per vertex. */
  morphs?: { name: string; positions: ValoView; relative: boolean; weight: number; normals?: ValoView }[];
}

export interface ValoMaterial {
  name: string;
  ambient: RGB;
  diffuse: RGB;
  specular: RGB;
  emissive: RGB;
  shininess: number;
  opacity: number;
  doubleSided: boolean;
  /** Shows only the shadows on it (Material.shadowCatcher); absent for false. */
  shadowCatcher?: boolean;
  /** Map slot to texture index. */
  maps: Partial<Record<MapSlot, number>>;
}

export interface ValoTexture {
  name: string;
  /** RGBA8 pixels, top row first: `width * height * 4` bytes. */
  width: number;
  height: number;
  pixels: ValoView;
  /** Levels 1 and down to 1×1, each max(1, floor(size / 2)) of the one above (src/image/mipmaps.ts). */
  mipmaps: ValoView[];
  colorSpace: 'srgb' | 'linear';
  wrapS: 'repeat' | 'clamp' | 'mirror';
  wrapT: 'repeat' | 'clamp' | 'mirror';
}

export type ValoLight =
  | { kind: 'ambient'; color: RGB; intensity: number }
  | { kind: 'directional'; color: RGB; intensity: number; direction: number[]; castShadow?: boolean }
  | { kind: 'point'; color: RGB; intensity: number; attenuation: number[] }
  | {
      kind: 'spot';
      color: RGB;
      intensity: number;
      attenuation: number[];
      direction: number[];
      innerAngle: number;
      outerAngle: number;
      /** Casts shadows where the renderer draws them; absent for false. */
      castShadow?: boolean;
    };

export interface ValoCamera {
  projection: 'perspective' | 'orthographic';
  fov: number;
  near: number;
  far: number;
  orthoHeight: number;
}

export interface ValoDocument {
  asset: { generator: string; version: number; source?: string };
  nodes: ValoNode[];
  meshes: ValoMesh[];
  materials: ValoMaterial[];
  textures: ValoTexture[];
  lights: ValoLight[];
  cameras: ValoCamera[];
  /** Version 2; absent means none. */
  clips?: ValoClip[];
}

export interface WriteValoOptions {
  /** The file the scene came from, kept in `asset.source`. */
  source?: string;
  /**
   * RGBA8 pixels of a texture image that is not already raw pixels (an ImageBitmap, say).
   * Default: `imagePixels`, which reads them back through WebGL2 where there is one.
   */
  pixels?: (image: ImageSource) => RawImage | null;
  /** The clips to write; default: the scene's own (`Scene.clips`). */
  clips?: Clip[];
}

/** True when the bytes start with the .valo signature. */
export function isValoFile(bytes: Uint8Array): boolean {
  return VALO_MAGIC.every((b, i) => bytes[i] === b);
}

function align(n: number): number {
  return Math.ceil(n / ALIGN) * ALIGN;
}

/**
 * RGBA8 pixels of any image source: raw images as they are, others uploaded to a WebGL2
 * texture and read back, which keeps unpremultiplied alpha exact (a 2D canvas would not).
 */
export function imagePixels(image: ImageSource): RawImage | null {
  const reader = pixelReader();
  try {
    return reader.read(image);
  } finally {
    reader.dispose();
  }
}

/** One WebGL2 context for reading back many images, made on the first image that needs it. */
function pixelReader(): { read: (image: ImageSource) => RawImage | null; dispose: () => void } {
  let gl: WebGL2RenderingContext | null | undefined;
  return {
    read(image) {
      if (isRawImage(image)) return image;
      if (typeof ImageData !== 'undefined' && image instanceof ImageData)
        return { width: image.width, height: image.height, data: image.data };
      if (gl === undefined)
        gl = typeof OffscreenCanvas === 'undefined' ? null : new OffscreenCanvas(1, 1).getContext('webgl2');
      if (!gl) return null;
      const { width, height } = imageSize(image);
      const tex = gl.createTexture();
      const fb = gl.createFramebuffer();
      try {
        gl.bindTexture(gl.TEXTURE_2D, tex);
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
        gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, image as TexImageSource);
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
        const data = new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
        // readPixels gives the first uploaded row first: the image's top row, as RawImage wants.
        return { width, height, data };
      } finally {
        gl.deleteFramebuffer(fb);
        gl.deleteTexture(tex);
      }
    },
    dispose() {
      gl?.getExtension('WEBGL_lose_context')?.loseContext();
      gl = null;
    },
  };
}

const EULER_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
const EXTRAPOLATIONS: readonly ExtrapolationMode[] = ['constant', 'repeat', 'repeat-relative', 'mirror', 'slope'];
/** Bytes a curve's key takes in the binary chunk: time f64, value and four tangent steps f32, interpolation u8. */
export const CURVE_KEY_BYTES = 29;

function rigEntry(r: TransformRig): ValoRig {
  const out: ValoRig = {};
  for (const k of RIG_VECTORS) {
    const v = r[k];
    if (v) out[k] = [v[0] ?? 0, v[1] ?? 0, v[2] ?? 0];
  }
  if (r.eulerOrder) out.eulerOrder = r.eulerOrder;
  if (r.inheritType !== undefined) out.inheritType = r.inheritType;
  return out;
}

/** `count` floats of `a` (zeros past its end) as bytes. */
function floatBytes(a: Float32Array, count: number): Uint8Array {
  const f = new Float32Array(count);
  f.set(a.subarray(0, count));
  return new Uint8Array(f.buffer);
}

/** A curve's keys as FORMAT.md lays them out: times, values, the four tangent steps, interpolations. */
function packKeys(k: CurveKeys): Uint8Array {
  const n = k.times.length;
  const out = new Uint8Array(n * CURVE_KEY_BYTES);
  new Float64Array(out.buffer, 0, n).set(k.times);
  [k.values, k.leftDx, k.leftDy, k.rightDx, k.rightDy].forEach((a, i) =>
    new Float32Array(out.buffer, n * 8 + i * n * 4, n).set(a),
  );
  out.set(k.interpolation, n * 28);
  return out;
}

/** Serialises a scene (world matrices as they are now) to .valo bytes. */
export function writeValo(scene: Node, options: WriteValoOptions = {}): ArrayBuffer {
  scene.updateWorldMatrix();
  const chunks: { offset: number; bytes: Uint8Array }[] = [];
  let binLength = 0;
  const addBytes = (bytes: Uint8Array): ValoView => {
    const offset = binLength;
    chunks.push({ offset, bytes });
    binLength = align(offset + bytes.byteLength);
    return { offset, length: bytes.byteLength };
  };
  // Meshes that share a geometry share its bytes in the file: their views name the same range.
  const geometryViews = new Map<Geometry, { vertices: ValoView; indices: ValoView }>();
  const geometryBytes = (g: Geometry) => {
    let v = geometryViews.get(g);
    if (!v) {
      v = {
        vertices: addBytes(new Uint8Array(g.vertices)),
        indices: addBytes(new Uint8Array(g.indices.buffer, g.indices.byteOffset, g.indices.byteLength)),
      };
      geometryViews.set(g, v);
    }
    return v;
  };
  const doc: ValoDocument = {
    asset: { generator: 'valo', version: VALO_VERSION, ...(options.source ? { source: options.source } : {}) },
    nodes: [],
    meshes: [],
    materials: [],
    textures: [],
    lights: [],
    cameras: [],
  };
  const materialIndex = new Map<Material, number>();
  const textureIndex = new Map<TextureSource, number>();
  const meshIndex = new Map<Mesh, number>();
  const reader = pixelReader();
  const pixelsOf = options.pixels ?? reader.read;

  const texture = (t: TextureSource): number => {
    let i = textureIndex.get(t);
    if (i !== undefined) return i;
    const raw = pixelsOf(t.image);
    if (!raw)
      throw new ValoError(
        'VALO_TEXTURE',
        `texture ${t.name}: its pixels cannot be read in this environment, so it cannot be written to .valo.`,
      );
    if (raw.data.byteLength !== raw.width * raw.height * 4)
      throw new ValoError('VALO_TEXTURE', `texture ${t.name}: expected ${raw.width}×${raw.height} RGBA8 pixels.`);
    writableWithin(`texture ${t.name}'s width`, raw.width, 'textureSide');
    writableWithin(`texture ${t.name}'s height`, raw.height, 'textureSide');
    i = doc.textures.length;
    doc.textures.push({
      name: t.name,
      width: raw.width,
      height: raw.height,
      pixels: addBytes(new Uint8Array(raw.data.buffer, raw.data.byteOffset, raw.data.byteLength)),
      mipmaps: (t.mipLevels ?? buildMipChain(raw, t.colorSpace)).map((l) =>
        addBytes(new Uint8Array(l.data.buffer, l.data.byteOffset, l.data.byteLength)),
      ),
      colorSpace: t.colorSpace,
      wrapS: t.wrapS,
      wrapT: t.wrapT,
    });
    textureIndex.set(t, i);
    return i;
  };
  const material = (m: Material): number => {
    let i = materialIndex.get(m);
    if (i !== undefined) return i;
    const maps: ValoMaterial['maps'] = {};
    for (const slot of MAP_SLOTS) {
      const t = m.maps[slot];
      if (t) maps[slot] = texture(t);
    }
    i = doc.materials.length;
    doc.materials.push({
      name: m.name,
      ambient: [...m.ambient],
      diffuse: [...m.diffuse],
      specular: [...m.specular],
      emissive: [...m.emissive],
      shininess: m.shininess,
      opacity: m.opacity,
      doubleSided: m.doubleSided,
      ...(m.shadowCatcher ? { shadowCatcher: true } : {}),
      maps,
    });
    materialIndex.set(m, i);
    return i;
  };
  const skins: { entry: ValoMesh; bones: Node[]; bindTransforms: ValoView; method: SkinningMethod }[] = [];
  const mesh = (m: Mesh): number => {
    let i = meshIndex.get(m);
    if (i !== undefined) return i;
    // A deformed mesh is written undeformed: readers pose it again from its bones and weights.
    const g = m.base ?? m.geometry;
    const materials = m.materials.map(material);
    writableWithin(`mesh ${m.name}'s vertex stride`, g.layout.stride, 'stride');
    writableWithin(`mesh ${m.name}'s attribute count`, g.layout.attributes.length, 'attributes');
    i = doc.meshes.length;
    doc.meshes.push({
      name: m.name,
      vertices: geometryBytes(g).vertices,
      stride: g.layout.stride,
      vertexCount: g.vertexCount,
      attributes: g.layout.attributes.map((a) => ({ ...a })),
      indices: geometryBytes(g).indices,
      indexType: g.indices instanceof Uint32Array ? 'uint32' : 'uint16',
      indexCount: g.indices.length,
      bounds: { min: [...g.bounds.min], max: [...g.bounds.max] },
      submeshes: m.submeshes.map((s) => ({ start: s.start, count: s.count, material: s.materialIndex })),
      materials,
    });
    const entry = doc.meshes[i]!;
    if (m.morphTargets?.length)
      entry.morphs = m.morphTargets.map((t) => ({
        name: t.name,
        positions: addBytes(floatBytes(t.position, g.vertexCount * 3)),
        relative: t.relative,
        weight: t.weight ?? 0,
        ...(t.normal ? { normals: addBytes(floatBytes(t.normal, g.vertexCount * 3)) } : {}),
      }));
    if (m.skin)
      skins.push({
        entry,
        bones: m.skin.bones,
        bindTransforms: addBytes(floatBytes(m.skin.bindTransforms, m.skin.bones.length * 16)),
        method: m.skin.method,
      });
    meshIndex.set(m, i);
    return i;
  };
  const light = (l: Light): number => {
    const base = { color: [...l.color] as RGB, intensity: l.intensity };
    let out: ValoLight;
    if (l.kind === 'ambient') out = { kind: 'ambient', ...base };
    else if (l.kind === 'directional')
      out = {
        kind: 'directional',
        ...base,
        direction: [...l.direction],
        ...(l.castShadow ? { castShadow: true } : {}),
      };
    else if (l.kind === 'point') out = { kind: 'point', ...base, attenuation: [...l.attenuation] };
    else
      out = {
        kind: 'spot',
        ...base,
        attenuation: [...l.attenuation],
        direction: [...l.direction],
        innerAngle: l.innerAngle,
        outerAngle: l.outerAngle,
        ...(l.castShadow ? { castShadow: true } : {}),
      };
    doc.lights.push(out);
    return doc.lights.length - 1;
  };

  const clips = options.clips ?? (scene instanceof Scene ? scene.clips : []);
  // A node a clip moves needs its rig in the file; the track carries it where the node does not.
  const trackRigs = new Map<Node, TransformRig>();
  for (const c of clips) for (const t of c.transforms) if (!trackRigs.has(t.node)) trackRigs.set(t.node, t.rig);
  const nodeIndex = new Map<Node, number>();
  const visit = (node: Node, parent: number, depth = 0): void => {
    writableWithin(`node ${node.name}'s depth in the hierarchy`, depth, 'nodeDepth');
    const entry: ValoNode = { name: node.name, parent, matrix: Array.from(node.localMatrix), visible: node.visible };
    if (!node.castShadow) entry.castShadow = false;
    if (!node.receiveShadow) entry.receiveShadow = false;
    const rig = node.rig ?? trackRigs.get(node);
    if (rig) entry.rig = rigEntry(rig);
    if (node.mesh) entry.mesh = mesh(node.mesh);
    if (node.light) entry.light = light(node.light);
    if (node.camera) {
      const c = node.camera;
      doc.cameras.push({ projection: c.projection, fov: c.fov, near: c.near, far: c.far, orthoHeight: c.orthoHeight });
      entry.camera = doc.cameras.length - 1;
    }
    const index = doc.nodes.length;
    nodeIndex.set(node, index);
    doc.nodes.push(entry);
    for (const c of node.children) visit(c, index, depth + 1);
  };
  try {
    visit(scene, -1);
  } finally {
    reader.dispose();
  }
  for (const k of skins) {
    const bones = k.bones.map((b) => nodeIndex.get(b));
    if (bones.some((b) => b === undefined))
      throw new ValoError(
        'VALO_SKIN',
        `mesh ${k.entry.name}: a bone of its skin is not in the scene written, so the skin cannot be written to .valo.`,
      );
    k.entry.skin = { bones: bones as number[], bindTransforms: k.bindTransforms, method: k.method };
  }
  const curveEntry = (c: AnimationCurve): ValoCurve => ({
    keys: c.keys.times.length,
    data: addBytes(packKeys(c.keys)),
    pre: { ...c.pre },
    post: { ...c.post },
    default: c.defaultValue,
  });
  const tripleEntry = (t: CurveTriple | null): ValoTriple | undefined =>
    t ? t.map((c) => (c ? curveEntry(c) : null)) : undefined;
  const holder = (has: (n: Node) => boolean): number | undefined => {
    for (const [n, i] of nodeIndex) if (has(n)) return i;
    return undefined;
  };
  const written: ValoClip[] = [];
  for (const c of clips) {
    const out: ValoClip = {
      name: c.name,
      start: c.start,
      duration: c.duration,
      frameRate: c.frameRate,
      transforms: [],
      weights: [],
      lights: [],
      cameras: [],
    };
    for (const t of c.transforms) {
      const node = nodeIndex.get(t.node);
      if (node === undefined) continue; // a track of a node outside the scene written
      const e: ValoClip['transforms'][number] = { node };
      const [tr, ro, sc] = [tripleEntry(t.translation), tripleEntry(t.rotation), tripleEntry(t.scale)];
      if (tr) e.translation = tr;
      if (ro) e.rotation = ro;
      if (sc) e.scale = sc;
      out.transforms.push(e);
    }
    for (const w of c.weights) {
      const mesh = meshIndex.get(w.mesh);
      if (mesh !== undefined && doc.meshes[mesh]!.morphs?.[w.target])
        out.weights.push({ mesh, target: w.target, curve: curveEntry(w.curve) });
    }
    for (const l of c.lights) {
      const node = holder((n) => n.light === l.light);
      if (node === undefined) continue;
      const e: ValoClip['lights'][number] = { node };
      if (l.intensity) e.intensity = curveEntry(l.intensity);
      const color = tripleEntry(l.color);
      if (color) e.color = color;
      out.lights.push(e);
    }
    for (const k of c.cameras) {
      const node = holder((n) => n.camera === k.camera);
      if (node !== undefined) out.cameras.push({ node, fov: curveEntry(k.fov) });
    }
    written.push(out);
  }
  if (written.length) doc.clips = written;

  listsWritable(doc);
  const json = new TextEncoder().encode(JSON.stringify(doc));
  const jsonLength = align(json.byteLength);
  writableWithin('the scene description, in bytes,', jsonLength, 'jsonBytes');
  const binOffset = HEADER_BYTES + jsonLength;
  writableWithin('the file, in bytes,', binOffset + binLength, 'fileBytes');
  const out = new Uint8Array(binOffset + binLength);
  out.set(VALO_MAGIC, 0);
  const view = new DataView(out.buffer);
  view.setUint32(8, VALO_VERSION, true);
  view.setUint32(12, 0, true);
  view.setUint32(16, HEADER_BYTES, true);
  view.setUint32(20, jsonLength, true);
  view.setUint32(24, binOffset, true);
  view.setUint32(28, binLength, true);
  out.set(json, HEADER_BYTES);
  out.fill(0x20, HEADER_BYTES + json.byteLength, binOffset); // JSON padding is whitespace
  for (const c of chunks) out.set(c.bytes, binOffset + c.offset);
  return out.buffer;
}

export interface ReadValoResult {
  scene: Scene;
  /** The header's format version. */
  version: number;
  document: ValoDocument;
}

const TYPE_BYTES: Record<AttributeType, number> = {
  float: 4,
  half: 2,
  byte: 1,
  ubyte: 1,
  short: 2,
  ushort: 2,
  int: 4,
  uint: 4,
};
const LONE_SURROGATE = /[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/;
type Json = Record<string, unknown>;

/**
 * Non-finite numbers and lone surrogates, which nlohmann's parser refuses, refused here too.
 * A walk with a stack of its own: JSON.parse takes any depth, and so must this.
 */
function checkValues(root: unknown): void {
  const stack: unknown[] = [root];
  while (stack.length) {
    const v = stack.pop();
    if (typeof v === 'number' && !Number.isFinite(v)) throw new Error('a number is outside the double range');
    if (typeof v === 'string' && LONE_SURROGATE.test(v)) throw new Error('a string holds a lone UTF-16 surrogate');
    if (Array.isArray(v)) for (const x of v) stack.push(x);
    else if (typeof v === 'object' && v !== null) {
      for (const [k, x] of Object.entries(v)) {
        if (LONE_SURROGATE.test(k)) throw new Error('a key holds a lone UTF-16 surrogate');
        stack.push(x);
      }
    }
  }
}

/**
 * Reads .valo bytes into a Scene. It checks every rule of native/FORMAT.md ("What a reader
 * checks") in its order, as the C++ reader does, so both give a file the same verdict.
 * Damaged or hostile files throw a ValoError whose code starts with VALO_ and whose message
 * names the file and the problem.
 */
export function readValo(input: ArrayBuffer | Uint8Array, file = 'scene.valo'): ReadValoResult {
  // A plain view: Node's Buffer.slice shares memory, and we need real copies below.
  const bytes =
    input instanceof Uint8Array
      ? new Uint8Array(input.buffer, input.byteOffset, input.byteLength)
      : new Uint8Array(input);
  const fail = (code: string, why: string): never => {
    throw new ValoError(code, `${file}: ${why}`);
  };
  // 1. Header.
  if (bytes.byteLength < HEADER_BYTES || !isValoFile(bytes)) {
    if (bytes.byteLength >= 8 && bytes[0] === 0x56 && bytes[1] === 0x41 && bytes[2] === 0x4c && bytes[3] === 0x4f) {
      fail(
        'VALO_DAMAGED',
        'the .valo signature is damaged (was the file transferred as text?). Convert the model again with `npx valo convert`.',
      );
    }
    fail('VALO_NOT_VALO', 'not a .valo file (the signature is missing).');
  }
  const header = new DataView(bytes.buffer, bytes.byteOffset, HEADER_BYTES);
  const version = header.getUint32(8, true);
  if (!(VALO_READS as readonly number[]).includes(version))
    fail(
      'VALO_VERSION',
      `.valo version ${version}; this valo reads versions ${VALO_READS.join(' and ')}. Convert the model again with this version's \`npx valo convert\`.`,
    );
  const jsonOffset = header.getUint32(16, true);
  const jsonLength = header.getUint32(20, true);
  const binOffset = header.getUint32(24, true);
  const binLength = header.getUint32(28, true);
  if (
    jsonOffset < HEADER_BYTES ||
    jsonOffset + jsonLength > bytes.byteLength ||
    binOffset % ALIGN ||
    binOffset < jsonOffset + jsonLength ||
    binOffset + binLength > bytes.byteLength
  ) {
    fail(
      'VALO_TRUNCATED',
      `the header's chunk sizes do not fit the file's ${bytes.byteLength} bytes; it is truncated or damaged.`,
    );
  }
  if (jsonLength > VALO_LIMITS.jsonBytes)
    fail('VALO_LIMIT', `the scene description is ${jsonLength} bytes; readers take at most ${VALO_LIMITS.jsonBytes}.`);

  // 2. JSON. Non-finite numbers and lone surrogates fail here, as they do in nlohmann's parser.
  let doc: Json;
  try {
    const text = new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(jsonOffset, jsonOffset + jsonLength));
    doc = JSON.parse(text) as Json;
    checkValues(doc);
  } catch (e) {
    return fail('VALO_JSON', `the scene description is not valid JSON (${(e as Error).message}).`);
  }
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc))
    fail('VALO_JSON', 'the scene description is not a JSON object.');

  const bin = bytes.subarray(binOffset, binOffset + binLength);
  const isObject = (x: unknown): x is Json => typeof x === 'object' && x !== null && !Array.isArray(x);
  const object = (x: unknown, what: string): Json =>
    isObject(x) ? x : fail('VALO_JSON', `${what} is missing or not an object.`);
  const str = (o: Json, key: string, what: string): string => {
    const v = o[key];
    return typeof v === 'string' ? v : fail('VALO_JSON', `${what} has no string "${key}".`);
  };
  const bool = (o: Json, key: string, what: string): boolean => {
    const v = o[key];
    return typeof v === 'boolean' ? v : fail('VALO_JSON', `${what} has no boolean "${key}".`);
  };
  const optBool = (o: Json, key: string, what: string): boolean | undefined =>
    o[key] === undefined ? undefined : bool(o, key, what);
  const num = (x: unknown, what: string): number =>
    typeof x === 'number' ? x : fail('VALO_JSON', `${what} is not a number.`);
  const int = (x: unknown, what: string, min: number): number => {
    const v = num(x, what);
    return Number.isInteger(v) && v >= min
      ? v
      : fail('VALO_RANGE', `${what} is ${v}; it must be a whole number of at least ${min}.`);
  };
  const oneOf = <T extends string>(x: unknown, allowed: readonly T[], what: string): T =>
    allowed.includes(x as T)
      ? (x as T)
      : fail('VALO_JSON', `${what} is ${JSON.stringify(x) ?? 'missing'}; it must be one of ${allowed.join(', ')}.`);
  const index = (x: unknown, count: number, what: string, of: string): number => {
    const v = num(x, what);
    return Number.isInteger(v) && v >= 0 && v < count
      ? v
      : fail('VALO_RANGE', `${what} is ${v}, but ${of} has ${count}.`);
  };
  const numbers = (x: unknown, n: number, what: string): number[] =>
    Array.isArray(x) && x.length === n && x.every((c) => typeof c === 'number')
      ? (x as number[])
      : fail('VALO_JSON', `${what} is not a list of ${n} numbers.`);
  const view = (x: unknown, what: string): { v: ValoView; data: Uint8Array } => {
    const o = object(x, what);
    const offset = num(o.offset, `${what} offset`);
    const length = num(o.length, `${what} length`);
    if (
      !Number.isInteger(offset) ||
      !Number.isInteger(length) ||
      offset < 0 ||
      length < 0 ||
      offset % ALIGN ||
      offset + length > binLength
    ) {
      fail(
        'VALO_RANGE',
        `${what} points outside the binary chunk (bytes ${offset} to ${offset + length} of ${binLength}).`,
      );
    }
    return { v: { offset, length }, data: bin.subarray(offset, offset + length) };
  };
  let budget = binLength;
  let deformBudget = binLength;
  const spend = (n: number, what: string): void => {
    budget -= n;
    if (budget < 0)
      fail(
        'VALO_LIMIT',
        `${what} would take the bytes the file's views name past its ${binLength}-byte binary chunk (views name the same bytes more than once).`,
      );
  };

  // 3. The lists.
  /** `o[key]`, a list of at most VALO_LIMITS.listEntries (rule 3's check, and that of every list below). */
  const listIn = (o: Json, key: string, what: string): unknown[] => {
    const x = o[key];
    if (!Array.isArray(x)) fail('VALO_JSON', `${what} has no "${key}" list.`);
    if ((x as unknown[]).length > VALO_LIMITS.listEntries)
      fail(
        'VALO_LIMIT',
        `${what} "${key}" has ${(x as unknown[]).length} entries; readers take at most ${VALO_LIMITS.listEntries}.`,
      );
    return x as unknown[];
  };
  const listOf = (key: string): Json[] => listIn(doc, key, 'the scene description') as Json[];
  const lists = {
    textures: listOf('textures'),
    materials: listOf('materials'),
    meshes: listOf('meshes'),
    lights: listOf('lights'),
    cameras: listOf('cameras'),
    nodes: listOf('nodes'),
  };
  if (!lists.nodes.length) fail('VALO_JSON', 'the file has no nodes.');
  const clipList = doc.clips === undefined ? [] : listOf('clips');

  // 4. Textures.
  const textures = lists.textures.map((entry, i) => {
    const t = object(entry, `texture ${i}`);
    const name = str(t, 'name', `texture ${i}`);
    const what = `texture ${i} (${name})`;
    const side = (key: string) => {
      const v = int(t[key], `${what} ${key}`, 1);
      return v <= VALO_LIMITS.textureSide
        ? v
        : fail('VALO_LIMIT', `${what} ${key} is ${v}; readers take at most ${VALO_LIMITS.textureSide}.`);
    };
    const w = side('width');
    const h = side('height');
    const { data } = view(t.pixels, `${what} pixels`);
    if (data.byteLength !== w * h * 4)
      fail('VALO_RANGE', `${what} has ${data.byteLength} bytes of pixels; ${w}×${h} RGBA8 needs ${w * h * 4}.`);
    const levels = t.mipmaps;
    if (!Array.isArray(levels)) fail('VALO_JSON', `${what} has no "mipmaps" list.`);
    const want = Math.floor(Math.log2(Math.max(w, h)));
    if ((levels as unknown[]).length !== want)
      fail(
        'VALO_RANGE',
        `${what} has ${(levels as unknown[]).length} mip levels; ${w}×${h} needs ${want}, down to 1×1.`,
      );
    const mipLevels: RawImage[] = (levels as unknown[]).map((lv, k) => {
      const [lw, lh] = [Math.max(1, w >> (k + 1)), Math.max(1, h >> (k + 1))];
      const level = view(lv, `${what} mip level ${k + 1}`).data;
      if (level.byteLength !== lw * lh * 4)
        fail(
          'VALO_RANGE',
          `${what} mip level ${k + 1} has ${level.byteLength} bytes; ${lw}×${lh} RGBA8 needs ${lw * lh * 4}.`,
        );
      return { width: lw, height: lh, data: level };
    });
    const colorSpace = oneOf(t.colorSpace, ['srgb', 'linear'] as const, `${what} colorSpace`);
    const wrapS = oneOf(t.wrapS, ['repeat', 'clamp', 'mirror'] as const, `${what} wrapS`);
    const wrapT = oneOf(t.wrapT, ['repeat', 'clamp', 'mirror'] as const, `${what} wrapT`);
    spend(data.byteLength + mipLevels.reduce((n, l) => n + l.data.byteLength, 0), what);
    return new TextureSource({ width: w, height: h, data }, { name, colorSpace, wrapS, wrapT, mipLevels });
  });

  // 5. Materials.
  const materials = lists.materials.map((entry, i) => {
    const m = object(entry, `material ${i}`);
    const name = str(m, 'name', `material ${i}`);
    const what = `material ${i} (${name})`;
    const rgb = (key: string) => [...numbers(m[key], 3, `${what} ${key}`)] as RGB;
    const [ambient, diffuse, specular, emissive] = [rgb('ambient'), rgb('diffuse'), rgb('specular'), rgb('emissive')];
    const shininess = num(m.shininess, `${what} shininess`);
    const opacity = num(m.opacity, `${what} opacity`);
    const doubleSided = bool(m, 'doubleSided', what);
    const shadowCatcher = optBool(m, 'shadowCatcher', what) ?? false;
    const slots = object(m.maps, `${what} maps`);
    const maps: MaterialMaps = {};
    for (const slot of MAP_SLOTS) {
      if (slots[slot] === undefined) continue;
      maps[slot] = textures[index(slots[slot], textures.length, `${what}'s ${slot} map`, 'the file')]!;
    }
    return new Material({
      name,
      ambient,
      diffuse,
      specular,
      emissive,
      shininess,
      opacity,
      doubleSided,
      shadowCatcher,
      maps,
    });
  });

  // 6. Meshes. Meshes whose views name the same bytes share one Geometry, so one GPU buffer.
  interface Shape {
    vertices: ValoView;
    indices: ValoView;
    stride: number;
    vertexCount: number;
    attributes: VertexAttribute[];
    wide: boolean;
    indexCount: number;
    bounds: Bounds;
    geometry: Geometry;
  }
  const shapes: Shape[] = [];
  interface PendingSkin {
    bones: unknown[];
    bindTransforms: Float32Array;
    method: SkinningMethod;
    what: string;
  }
  const pendingSkins: { mesh: Mesh; skin: PendingSkin }[] = [];
  const sameView = (a: ValoView, b: ValoView) => a.offset === b.offset && a.length === b.length;
  const sameNumbers = (a: ArrayLike<number>, b: ArrayLike<number>) =>
    a.length === b.length && Array.prototype.every.call(a, (x: number, k: number) => x === b[k]);
  const sameAttribute = (a: VertexAttribute, b: VertexAttribute) =>
    a.name === b.name &&
    a.size === b.size &&
    a.type === b.type &&
    a.offset === b.offset &&
    !!a.normalized === !!b.normalized &&
    !!a.integer === !!b.integer;
  const meshes = lists.meshes.map((entry, i) => {
    const m = object(entry, `mesh ${i}`);
    const name = str(m, 'name', `mesh ${i}`);
    const what = `mesh ${i} (${name})`;
    const vertices = view(m.vertices, `${what} vertices`);
    const stride = int(m.stride, `${what} stride`, 1);
    if (stride > VALO_LIMITS.stride)
      fail('VALO_RANGE', `${what} stride is ${stride}; WebGL takes at most ${VALO_LIMITS.stride}.`);
    const vertexCount = int(m.vertexCount, `${what} vertexCount`, 0);
    if (vertexCount * stride !== vertices.v.length)
      fail('VALO_RANGE', `${what}: ${vertexCount} vertices of ${stride} bytes do not fill ${vertices.v.length} bytes.`);
    if (!Array.isArray(m.attributes)) fail('VALO_JSON', `${what} has no "attributes" list.`);
    const rawAttributes = m.attributes as unknown[];
    if (rawAttributes.length > VALO_LIMITS.attributes)
      fail(
        'VALO_LIMIT',
        `${what} has ${rawAttributes.length} attributes; readers take at most ${VALO_LIMITS.attributes}.`,
      );
    const attributes = rawAttributes.map((x, k): VertexAttribute => {
      const a = object(x, `${what} attribute ${k}`);
      const aname = str(a, 'name', `${what} attribute ${k}`);
      const at = `${what} attribute ${aname}`;
      const size = num(a.size, `${at} size`);
      const type = oneOf(a.type, ATTRIBUTE_TYPES, `${at} type`);
      const offset = num(a.offset, `${at} offset`);
      const normalized = optBool(a, 'normalized', at);
      const integer = optBool(a, 'integer', at);
      const bytes = TYPE_BYTES[type];
      if (!Number.isInteger(size) || size < 1 || size > 4)
        fail('VALO_RANGE', `${at} has size ${size}; sizes are 1 to 4.`);
      if (
        !Number.isInteger(offset) ||
        offset < 0 ||
        offset % bytes ||
        stride % bytes ||
        offset + size * bytes > stride
      ) {
        fail(
          'VALO_RANGE',
          `${at} (offset ${offset}, ${size} × ${type}) does not lie aligned inside the ${stride}-byte vertex.`,
        );
      }
      if (integer && (type === 'float' || type === 'half'))
        fail('VALO_RANGE', `${at} is marked integer but has type ${type}.`);
      return {
        name: aname,
        size: size as VertexAttribute['size'],
        type,
        offset,
        ...(normalized !== undefined ? { normalized } : {}),
        ...(integer !== undefined ? { integer } : {}),
      };
    });
    const wide = oneOf(m.indexType, ['uint16', 'uint32'] as const, `${what} indexType`) === 'uint32';
    const indexCount = int(m.indexCount, `${what} indexCount`, 0);
    const indices = view(m.indices, `${what} indices`);
    if (indices.v.length !== indexCount * (wide ? 4 : 2))
      fail('VALO_RANGE', `${what}: ${indexCount} indices do not fill ${indices.v.length} bytes.`);
    const b = object(m.bounds, `${what} bounds`);
    const bounds: Bounds = {
      min: [...numbers(b.min, 3, `${what} bounds min`)] as Bounds['min'],
      max: [...numbers(b.max, 3, `${what} bounds max`)] as Bounds['max'],
    };
    if (!Array.isArray(m.materials)) fail('VALO_JSON', `${what} has no "materials" list.`);
    const mats = (m.materials as unknown[]).map(
      (x, k) => materials[index(x, materials.length, `${what} material ${k}`, 'the file')]!,
    );
    if (!Array.isArray(m.submeshes)) fail('VALO_JSON', `${what} has no "submeshes" list.`);
    const submeshes = (m.submeshes as unknown[]).map((x, k) => {
      const s = object(x, `${what} submesh ${k}`);
      const at = `${what} submesh ${k}`;
      const [start, count, material] = [
        num(s.start, `${at} start`),
        num(s.count, `${at} count`),
        num(s.material, `${at} material`),
      ];
      if (
        !Number.isInteger(start) ||
        !Number.isInteger(count) ||
        start < 0 ||
        count < 0 ||
        count % 3 ||
        start + count > indexCount
      ) {
        fail('VALO_RANGE', `${at} [${start}, +${count}) is not a whole range of triangles in ${indexCount} indices.`);
      }
      return { start, count, materialIndex: index(material, mats.length, `${at} material`, 'the mesh') };
    });
    let shape = shapes.find((s) => sameView(s.vertices, vertices.v) && sameView(s.indices, indices.v));
    if (shape) {
      const same =
        shape.stride === stride &&
        shape.vertexCount === vertexCount &&
        shape.wide === wide &&
        shape.indexCount === indexCount &&
        shape.attributes.length === attributes.length &&
        shape.attributes.every((a, k) => sameAttribute(a, attributes[k]!)) &&
        sameNumbers(shape.bounds.min, bounds.min) &&
        sameNumbers(shape.bounds.max, bounds.max);
      if (!same) fail('VALO_RANGE', `${what} names the bytes of an earlier mesh with another layout, count or bounds.`);
    } else {
      spend(vertices.v.length + indices.v.length, what);
      // Copies keep each buffer aligned and independent of the file's bytes.
      const ib = indices.data.slice().buffer;
      const ids = wide ? new Uint32Array(ib) : new Uint16Array(ib);
      for (const v of ids)
        if (v >= vertexCount) fail('VALO_RANGE', `${what}: index ${v} points past the ${vertexCount} vertices.`);
      const geometry = new Geometry({
        vertices: vertices.data.slice().buffer,
        layout: { stride, attributes },
        indices: ids,
        bounds,
      });
      shape = {
        vertices: vertices.v,
        indices: indices.v,
        stride,
        vertexCount,
        attributes,
        wide,
        indexCount,
        bounds,
        geometry,
      };
      shapes.push(shape);
    }
    // 6.11 Blend shapes.
    let morphTargets: MorphTarget[] | undefined;
    if (m.morphs !== undefined) {
      morphTargets = listIn(m, 'morphs', what).map((x, k) => {
        const t = object(x, `${what} blend shape ${k}`);
        const tname = str(t, 'name', `${what} blend shape ${k}`);
        const at = `${what} blend shape ${k} (${tname})`;
        const positions = view(t.positions, `${at} positions`);
        if (positions.v.length !== vertexCount * 12)
          fail(
            'VALO_RANGE',
            `${at} has ${positions.v.length} bytes of positions; ${vertexCount} vertices need ${vertexCount * 12}.`,
          );
        const relative = bool(t, 'relative', at);
        const weight = num(t.weight, `${at} weight`);
        const normals = t.normals === undefined ? undefined : view(t.normals, `${at} normals`);
        if (normals && normals.v.length !== vertexCount * 12)
          fail(
            'VALO_RANGE',
            `${at} has ${normals.v.length} bytes of normals; ${vertexCount} vertices need ${vertexCount * 12}.`,
          );
        spend(positions.v.length + (normals?.v.length ?? 0), at);
        const target: MorphTarget = {
          name: tname,
          position: new Float32Array(positions.data.slice().buffer),
          relative,
          weight,
        };
        if (normals) target.normal = new Float32Array(normals.data.slice().buffer);
        return target;
      });
    }
    // 6.12 The skin; its bones are checked with the nodes (rule 10).
    let skin: PendingSkin | undefined;
    if (m.skin !== undefined) {
      const k = object(m.skin, `${what} skin`);
      const bones = listIn(k, 'bones', `${what} skin`);
      const bind = view(k.bindTransforms, `${what} skin bindTransforms`);
      if (bind.v.length !== bones.length * 64)
        fail(
          'VALO_RANGE',
          `${what} skin has ${bind.v.length} bytes of bind transforms; ${bones.length} bones need ${bones.length * 64}.`,
        );
      const method = oneOf(k.method, ['linear', 'dual-quaternion'] as const, `${what} skin method`);
      const has = (n: string, type: AttributeType) =>
        attributes.some((a) => a.name === n && a.type === type && a.size === 4);
      if (!has('aSkinIndex', 'ushort') || !has('aSkinWeight', 'float'))
        fail('VALO_RANGE', `${what} has a skin but no aSkinIndex (4 × ushort) and aSkinWeight (4 × float) attributes.`);
      spend(bind.v.length, `${what} skin`);
      skin = { bones, bindTransforms: new Float32Array(bind.data.slice().buffer), method, what };
    }
    if (!morphTargets && !skin) return new Mesh(shape.geometry, mats, submeshes, name);
    // 6.13 The copy it deforms.
    deformBudget -= vertices.v.length;
    if (deformBudget < 0)
      fail(
        'VALO_LIMIT',
        `${what}: the vertices of its skinned and blend-shaped meshes, each copied to deform, come to more than the ${binLength}-byte binary chunk.`,
      );
    const mesh = new Mesh(shape.geometry.copy(), mats, submeshes, name);
    mesh.base = shape.geometry;
    if (morphTargets) mesh.morphTargets = morphTargets;
    if (skin) pendingSkins.push({ mesh, skin });
    return mesh;
  });

  // 7. Lights.
  const lights = lists.lights.map((entry, i): Light => {
    const l = object(entry, `light ${i}`);
    const what = `light ${i}`;
    const kind = oneOf(l.kind, ['ambient', 'directional', 'point', 'spot'] as const, `${what} kind`);
    const color = [...numbers(l.color, 3, `${what} color`)] as RGB;
    const intensity = num(l.intensity, `${what} intensity`);
    const v3 = (key: string) => [...numbers(l[key], 3, `${what} ${key}`)] as [number, number, number];
    if (kind === 'ambient') return new AmbientLight({ color, intensity });
    if (kind === 'directional') {
      const direction = v3('direction');
      return new DirectionalLight({ color, intensity, direction, castShadow: optBool(l, 'castShadow', what) ?? false });
    }
    if (kind === 'point') return new PointLight({ color, intensity, attenuation: v3('attenuation') });
    const direction = v3('direction');
    const attenuation = v3('attenuation');
    const innerAngle = num(l.innerAngle, `${what} innerAngle`);
    const outerAngle = num(l.outerAngle, `${what} outerAngle`);
    const castShadow = optBool(l, 'castShadow', what) ?? false;
    return new SpotLight({ color, intensity, direction, attenuation, innerAngle, outerAngle, castShadow });
  });

  // 8. Cameras.
  const cameras = lists.cameras.map((entry, i): ValoCamera => {
    const c = object(entry, `camera ${i}`);
    const what = `camera ${i}`;
    const projection = oneOf(c.projection, ['perspective', 'orthographic'] as const, `${what} projection`);
    return {
      projection,
      fov: num(c.fov, `${what} fov`),
      near: num(c.near, `${what} near`),
      far: num(c.far, `${what} far`),
      orthoHeight: num(c.orthoHeight, `${what} orthoHeight`),
    };
  });

  // 9. Nodes.
  const nodes: Node[] = [];
  const depths: number[] = [];
  const scene = new Scene();
  for (const [i, entry] of lists.nodes.entries()) {
    const n = object(entry, `node ${i}`);
    const name = str(n, 'name', `node ${i}`);
    const what = `node ${i} (${name})`;
    const parent = num(n.parent, `${what} parent`);
    if (i === 0 && parent !== -1) fail('VALO_JSON', 'the first node must be the root (parent -1).');
    if (i > 0 && (!Number.isInteger(parent) || parent < 0 || parent >= i))
      fail('VALO_RANGE', `${what} has parent ${parent}; parents must come first.`);
    const matrix = numbers(n.matrix, 16, `${what} matrix`);
    const node = i === 0 ? scene : new Node();
    node.name = name;
    node.matrix = mat4.clone(matrix as unknown as mat4);
    node.visible = bool(n, 'visible', what);
    node.castShadow = optBool(n, 'castShadow', what) ?? true;
    node.receiveShadow = optBool(n, 'receiveShadow', what) ?? true;
    if (n.mesh !== undefined) node.mesh = meshes[index(n.mesh, meshes.length, `${what} mesh`, 'the file')]!;
    if (n.light !== undefined) node.light = lights[index(n.light, lights.length, `${what} light`, 'the file')]!;
    if (n.camera !== undefined) {
      const c = cameras[index(n.camera, cameras.length, `${what} camera`, 'the file')]!;
      node.camera = new Camera({
        projection: c.projection,
        fov: c.fov,
        near: c.near,
        far: c.far,
        orthoHeight: c.orthoHeight,
      });
    }
    if (n.rig !== undefined) {
      const r = object(n.rig, `${what} rig`);
      const rig: TransformRig = {};
      for (const k of RIG_VECTORS) if (r[k] !== undefined) rig[k] = [...numbers(r[k], 3, `${what} rig ${k}`)];
      if (r.eulerOrder !== undefined) rig.eulerOrder = oneOf(r.eulerOrder, EULER_ORDERS, `${what} rig eulerOrder`);
      if (r.inheritType !== undefined) {
        const t = num(r.inheritType, `${what} rig inheritType`);
        if (t !== 0 && t !== 1 && t !== 2) fail('VALO_RANGE', `${what} rig inheritType is ${t}; it must be 0, 1 or 2.`);
        rig.inheritType = t;
      }
      node.rig = rig;
    }
    const depth = i === 0 ? 0 : depths[parent]! + 1;
    if (depth > VALO_LIMITS.nodeDepth)
      fail('VALO_LIMIT', `${what} lies ${depth} levels deep; readers take at most ${VALO_LIMITS.nodeDepth}.`);
    if (i > 0) nodes[parent]!.add(node);
    nodes.push(node);
    depths.push(depth);
  }

  // 10. Skins.
  for (const { mesh, skin } of pendingSkins)
    mesh.skin = {
      bones: skin.bones.map((b, k) => nodes[index(b, nodes.length, `${skin.what} bone ${k}`, 'the file')]!),
      bindTransforms: skin.bindTransforms,
      method: skin.method,
    };

  // 11. Clips.
  const curve = (x: unknown, what: string): AnimationCurve => {
    const c = object(x, what);
    const count = int(c.keys, `${what} keys`, 0);
    const data = view(c.data, `${what} data`);
    if (data.v.length !== count * CURVE_KEY_BYTES)
      fail('VALO_RANGE', `${what} has ${data.v.length} bytes of keys; ${count} keys need ${count * CURVE_KEY_BYTES}.`);
    const extrapolation = (key: string): Extrapolation => {
      const e = object(c[key], `${what} ${key}`);
      const mode = oneOf(e.mode, EXTRAPOLATIONS, `${what} ${key} mode`);
      return { mode, repeat: int(e.repeat, `${what} ${key} repeat`, -1) };
    };
    const pre = extrapolation('pre');
    const post = extrapolation('post');
    const defaultValue = num(c.default, `${what} default`);
    spend(data.v.length, what);
    const bytes = data.data.slice();
    const keys: CurveKeys = {
      times: new Float64Array(bytes.buffer, 0, count),
      values: new Float32Array(bytes.buffer, count * 8, count),
      leftDx: new Float32Array(bytes.buffer, count * 12, count),
      leftDy: new Float32Array(bytes.buffer, count * 16, count),
      rightDx: new Float32Array(bytes.buffer, count * 20, count),
      rightDy: new Float32Array(bytes.buffer, count * 24, count),
      interpolation: new Uint8Array(bytes.buffer, count * 28, count),
    };
    for (let k = 0; k < count; k++) {
      const finite = [keys.times, keys.values, keys.leftDx, keys.leftDy, keys.rightDx, keys.rightDy].every((a) =>
        Number.isFinite(a[k]!),
      );
      if (!finite || (k > 0 && keys.times[k]! < keys.times[k - 1]!) || keys.interpolation[k]! > 3)
        fail(
          'VALO_RANGE',
          `${what} key ${k} has a time out of order, a value that is not finite or an unknown interpolation.`,
        );
    }
    return new AnimationCurve(keys, { pre, post, defaultValue });
  };
  const triple = (x: unknown, what: string): CurveTriple | null => {
    if (x === undefined) return null;
    if (!Array.isArray(x) || x.length !== 3) fail('VALO_JSON', `${what} is not a list of 3 curves.`);
    return (x as unknown[]).map((c, k) =>
      c === null ? null : curve(c, `${what} ${'XYZ'[k]}`),
    ) as unknown as CurveTriple;
  };
  const trackList = (c: Json, key: string, what: string): Json[] => listIn(c, key, what) as Json[];
  const nodeWith = (x: unknown, what: string, has: (n: Node) => boolean, needs: string): Node => {
    const node = nodes[index(x, nodes.length, what, 'the file')]!;
    return has(node) ? node : fail('VALO_RANGE', `${what} names node ${node.name}, which has no ${needs}.`);
  };
  scene.clips = clipList.map((entry, i) => {
    const c = object(entry, `clip ${i}`);
    const name = str(c, 'name', `clip ${i}`);
    const what = `clip ${i} (${name})`;
    const start = num(c.start, `${what} start`);
    const duration = num(c.duration, `${what} duration`);
    if (duration < 0) fail('VALO_RANGE', `${what} duration is ${duration}; it must be at least 0.`);
    const frameRate = num(c.frameRate, `${what} frameRate`);
    if (!(frameRate > 0)) fail('VALO_RANGE', `${what} frameRate is ${frameRate}; it must be more than 0.`);
    const transforms = trackList(c, 'transforms', what).map((x, k): TransformTrack => {
      const t = object(x, `${what} transform ${k}`);
      const at = `${what} transform ${k}`;
      const node = nodeWith(t.node, `${at} node`, (n) => !!n.rig, 'rig');
      return {
        node,
        rig: node.rig!,
        translation: triple(t.translation, `${at} translation`),
        rotation: triple(t.rotation, `${at} rotation`),
        scale: triple(t.scale, `${at} scale`),
      };
    });
    const weights = trackList(c, 'weights', what).map((x, k): WeightTrack => {
      const w = object(x, `${what} weight ${k}`);
      const at = `${what} weight ${k}`;
      const mesh = meshes[index(w.mesh, meshes.length, `${at} mesh`, 'the file')]!;
      const target = index(
        w.target,
        mesh.morphTargets?.length ?? 0,
        `${at} target`,
        `mesh ${mesh.name}'s blend shapes`,
      );
      return { mesh, target, curve: curve(w.curve, `${at} curve`) };
    });
    const lightTracks = trackList(c, 'lights', what).map((x, k) => {
      const l = object(x, `${what} light ${k}`);
      const at = `${what} light ${k}`;
      const node = nodeWith(l.node, `${at} node`, (n) => !!n.light, 'light');
      return {
        light: node.light!,
        intensity: l.intensity === undefined ? null : curve(l.intensity, `${at} intensity`),
        color: triple(l.color, `${at} color`),
      };
    });
    const cameraTracks = trackList(c, 'cameras', what).map((x, k) => {
      const k2 = object(x, `${what} camera ${k}`);
      const at = `${what} camera ${k}`;
      const node = nodeWith(k2.node, `${at} node`, (n) => !!n.camera, 'camera');
      return { camera: node.camera!, fov: curve(k2.fov, `${at} fov`) };
    });
    return new Clip({
      name,
      start,
      duration,
      frameRate,
      transforms,
      weights,
      lights: lightTracks,
      cameras: cameraTracks,
    });
  });

  scene.updateWorldMatrix();
  // Deformed meshes in the pose the file's node matrices give.
  deformAll(scene);
  return { scene, version, document: doc as unknown as ValoDocument };
}

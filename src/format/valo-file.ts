// The .valo scene file (native/FORMAT.md): a 32-byte header, a JSON scene description and
// one binary chunk of GPU-ready buffers, each aligned to 16 bytes. Both cores read it; the
// TS core writes it. Reading parses the JSON only: vertex and index data are views of the
// file's own bytes, uploaded as they are.
import { mat4 } from 'gl-matrix';
import { ValoError } from '../errors.js';
import { imageSize, isRawImage, type ImageSource, type RawImage } from '../gl/image-source.js';
import { buildMipChain } from '../image/mipmaps.js';
import type { AttributeType, VertexAttribute } from '../gl/vertex-array.js';
import type { Bounds } from '../scene/bounds.js';
import { Camera } from '../scene/camera.js';
import { Geometry } from '../scene/geometry.js';
import { AmbientLight, DirectionalLight, PointLight, SpotLight, type Light } from '../scene/light.js';
import { Material, TextureSource, type MaterialMaps, type RGB } from '../scene/material.js';
import { Mesh } from '../scene/mesh.js';
import { Node } from '../scene/node.js';
import { Scene } from '../scene/scene.js';

/** "VALO", NUL, CR, LF, SUB: like PNG's signature, it shows text-mode transfers that mangled the file. */
export const VALO_MAGIC = [0x56, 0x41, 0x4c, 0x4f, 0x00, 0x0d, 0x0a, 0x1a] as const;
export const VALO_VERSION = 1;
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
  mesh?: number;
  light?: number;
  camera?: number;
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
  | { kind: 'directional'; color: RGB; intensity: number; direction: number[] }
  | { kind: 'point'; color: RGB; intensity: number; attenuation: number[] }
  | {
      kind: 'spot';
      color: RGB;
      intensity: number;
      attenuation: number[];
      direction: number[];
      innerAngle: number;
      outerAngle: number;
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
}

export interface WriteValoOptions {
  /** The file the scene came from, kept in `asset.source`. */
  source?: string;
  /**
   * RGBA8 pixels of a texture image that is not already raw pixels (an ImageBitmap, say).
   * Default: `imagePixels`, which reads them back through WebGL2 where there is one.
   */
  pixels?: (image: ImageSource) => RawImage | null;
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
      maps,
    });
    materialIndex.set(m, i);
    return i;
  };
  const mesh = (m: Mesh): number => {
    let i = meshIndex.get(m);
    if (i !== undefined) return i;
    const g = m.geometry;
    const materials = m.materials.map(material);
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
    meshIndex.set(m, i);
    return i;
  };
  const light = (l: Light): number => {
    const base = { color: [...l.color] as RGB, intensity: l.intensity };
    let out: ValoLight;
    if (l.kind === 'ambient') out = { kind: 'ambient', ...base };
    else if (l.kind === 'directional') out = { kind: 'directional', ...base, direction: [...l.direction] };
    else if (l.kind === 'point') out = { kind: 'point', ...base, attenuation: [...l.attenuation] };
    else
      out = {
        kind: 'spot',
        ...base,
        attenuation: [...l.attenuation],
        direction: [...l.direction],
        innerAngle: l.innerAngle,
        outerAngle: l.outerAngle,
      };
    doc.lights.push(out);
    return doc.lights.length - 1;
  };

  const visit = (node: Node, parent: number): void => {
    const entry: ValoNode = { name: node.name, parent, matrix: Array.from(node.localMatrix), visible: node.visible };
    if (node.mesh) entry.mesh = mesh(node.mesh);
    if (node.light) entry.light = light(node.light);
    if (node.camera) {
      const c = node.camera;
      doc.cameras.push({ projection: c.projection, fov: c.fov, near: c.near, far: c.far, orthoHeight: c.orthoHeight });
      entry.camera = doc.cameras.length - 1;
    }
    const index = doc.nodes.length;
    doc.nodes.push(entry);
    for (const c of node.children) visit(c, index);
  };
  try {
    visit(scene, -1);
  } finally {
    reader.dispose();
  }

  const json = new TextEncoder().encode(JSON.stringify(doc));
  const jsonLength = align(json.byteLength);
  const binOffset = HEADER_BYTES + jsonLength;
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
  document: ValoDocument;
}

/** The limits of native/FORMAT.md, "What a reader checks". */
export const VALO_LIMITS = {
  jsonBytes: 64 * 1024 * 1024,
  listEntries: 1_048_576,
  textureSide: 16384,
  attributes: 16,
  stride: 255,
  nodeDepth: 1024,
} as const;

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
  if (version !== VALO_VERSION)
    fail(
      'VALO_VERSION',
      `.valo version ${version}; this valo reads version ${VALO_VERSION}. Convert the model again with this version's \`npx valo convert\`.`,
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
  const spend = (n: number, what: string): void => {
    budget -= n;
    if (budget < 0)
      fail(
        'VALO_LIMIT',
        `${what} would take the bytes the file's views name past its ${binLength}-byte binary chunk (views name the same bytes more than once).`,
      );
  };

  // 3. The lists.
  const listOf = (key: string): Json[] => {
    const x = doc[key];
    if (!Array.isArray(x)) fail('VALO_JSON', `"${key}" is missing or not a list.`);
    if ((x as unknown[]).length > VALO_LIMITS.listEntries)
      fail(
        'VALO_LIMIT',
        `"${key}" has ${(x as unknown[]).length} entries; readers take at most ${VALO_LIMITS.listEntries}.`,
      );
    return x as Json[];
  };
  const lists = {
    textures: listOf('textures'),
    materials: listOf('materials'),
    meshes: listOf('meshes'),
    lights: listOf('lights'),
    cameras: listOf('cameras'),
    nodes: listOf('nodes'),
  };
  if (!lists.nodes.length) fail('VALO_JSON', 'the file has no nodes.');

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
    const slots = object(m.maps, `${what} maps`);
    const maps: MaterialMaps = {};
    for (const slot of MAP_SLOTS) {
      if (slots[slot] === undefined) continue;
      maps[slot] = textures[index(slots[slot], textures.length, `${what}'s ${slot} map`, 'the file')]!;
    }
    return new Material({ name, ambient, diffuse, specular, emissive, shininess, opacity, doubleSided, maps });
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
    return new Mesh(shape.geometry, mats, submeshes, name);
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
    if (kind === 'directional') return new DirectionalLight({ color, intensity, direction: v3('direction') });
    if (kind === 'point') return new PointLight({ color, intensity, attenuation: v3('attenuation') });
    const direction = v3('direction');
    const attenuation = v3('attenuation');
    return new SpotLight({
      color,
      intensity,
      direction,
      attenuation,
      innerAngle: num(l.innerAngle, `${what} innerAngle`),
      outerAngle: num(l.outerAngle, `${what} outerAngle`),
    });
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
    const depth = i === 0 ? 0 : depths[parent]! + 1;
    if (depth > VALO_LIMITS.nodeDepth)
      fail('VALO_LIMIT', `${what} lies ${depth} levels deep; readers take at most ${VALO_LIMITS.nodeDepth}.`);
    if (i > 0) nodes[parent]!.add(node);
    nodes.push(node);
    depths.push(depth);
  }
  scene.updateWorldMatrix();
  return { scene, document: doc as unknown as ValoDocument };
}

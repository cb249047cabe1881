// The .valo scene file (native/FORMAT.md): a 32-byte header, a JSON scene description and
// one binary chunk of GPU-ready buffers, each aligned to 16 bytes. Both cores read it; the
// TS core writes it. Reading parses the JSON only: vertex and index data are views of the
// file's own bytes, uploaded as they are.
import { mat4 } from 'gl-matrix';
import { ValoError } from '../errors.js';
import { imageSize, isRawImage, type ImageSource, type RawImage } from '../gl/image.js';
import { buildMipChain } from '../gl/mipmaps.js';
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
  /** Levels 1 and down to 1×1, each max(1, floor(size / 2)) of the one above (src/gl/mipmaps.ts). */
  mipmaps: ValoView[];
  colorSpace: 'srgb' | 'linear';
  wrapS: 'repeat' | 'clamp' | 'mirror';
  wrapT: 'repeat' | 'clamp' | 'mirror';
}

export type ValoLight =
  | { kind: 'ambient'; color: RGB; intensity: number }
  | { kind: 'directional'; color: RGB; intensity: number; direction: number[] }
  | { kind: 'point'; color: RGB; intensity: number; attenuation: number[] }
  | { kind: 'spot'; color: RGB; intensity: number; attenuation: number[]; direction: number[]; innerAngle: number; outerAngle: number };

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
      if (typeof ImageData !== 'undefined' && image instanceof ImageData) return { width: image.width, height: image.height, data: image.data };
      if (gl === undefined) gl = typeof OffscreenCanvas === 'undefined' ? null : new OffscreenCanvas(1, 1).getContext('webgl2');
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
      v = { vertices: addBytes(new Uint8Array(g.vertices)), indices: addBytes(new Uint8Array(g.indices.buffer, g.indices.byteOffset, g.indices.byteLength)) };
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
    if (!raw) throw new ValoError('VALO_TEXTURE', `texture ${t.name}: its pixels cannot be read in this environment, so it cannot be written to .valo.`);
    if (raw.data.byteLength !== raw.width * raw.height * 4) throw new ValoError('VALO_TEXTURE', `texture ${t.name}: expected ${raw.width}×${raw.height} RGBA8 pixels.`);
    i = doc.textures.length;
    doc.textures.push({
      name: t.name,
      width: raw.width,
      height: raw.height,
      pixels: addBytes(new Uint8Array(raw.data.buffer, raw.data.byteOffset, raw.data.byteLength)),
      mipmaps: (t.mipLevels ?? buildMipChain(raw, t.colorSpace)).map((l) => addBytes(new Uint8Array(l.data.buffer, l.data.byteOffset, l.data.byteLength))),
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
    else out = { kind: 'spot', ...base, attenuation: [...l.attenuation], direction: [...l.direction], innerAngle: l.innerAngle, outerAngle: l.outerAngle };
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

/**
 * Reads .valo bytes into a Scene. Damaged or foreign files throw a ValoError whose code
 * starts with VALO_ and whose message names the file and the problem.
 */
export function readValo(input: ArrayBuffer | Uint8Array, file = 'scene.valo'): ReadValoResult {
  // A plain view: Node's Buffer.slice shares memory, and we need real copies below.
  const bytes = input instanceof Uint8Array ? new Uint8Array(input.buffer, input.byteOffset, input.byteLength) : new Uint8Array(input);
  const fail = (code: string, why: string): never => {
    throw new ValoError(code, `${file}: ${why}`);
  };
  if (bytes.byteLength < HEADER_BYTES || !isValoFile(bytes)) {
    if (bytes.byteLength >= 8 && bytes[0] === 0x56 && bytes[1] === 0x41 && bytes[2] === 0x4c && bytes[3] === 0x4f) {
      fail('VALO_DAMAGED', 'the .valo signature is damaged (was the file transferred as text?). Convert the model again with `npx valo convert`.');
    }
    fail('VALO_NOT_VALO', 'not a .valo file (the signature is missing).');
  }
  const header = new DataView(bytes.buffer, bytes.byteOffset, HEADER_BYTES);
  const version = header.getUint32(8, true);
  if (version !== VALO_VERSION) fail('VALO_VERSION', `.valo version ${version}; this valo reads version ${VALO_VERSION}. Convert the model again with this version's \`npx valo convert\`.`);
  const jsonOffset = header.getUint32(16, true);
  const jsonLength = header.getUint32(20, true);
  const binOffset = header.getUint32(24, true);
  const binLength = header.getUint32(28, true);
  if (jsonOffset < HEADER_BYTES || jsonOffset + jsonLength > bytes.byteLength || binOffset % ALIGN || binOffset < jsonOffset + jsonLength || binOffset + binLength > bytes.byteLength) {
    fail('VALO_TRUNCATED', `the header's chunk sizes do not fit the file's ${bytes.byteLength} bytes; it is truncated or damaged.`);
  }
  let doc: ValoDocument;
  try {
    doc = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(jsonOffset, jsonOffset + jsonLength))) as ValoDocument;
  } catch (e) {
    return fail('VALO_JSON', `the scene description is not valid JSON (${(e as Error).message}).`);
  }
  const bin = bytes.subarray(binOffset, binOffset + binLength);
  const slice = (v: ValoView | undefined, what: string): Uint8Array => {
    if (!v || !Number.isInteger(v.offset) || !Number.isInteger(v.length) || v.offset < 0 || v.length < 0 || v.offset + v.length > binLength || v.offset % ALIGN) {
      fail('VALO_RANGE', `${what} points outside the binary chunk.`);
    }
    return bin.subarray(v!.offset, v!.offset + v!.length);
  };
  const list = <T>(x: T[] | undefined, what: string): T[] => (Array.isArray(x) ? x : fail('VALO_JSON', `"${what}" is missing or not a list.`));
  const rgb = (x: unknown, what: string): RGB => {
    if (!Array.isArray(x) || x.length !== 3 || !x.every((c) => typeof c === 'number' && Number.isFinite(c))) fail('VALO_JSON', `${what} is not an RGB triple.`);
    return [...(x as RGB)];
  };
  const num = (x: unknown, what: string): number => (typeof x === 'number' && Number.isFinite(x) ? x : fail('VALO_JSON', `${what} is not a number.`));

  const textures = list(doc.textures, 'textures').map((t, i) => {
    const what = `texture ${i} (${t.name})`;
    const w = num(t.width, `${what} width`);
    const h = num(t.height, `${what} height`);
    const data = slice(t.pixels, what);
    if (data.byteLength !== w * h * 4 || w < 1 || h < 1) fail('VALO_RANGE', `${what} has ${data.byteLength} bytes of pixels; ${w}×${h} RGBA8 needs ${w * h * 4}.`);
    const image: RawImage = { width: w, height: h, data };
    const mipLevels: RawImage[] = [];
    let [lw, lh] = [w, h];
    for (const [k, v] of list(t.mipmaps, `${what} mipmaps`).entries()) {
      [lw, lh] = [Math.max(1, lw >> 1), Math.max(1, lh >> 1)];
      const level = slice(v, `${what} mip level ${k + 1}`);
      if (level.byteLength !== lw * lh * 4) fail('VALO_RANGE', `${what} mip level ${k + 1} has ${level.byteLength} bytes; ${lw}×${lh} RGBA8 needs ${lw * lh * 4}.`);
      mipLevels.push({ width: lw, height: lh, data: level });
    }
    if (lw > 1 || lh > 1) fail('VALO_RANGE', `${what}'s mip chain stops at ${lw}×${lh}; it must go down to 1×1.`);
    return new TextureSource(image, {
      name: String(t.name),
      colorSpace: t.colorSpace === 'linear' ? 'linear' : 'srgb',
      wrapS: t.wrapS ?? 'repeat',
      wrapT: t.wrapT ?? 'repeat',
      mipLevels,
    });
  });
  const materials = list(doc.materials, 'materials').map((m, i) => {
    const what = `material ${i} (${m.name})`;
    const maps: MaterialMaps = {};
    for (const slot of MAP_SLOTS) {
      const ti = m.maps?.[slot];
      if (ti === undefined) continue;
      const t = textures[ti];
      if (!t) fail('VALO_RANGE', `${what}'s ${slot} map is texture ${ti}, but the file has ${textures.length}.`);
      maps[slot] = t;
    }
    return new Material({
      name: String(m.name),
      ambient: rgb(m.ambient, `${what} ambient`),
      diffuse: rgb(m.diffuse, `${what} diffuse`),
      specular: rgb(m.specular, `${what} specular`),
      emissive: rgb(m.emissive, `${what} emissive`),
      shininess: num(m.shininess, `${what} shininess`),
      opacity: num(m.opacity, `${what} opacity`),
      doubleSided: m.doubleSided === true,
      maps,
    });
  });
  // Meshes whose views name the same bytes share one Geometry, so one GPU buffer.
  const shared = new Map<string, Geometry>();
  const meshes = list(doc.meshes, 'meshes').map((m, i) => {
    const what = `mesh ${i} (${m.name})`;
    const vertexBytes = slice(m.vertices, `${what} vertices`);
    const indexBytes = slice(m.indices, `${what} indices`);
    const wide = m.indexType === 'uint32';
    if (!wide && m.indexType !== 'uint16') fail('VALO_JSON', `${what} has index type ${String(m.indexType)}; .valo has uint16 and uint32.`);
    if (indexBytes.byteLength !== m.indexCount * (wide ? 4 : 2)) fail('VALO_RANGE', `${what}: ${m.indexCount} indices do not fill ${indexBytes.byteLength} bytes.`);
    for (const a of list(m.attributes, `${what} attributes`)) {
      if (!ATTRIBUTE_TYPES.includes(a.type)) fail('VALO_JSON', `${what} attribute ${a.name} has unknown type ${String(a.type)}.`);
    }
    const key = JSON.stringify([m.vertices, m.indices, m.indexType, m.stride, m.attributes, m.bounds]);
    let geometry = shared.get(key);
    if (!geometry) {
      // Copies keep each buffer aligned and independent of the file's bytes.
      const vertices = vertexBytes.slice().buffer;
      const ib = indexBytes.slice().buffer;
      const indices = wide ? new Uint32Array(ib) : new Uint16Array(ib);
      const bounds: Bounds = { min: m.bounds.min.slice(0, 3) as Bounds['min'], max: m.bounds.max.slice(0, 3) as Bounds['max'] };
      try {
        geometry = new Geometry({ vertices, layout: { stride: num(m.stride, `${what} stride`), attributes: m.attributes }, indices, bounds });
      } catch (e) {
        return fail('VALO_RANGE', `${what}: ${(e as Error).message}`);
      }
      shared.set(key, geometry);
    }
    const mats = list(m.materials, `${what} materials`).map((mi) => materials[mi] ?? fail('VALO_RANGE', `${what} uses material ${mi}, but the file has ${materials.length}.`));
    try {
      return new Mesh(geometry, mats, list(m.submeshes, `${what} submeshes`).map((s) => ({ start: s.start, count: s.count, materialIndex: s.material })), String(m.name));
    } catch (e) {
      return fail('VALO_RANGE', (e as Error).message);
    }
  });
  const lights = list(doc.lights, 'lights').map((l): Light => {
    const base = { color: rgb(l.color, 'light colour'), intensity: num(l.intensity, 'light intensity') };
    const v3 = (x: number[] | undefined) => (x ? ([x[0] ?? 0, x[1] ?? 0, x[2] ?? -1] as [number, number, number]) : undefined);
    const att = (x: number[] | undefined) => (x ? ([x[0] ?? 1, x[1] ?? 0, x[2] ?? 0] as [number, number, number]) : undefined);
    switch (l.kind) {
      case 'ambient':
        return new AmbientLight(base);
      case 'directional':
        return new DirectionalLight({ ...base, ...(l.direction ? { direction: v3(l.direction)! } : {}) });
      case 'point':
        return new PointLight({ ...base, ...(l.attenuation ? { attenuation: att(l.attenuation)! } : {}) });
      case 'spot':
        return new SpotLight({ ...base, attenuation: att(l.attenuation)!, direction: v3(l.direction)!, innerAngle: l.innerAngle, outerAngle: l.outerAngle });
      default:
        return fail('VALO_JSON', `a light has unknown kind ${String((l as { kind: unknown }).kind)}.`);
    }
  });
  const cameras = list(doc.cameras, 'cameras');

  const nodes: Node[] = [];
  const scene = new Scene();
  for (const [i, n] of list(doc.nodes, 'nodes').entries()) {
    const node = i === 0 ? scene : new Node();
    node.name = String(n.name ?? '');
    if (!Array.isArray(n.matrix) || n.matrix.length !== 16 || !n.matrix.every((x) => Number.isFinite(x))) fail('VALO_JSON', `node ${i} (${node.name}) has no 16-number matrix.`);
    node.matrix = mat4.clone(n.matrix as unknown as mat4);
    node.visible = n.visible !== false;
    if (n.mesh !== undefined) node.mesh = meshes[n.mesh] ?? fail('VALO_RANGE', `node ${i} uses mesh ${n.mesh}, but the file has ${meshes.length}.`);
    if (n.light !== undefined) node.light = lights[n.light] ?? fail('VALO_RANGE', `node ${i} uses light ${n.light}, but the file has ${lights.length}.`);
    if (n.camera !== undefined) {
      const c = cameras[n.camera] ?? fail('VALO_RANGE', `node ${i} uses camera ${n.camera}, but the file has ${cameras.length}.`);
      node.camera = new Camera({ projection: c.projection, fov: c.fov, near: c.near, far: c.far, orthoHeight: c.orthoHeight });
    }
    if (i > 0) {
      const parent = nodes[n.parent];
      if (!parent) fail('VALO_RANGE', `node ${i} (${node.name}) has parent ${n.parent}; parents must come first.`);
      parent!.add(node);
    } else if (n.parent !== -1) fail('VALO_JSON', 'the first node must be the root (parent -1).');
    nodes.push(node);
  }
  if (!nodes.length) fail('VALO_JSON', 'the file has no nodes.');
  scene.updateWorldMatrix();
  return { scene, document: doc };
}

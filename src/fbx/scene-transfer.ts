import type { ImageSource } from '../gl/image-source.js';
import type { VertexLayout } from '../gl/vertex-array.js';
import type { Bounds } from '../scene/bounds.js';
import { Camera, type CameraOptions } from '../scene/camera.js';
import { Geometry } from '../scene/geometry.js';
import { AmbientLight, DirectionalLight, PointLight, SpotLight, type Light } from '../scene/light.js';
import { Material, TextureSource, type MaterialMaps, type RGB } from '../scene/material.js';
import { Mesh, type MorphTarget, type Submesh } from '../scene/mesh.js';
import { Node } from '../scene/node.js';

/** A scene as plain data and transferable buffers: how a worker hands its result to the page. */
export interface PackedScene {
  nodes: PackedNode[];
  meshes: PackedMesh[];
  materials: PackedMaterial[];
  textures: PackedTexture[];
}

export interface PackedNode {
  name: string;
  parent: number;
  matrix: number[] | null;
  position: number[];
  rotation: number[];
  scale: number[];
  visible: boolean;
  mesh?: number;
  light?: {
    kind: Light['kind'];
    color: RGB;
    intensity: number;
    direction?: [number, number, number];
    attenuation?: [number, number, number];
    innerAngle?: number;
    outerAngle?: number;
  };
  camera?: CameraOptions;
}

export interface PackedMesh {
  name: string;
  vertices: ArrayBuffer;
  layout: VertexLayout;
  indices: Uint16Array | Uint32Array;
  bounds: { min: number[]; max: number[] };
  submeshes: Submesh[];
  materials: number[];
  skin?: { bones: number[]; inverseBindMatrices: Float32Array; bindMatrix: Float32Array };
  morphTargets?: MorphTarget[];
}

export interface PackedMaterial {
  name: string;
  ambient: RGB;
  diffuse: RGB;
  specular: RGB;
  emissive: RGB;
  shininess: number;
  opacity: number;
  doubleSided: boolean;
  maps: Partial<Record<keyof MaterialMaps, number>>;
}

export interface PackedTexture {
  name: string;
  image: ImageSource;
  colorSpace: TextureSource['colorSpace'];
  wrapS: TextureSource['wrapS'];
  wrapT: TextureSource['wrapT'];
}

/** Flattens the trees under `roots`; returns the data, the buffers to transfer, and each root's index. */
export function packScene(roots: Node[]): { packed: PackedScene; transfer: Transferable[]; rootIndices: number[] } {
  const packed: PackedScene = { nodes: [], meshes: [], materials: [], textures: [] };
  const transfer = new Set<Transferable>();
  const nodeIndex = new Map<Node, number>();
  const meshIndex = new Map<Mesh, number>();
  const materialIndex = new Map<Material, number>();
  const textureIndex = new Map<TextureSource, number>();
  const geometryBuffers = new Map<Geometry, ArrayBuffer>();

  const texture = (t: TextureSource): number => {
    let i = textureIndex.get(t);
    if (i === undefined) {
      i =
        packed.textures.push({
          name: t.name,
          image: t.image,
          colorSpace: t.colorSpace,
          wrapS: t.wrapS,
          wrapT: t.wrapT,
        }) - 1;
      textureIndex.set(t, i);
      const img = t.image as ImageSource & { data?: Uint8Array | Uint8ClampedArray };
      if (typeof ImageBitmap !== 'undefined' && t.image instanceof ImageBitmap) transfer.add(t.image);
      else if (img.data) transfer.add(img.data.buffer as ArrayBuffer);
    }
    return i;
  };
  const material = (m: Material): number => {
    let i = materialIndex.get(m);
    if (i === undefined) {
      const maps: PackedMaterial['maps'] = {};
      for (const [slot, t] of Object.entries(m.maps) as [keyof MaterialMaps, TextureSource | undefined][])
        if (t) maps[slot] = texture(t);
      i =
        packed.materials.push({
          name: m.name,
          ambient: m.ambient,
          diffuse: m.diffuse,
          specular: m.specular,
          emissive: m.emissive,
          shininess: m.shininess,
          opacity: m.opacity,
          doubleSided: m.doubleSided,
          maps,
        }) - 1;
      materialIndex.set(m, i);
    }
    return i;
  };
  const visit = (n: Node, parent: number): void => {
    const index = packed.nodes.length;
    nodeIndex.set(n, index);
    const p: PackedNode = {
      name: n.name,
      parent,
      matrix: n.matrix ? Array.from(n.matrix) : null,
      position: Array.from(n.position),
      rotation: Array.from(n.rotation),
      scale: Array.from(n.scale),
      visible: n.visible,
    };
    if (n.light) {
      const l = n.light as Light & Partial<SpotLight>;
      p.light = {
        kind: l.kind,
        color: l.color,
        intensity: l.intensity,
        ...(l.direction ? { direction: l.direction } : {}),
        ...(l.attenuation ? { attenuation: l.attenuation } : {}),
        ...(l.innerAngle !== undefined ? { innerAngle: l.innerAngle, outerAngle: l.outerAngle! } : {}),
      };
    }
    if (n.camera) {
      const c = n.camera;
      p.camera = {
        projection: c.projection,
        fov: c.fov,
        near: c.near,
        far: c.far,
        aspect: c.aspect,
        orthoHeight: c.orthoHeight,
        position: [...c.position] as [number, number, number],
        target: [...c.target] as [number, number, number],
        up: [...c.up] as [number, number, number],
      };
    }
    packed.nodes.push(p);
    for (const c of n.children) visit(c, index);
  };
  const rootIndices = roots.map((r) => {
    const i = packed.nodes.length;
    visit(r, -1);
    return i;
  });
  // Meshes after nodes, so skins can name their bones.
  for (const [n, i] of nodeIndex) {
    const m = n.mesh;
    if (!m) continue;
    let mi = meshIndex.get(m);
    if (mi === undefined) {
      const g = m.geometry;
      let vertices = geometryBuffers.get(g);
      if (!vertices) {
        vertices = g.vertices;
        geometryBuffers.set(g, vertices);
        transfer.add(vertices);
        transfer.add(g.indices.buffer as ArrayBuffer);
      }
      mi =
        packed.meshes.push({
          name: m.name,
          vertices,
          layout: g.layout,
          indices: g.indices,
          bounds: { min: Array.from(g.bounds.min), max: Array.from(g.bounds.max) },
          submeshes: m.submeshes,
          materials: m.materials.map(material),
          ...(m.skin
            ? {
                skin: {
                  bones: m.skin.bones.map((b) => nodeIndex.get(b) ?? i),
                  inverseBindMatrices: m.skin.inverseBindMatrices,
                  bindMatrix: m.skin.bindMatrix,
                },
              }
            : {}),
          ...(m.morphTargets ? { morphTargets: m.morphTargets } : {}),
        }) - 1;
      meshIndex.set(m, mi);
    }
    packed.nodes[i]!.mesh = mi;
  }
  return { packed, transfer: [...transfer], rootIndices };
}

export function unpackScene(p: PackedScene): Node[] {
  const textures = p.textures.map(
    (t) => new TextureSource(t.image, { name: t.name, colorSpace: t.colorSpace, wrapS: t.wrapS, wrapT: t.wrapT }),
  );
  const materials = p.materials.map((m) => {
    const maps: MaterialMaps = {};
    for (const [slot, i] of Object.entries(m.maps) as [keyof MaterialMaps, number][]) maps[slot] = textures[i]!;
    return new Material({ ...m, maps });
  });
  const geometries = new Map<ArrayBuffer, Geometry>();
  const nodes = p.nodes.map((n) => {
    const node = new Node({
      name: n.name,
      position: n.position as [number, number, number],
      rotation: n.rotation as [number, number, number, number],
      scale: n.scale as [number, number, number],
    });
    node.matrix = n.matrix ? (Float32Array.from(n.matrix) as unknown as Node['matrix']) : null;
    node.visible = n.visible;
    if (n.light) node.light = makeLight(n.light);
    if (n.camera) node.camera = new Camera(n.camera);
    return node;
  });
  const meshes = p.meshes.map((m) => {
    let g = geometries.get(m.vertices);
    if (!g) {
      const bounds: Bounds = {
        min: Float32Array.from(m.bounds.min) as Bounds['min'],
        max: Float32Array.from(m.bounds.max) as Bounds['max'],
      };
      g = new Geometry({ vertices: m.vertices, layout: m.layout, indices: m.indices, bounds });
      geometries.set(m.vertices, g);
    }
    const mesh = new Mesh(
      g,
      m.materials.map((i) => materials[i]!),
      m.submeshes,
      m.name,
    );
    if (m.skin)
      mesh.skin = {
        bones: m.skin.bones.map((i) => nodes[i]!),
        inverseBindMatrices: m.skin.inverseBindMatrices,
        bindMatrix: m.skin.bindMatrix,
      };
    if (m.morphTargets) mesh.morphTargets = m.morphTargets;
    return mesh;
  });
  const roots: Node[] = [];
  p.nodes.forEach((n, i) => {
    const node = nodes[i]!;
    if (n.mesh !== undefined) node.mesh = meshes[n.mesh];
    if (n.parent >= 0) nodes[n.parent]!.add(node);
    else roots.push(node);
  });
  return roots;
}

function makeLight(l: NonNullable<PackedNode['light']>): Light {
  switch (l.kind) {
    case 'ambient':
      return new AmbientLight(l);
    case 'directional':
      return new DirectionalLight(l);
    case 'point':
      return new PointLight(l);
    default:
      return new SpotLight(l);
  }
}

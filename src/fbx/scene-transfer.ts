import type { ImageSource } from '../gl/image-source.js';
import type { VertexLayout } from '../gl/vertex-array.js';
import type { Bounds } from '../scene/bounds.js';
import { Camera, type CameraOptions } from '../scene/camera.js';
import { Geometry } from '../scene/geometry.js';
import { AmbientLight, DirectionalLight, PointLight, SpotLight, type Light } from '../scene/light.js';
import { Material, TextureSource, type MaterialMaps, type RGB } from '../scene/material.js';
import { Mesh, type MorphTarget, type SkinningMethod, type Submesh } from '../scene/mesh.js';
import { Node } from '../scene/node.js';
import { Clip, type CurveTriple } from '../scene/clip.js';
import { AnimationCurve, type CurveKeys, type Extrapolation } from '../scene/curve.js';
import { deformAll } from '../scene/deform.js';
import type { TransformRig } from '../scene/transform-rig.js';

/** A scene as plain data and transferable buffers: how a worker hands its result to the page. */
export interface PackedScene {
  nodes: PackedNode[];
  meshes: PackedMesh[];
  materials: PackedMaterial[];
  textures: PackedTexture[];
  clips: PackedClip[];
}

export interface PackedCurve {
  keys: CurveKeys;
  pre: Extrapolation;
  post: Extrapolation;
  defaultValue: number;
}

type PackedTriple = (PackedCurve | null)[] | null;

/** A clip with its targets as indices: nodes into `nodes`, meshes into `meshes`. */
export interface PackedClip {
  /** The root (index into the roots packed) whose file the clip belongs to. */
  file: number;
  name: string;
  start: number;
  duration: number;
  frameRate: number;
  transforms: {
    node: number;
    rig: TransformRig;
    translation: PackedTriple;
    rotation: PackedTriple;
    scale: PackedTriple;
  }[];
  weights: { mesh: number; target: number; curve: PackedCurve }[];
  lights: { node: number; intensity: PackedCurve | null; color: PackedTriple }[];
  cameras: { node: number; fov: PackedCurve }[];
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
  /** The FBX transform the matrix was composed from, which clips recompose (scene/transform-rig.ts). */
  rig?: TransformRig;
}

export interface PackedMesh {
  name: string;
  vertices: ArrayBuffer;
  layout: VertexLayout;
  indices: Uint16Array | Uint32Array;
  bounds: { min: number[]; max: number[] };
  submeshes: Submesh[];
  materials: number[];
  skin?: { bones: number[]; bindTransforms: Float32Array; method: SkinningMethod };
  morphTargets?: MorphTarget[];
  morphWeights?: Float32Array;
  /** `vertices` is the undeformed base: the mesh draws a copy, deformed once unpacked. */
  deformable?: boolean;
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

/** Flattens the trees under `roots` and the clips of each; returns the data, the buffers to transfer, and each root's index. */
export function packScene(
  roots: Node[],
  clips: readonly (readonly Clip[])[] = [],
): { packed: PackedScene; transfer: Transferable[]; rootIndices: number[] } {
  const packed: PackedScene = { nodes: [], meshes: [], materials: [], textures: [], clips: [] };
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
    if (n.rig) p.rig = n.rig;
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
      const g = m.base ?? m.geometry;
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
                  bindTransforms: m.skin.bindTransforms,
                  method: m.skin.method,
                },
              }
            : {}),
          ...(m.morphTargets ? { morphTargets: m.morphTargets } : {}),
          ...(m.morphWeights ? { morphWeights: m.morphWeights } : {}),
          ...(m.base ? { deformable: true } : {}),
        }) - 1;
      meshIndex.set(m, mi);
    }
    packed.nodes[i]!.mesh = mi;
  }
  const curve = (c: AnimationCurve | null): PackedCurve | null =>
    c && { keys: c.keys, pre: c.pre, post: c.post, defaultValue: c.defaultValue };
  const triple = (t: CurveTriple | null): PackedTriple => t && t.map(curve);
  const nodeOf = (n: Node) => nodeIndex.get(n) ?? -1;
  const holderOf = (has: (n: Node) => boolean) => {
    for (const [n, i] of nodeIndex) if (has(n)) return i;
    return undefined;
  };
  clips.forEach((list, file) => {
    for (const c of list)
      packed.clips.push({
        file,
        name: c.name,
        start: c.start,
        duration: c.duration,
        frameRate: c.frameRate,
        transforms: c.transforms.map((t) => ({
          node: nodeOf(t.node),
          rig: t.rig,
          translation: triple(t.translation),
          rotation: triple(t.rotation),
          scale: triple(t.scale),
        })),
        weights: c.weights.map((w) => ({
          mesh: meshIndex.get(w.mesh) ?? -1,
          target: w.target,
          curve: curve(w.curve)!,
        })),
        lights: c.lights.flatMap((l) => {
          const node = holderOf((n) => n.light === l.light);
          return node === undefined ? [] : [{ node, intensity: curve(l.intensity), color: triple(l.color) }];
        }),
        cameras: c.cameras.flatMap((k) => {
          const node = holderOf((n) => n.camera === k.camera);
          return node === undefined ? [] : [{ node, fov: curve(k.fov)! }];
        }),
      });
  });
  return { packed, transfer: [...transfer], rootIndices };
}

/** The packed trees rebuilt, each root with its clips, deformed meshes posed as they were. */
export function unpackScene(p: PackedScene): { roots: Node[]; clips: Clip[][] } {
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
    if (n.rig) node.rig = n.rig;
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
      m.deformable ? g.copy() : g,
      m.materials.map((i) => materials[i]!),
      m.submeshes,
      m.name,
    );
    if (m.deformable) mesh.base = g;
    if (m.skin)
      mesh.skin = {
        bones: m.skin.bones.map((i) => nodes[i]!),
        bindTransforms: m.skin.bindTransforms,
        method: m.skin.method,
      };
    if (m.morphTargets) mesh.morphTargets = m.morphTargets;
    if (m.morphWeights) mesh.morphWeights = m.morphWeights;
    return mesh;
  });
  const roots: Node[] = [];
  p.nodes.forEach((n, i) => {
    const node = nodes[i]!;
    if (n.mesh !== undefined) node.mesh = meshes[n.mesh];
    if (n.parent >= 0) nodes[n.parent]!.add(node);
    else roots.push(node);
  });
  for (const r of roots) {
    r.updateWorldMatrix();
    deformAll(r);
  }
  const curve = (c: PackedCurve | null) => c && new AnimationCurve(c.keys, c);
  const triple = (t: PackedTriple): CurveTriple | null => t && ([curve(t[0]!), curve(t[1]!), curve(t[2]!)] as const);
  const clips: Clip[][] = roots.map(() => []);
  for (const c of p.clips ?? [])
    clips[c.file]?.push(
      new Clip({
        ...c,
        transforms: c.transforms.flatMap((t) =>
          nodes[t.node]
            ? [
                {
                  ...t,
                  node: nodes[t.node]!,
                  translation: triple(t.translation),
                  rotation: triple(t.rotation),
                  scale: triple(t.scale),
                },
              ]
            : [],
        ),
        weights: c.weights.flatMap((w) =>
          meshes[w.mesh] ? [{ mesh: meshes[w.mesh]!, target: w.target, curve: curve(w.curve)! }] : [],
        ),
        lights: c.lights.flatMap((l) =>
          nodes[l.node]?.light
            ? [{ light: nodes[l.node]!.light!, intensity: curve(l.intensity), color: triple(l.color) }]
            : [],
        ),
        cameras: c.cameras.flatMap((k) =>
          nodes[k.node]?.camera ? [{ camera: nodes[k.node]!.camera!, fov: curve(k.fov)! }] : [],
        ),
      }),
    );
  return { roots, clips };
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

// The GPU side of a scene: one set of buffers and a vertex array per Geometry, one texture
// per TextureSource, and the count of live bytes. Resources follow the scene: release()
// deletes what a scene, node, mesh, geometry or texture had on the GPU, and what the page
// drops without releasing goes once the garbage collector has taken it.
import { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { DataTexture } from '../gl/data-texture.js';
import { Texture, canCompress, type TextureBlocks } from '../gl/texture.js';
import { encodeTexture, encodeTextureSync } from '../image/compress.js';
import { VertexArray } from '../gl/vertex-array.js';
import { ATTRIBUTE_LOCATIONS, type Geometry } from '../scene/geometry.js';
import type { TextureSource } from '../scene/material.js';
import type { Mesh } from '../scene/mesh.js';
import { Node } from '../scene/node.js';
import { heightMapImage } from './height-map.js';
import { expandForWireframe } from './wireframe.js';

export interface GpuGeometry {
  id: number;
  /** The geometry's version its vertex buffer holds. */
  version: number;
  vertices: Buffer;
  indices: Buffer;
  vao: VertexArray;
  wire?: { vertices: Buffer; vao: VertexArray; count: number };
}

/** What can be released: a whole scene or subtree, a mesh, a geometry or a texture. */
export type Releasable = Node | Mesh | Geometry | TextureSource;

export type Allocation = Buffer | Texture | DataTexture;

export interface TextureSettings {
  anisotropy: number;
  compressTextures: boolean;
}

/** The textures a subtree's meshes use, and their geometries. */
function contents(target: Releasable): { geometries: Set<Geometry>; textures: Set<TextureSource>; meshes: Set<Mesh> } {
  const geometries = new Set<Geometry>();
  const textures = new Set<TextureSource>();
  const meshes = new Set<Mesh>();
  const addMesh = (m: Mesh) => {
    meshes.add(m);
    geometries.add(m.geometry);
    if (m.base) geometries.add(m.base);
    for (const mat of m.materials) for (const t of Object.values(mat.maps)) if (t) textures.add(t);
  };
  if (target instanceof Node) {
    // Hidden nodes too: their meshes were uploaded when they last showed.
    const stack: Node[] = [target];
    while (stack.length) {
      const n = stack.pop()!;
      if (n.mesh) addMesh(n.mesh);
      stack.push(...n.children);
    }
  } else if ('submeshes' in target) addMesh(target);
  else if ('layout' in target) geometries.add(target);
  else textures.add(target);
  return { geometries, textures, meshes };
}

export class GpuResources {
  private allocations = new Set<Allocation>();
  private geometries = new WeakMap<Geometry, GpuGeometry>();
  private textures = new WeakMap<TextureSource, Texture>();
  /** Blocks encoded ahead of the upload (Renderer.prepare with compressTextures). */
  encoded = new WeakMap<TextureSource, TextureBlocks>();
  private nextGeometryId = 1;
  private heightMapTexture: Texture | null = null;
  /** Each skinned mesh's bone matrices for the GPU (render/skinning.ts). */
  private bones = new WeakMap<Mesh, DataTexture>();
  /** Each blend-shaped mesh's offsets for the GPU, made once (render/skinning.ts). */
  private morphs = new WeakMap<Mesh, DataTexture>();
  /** GL objects whose owner the garbage collector took; deleted at the next sweep(). */
  private collected: (GpuGeometry | Texture | DataTexture)[] = [];
  private registry = new FinalizationRegistry<GpuGeometry | Texture | DataTexture>((held) => this.collected.push(held));

  /** Called before a geometry's buffers go, so the caches built on them go first. */
  onGeometryReleased: (g: Geometry | null, gpu: GpuGeometry) => void = () => {};

  constructor(
    private readonly ctx: GLContext,
    private readonly settings: TextureSettings,
  ) {}

  /** Counts `r` as live until forget(). */
  track<T extends Allocation>(r: T): T {
    this.allocations.add(r);
    return r;
  }

  /** Deletes `r`'s GL object and stops counting it. */
  forget(r: Allocation): void {
    this.allocations.delete(r);
    r.dispose();
  }

  /** Bytes of every live buffer and texture: what was allocated less what was freed. */
  bytes(): number {
    let n = 0;
    for (const r of this.allocations) if (r.handle) n += r.byteLength;
    return n;
  }

  geometry(g: Geometry): GpuGeometry {
    let gpu = this.geometries.get(g);
    if (!gpu) {
      const vertices = this.track(new Buffer(this.ctx, { kind: 'vertex', data: g.vertices }));
      const indices = this.track(new Buffer(this.ctx, { kind: 'index', data: g.indices }));
      const vao = new VertexArray(this.ctx, { layout: g.layout, vertices, indices, locations: ATTRIBUTE_LOCATIONS });
      gpu = { id: this.nextGeometryId++, version: g.version, vertices, indices, vao };
      this.geometries.set(g, gpu);
      this.registry.register(g, gpu, gpu);
    } else if (gpu.version !== g.version) {
      // A deformed mesh's pose: the same buffer, its data replaced; the wireframe copy is made again.
      gpu.vertices.update(new Uint8Array(g.vertices));
      gpu.version = g.version;
      if (gpu.wire) {
        this.forget(gpu.wire.vertices);
        gpu.wire.vao.dispose();
        delete gpu.wire;
      }
    }
    return gpu;
  }

  hasGeometry(g: Geometry): boolean {
    return this.geometries.has(g);
  }

  /** The geometry's triangles apart, with barycentric edges (the wireframe overlay). */
  wire(g: Geometry, gpu: GpuGeometry): NonNullable<GpuGeometry['wire']> {
    if (!gpu.wire) {
      const w = expandForWireframe(g);
      const vertices = this.track(new Buffer(this.ctx, { kind: 'vertex', data: w.vertices }));
      const vao = new VertexArray(this.ctx, { layout: w.layout, vertices, locations: ATTRIBUTE_LOCATIONS });
      gpu.wire = { vertices, vao, count: w.count };
    }
    return gpu.wire;
  }

  texture(source: TextureSource): Texture {
    let t = this.textures.get(source);
    if (!t) {
      const blocks = this.encoded.get(source);
      t = this.track(
        new Texture(this.ctx, {
          source: source.image,
          colorSpace: source.colorSpace,
          wrapS: source.wrapS,
          wrapT: source.wrapT,
          name: source.name,
          anisotropy: this.settings.anisotropy,
          compress: this.settings.compressTextures && source.colorSpace === 'srgb',
          encoder: encodeTextureSync,
          ...(blocks ? { blocks } : {}),
          ...(source.mipLevels ? { mipLevels: source.mipLevels } : {}),
        }),
      );
      this.textures.set(source, t);
      this.encoded.delete(source);
      this.registry.register(source, t, t);
    }
    return t;
  }

  /** The mesh's bone texture holding `data` (four texels a bone), made or grown as needed. */
  boneTexture(mesh: Mesh, data: Float32Array): DataTexture {
    const texels = data.length / 4;
    let t = this.bones.get(mesh);
    if (t && t.texels >= texels) {
      t.update(data);
      return t;
    }
    if (t) {
      this.registry.unregister(t);
      this.forget(t);
    }
    t = this.track(new DataTexture(this.ctx, texels, data));
    this.bones.set(mesh, t);
    this.registry.register(mesh, t, t);
    return t;
  }

  /** The mesh's blend-shape texture, made from `data()` the first time it is asked for. */
  morphTexture(mesh: Mesh, data: () => Float32Array): DataTexture {
    let t = this.morphs.get(mesh);
    if (t) return t;
    const d = data();
    t = this.track(new DataTexture(this.ctx, d.length / 4, d));
    this.morphs.set(mesh, t);
    this.registry.register(mesh, t, t);
    return t;
  }

  hasTexture(source: TextureSource): boolean {
    return this.textures.has(source);
  }

  /** The height texture user stages sample as uHeightMap (render/height-map.ts). */
  heightMap(): Texture {
    this.heightMapTexture ??= this.track(
      new Texture(this.ctx, {
        source: heightMapImage(),
        colorSpace: 'linear',
        mipmaps: false,
        minFilter: 'linear',
        magFilter: 'linear',
        wrapS: 'repeat',
        wrapT: 'repeat',
        name: 'height map',
      }),
    );
    return this.heightMapTexture;
  }

  /**
   * Encodes, a slice at a time, the blocks of the colour maps under `root` that are not on
   * the GPU yet (compressTextures), so the first draw uploads them rather than encoding.
   */
  async encodeMaps(root: Node): Promise<void> {
    if (!this.settings.compressTextures) return;
    const pending = new Set<TextureSource>();
    root.traverse((n) => {
      for (const m of n.mesh?.materials ?? [])
        for (const source of Object.values(m.maps)) {
          if (
            source &&
            source.colorSpace === 'srgb' &&
            !this.hasTexture(source) &&
            !this.encoded.has(source) &&
            canCompress(this.ctx.caps, source.image, 'srgb')
          )
            pending.add(source);
        }
    });
    for (const source of pending) {
      // A render() meanwhile may have made the texture itself; a lost context waits for its restore.
      if (this.ctx.isLost) return;
      if (this.hasTexture(source)) continue;
      const blocks = await encodeTexture(this.ctx.caps, source.image, {
        colorSpace: 'srgb',
        ...(source.mipLevels ? { mipLevels: source.mipLevels } : {}),
      });
      if (blocks && !this.hasTexture(source)) this.encoded.set(source, blocks);
    }
  }

  /**
   * Deletes what `target` has on the GPU: for a node, every mesh below it (hidden ones too),
   * their geometries and their materials' textures. Returns the bytes freed. Anything
   * released that is drawn again is uploaded again.
   */
  release(target: Releasable): number {
    const before = this.bytes();
    const { geometries, textures, meshes } = contents(target);
    for (const m of meshes)
      for (const map of [this.bones, this.morphs]) {
        const t = map.get(m);
        if (!t) continue;
        map.delete(m);
        this.registry.unregister(t);
        this.forget(t);
      }
    for (const g of geometries) {
      const gpu = this.geometries.get(g);
      if (!gpu) continue;
      this.geometries.delete(g);
      this.registry.unregister(gpu);
      this.dropGeometry(g, gpu);
    }
    for (const s of textures) {
      this.encoded.delete(s);
      const t = this.textures.get(s);
      if (!t) continue;
      this.textures.delete(s);
      this.registry.unregister(t);
      this.forget(t);
    }
    return before - this.bytes();
  }

  /** Deletes what belonged to geometries and textures the garbage collector has taken. */
  sweep(): void {
    if (!this.collected.length) return;
    for (const held of this.collected.splice(0)) {
      if (held instanceof Texture || held instanceof DataTexture) this.forget(held);
      else this.dropGeometry(null, held);
    }
  }

  private dropGeometry(g: Geometry | null, gpu: GpuGeometry): void {
    this.onGeometryReleased(g, gpu);
    gpu.vao.dispose();
    this.forget(gpu.vertices);
    this.forget(gpu.indices);
    if (gpu.wire) {
      gpu.wire.vao.dispose();
      this.forget(gpu.wire.vertices);
    }
  }

  /** Forgets everything; the context's own dispose() deletes the GL objects. */
  clear(): void {
    this.allocations.clear();
    this.geometries = new WeakMap();
    this.textures = new WeakMap();
    this.bones = new WeakMap();
    this.morphs = new WeakMap();
    this.encoded = new WeakMap();
    this.collected = [];
    this.heightMapTexture = null;
  }
}

import type { ColorSpace, ImageSource, RawImage } from '../gl/image-source.js';
import type { Wrap } from '../gl/texture.js';

export type RGB = [number, number, number];

/** An image for a material map, before it is on the GPU. The renderer uploads it on first use. */
export class TextureSource {
  readonly image: ImageSource;
  name: string;
  colorSpace: ColorSpace;
  wrapS: Wrap;
  wrapT: Wrap;
  /** A ready-made mip chain (levels 1 and down), as .valo files carry; otherwise the GPU builds one. */
  mipLevels?: RawImage[];
  constructor(
    image: ImageSource,
    o: { name?: string; colorSpace?: ColorSpace; wrapS?: Wrap; wrapT?: Wrap; mipLevels?: RawImage[] } = {},
  ) {
    this.image = image;
    this.name = o.name ?? 'texture';
    this.colorSpace = o.colorSpace ?? 'srgb';
    this.wrapS = o.wrapS ?? 'repeat';
    this.wrapT = o.wrapT ?? 'repeat';
    if (o.mipLevels) this.mipLevels = o.mipLevels;
  }
}

export interface MaterialMaps {
  diffuse?: TextureSource;
  normal?: TextureSource;
  /** A height map; the shaders turn its slope into a normal perturbation. */
  bump?: TextureSource;
  specular?: TextureSource;
  emissive?: TextureSource;
  opacity?: TextureSource;
}

export interface MaterialOptions {
  name?: string;
  /** ka; defaults to the diffuse colour. */
  ambient?: RGB;
  /** kd, linear RGB. */
  diffuse?: RGB;
  /** ks. */
  specular?: RGB;
  emissive?: RGB;
  /** α, the Phong exponent. */
  shininess?: number;
  opacity?: number;
  maps?: MaterialMaps;
  doubleSided?: boolean;
  /**
   * Shows only the shadows that fall on it, as black of this material's opacity where fully
   * shadowed, and nothing elsewhere (three.js's ShadowMaterial): the ground under a model.
   * Drawn only while the renderer draws shadows.
   */
  shadowCatcher?: boolean;
}

let nextId = 1;

/** Phong parameters and maps. Colours are linear RGB in 0..1. */
export class Material {
  /** Stable id used to sort the draw list. */
  readonly id = nextId++;
  name: string;
  ambient: RGB;
  diffuse: RGB;
  specular: RGB;
  emissive: RGB;
  shininess: number;
  opacity: number;
  maps: MaterialMaps;
  doubleSided: boolean;
  shadowCatcher: boolean;

  constructor(o: MaterialOptions = {}) {
    this.name = o.name ?? 'material';
    this.diffuse = o.diffuse ?? [0.8, 0.8, 0.8];
    this.ambient = o.ambient ?? [...this.diffuse];
    this.specular = o.specular ?? [0.5, 0.5, 0.5];
    this.emissive = o.emissive ?? [0, 0, 0];
    this.shininess = o.shininess ?? 32;
    this.opacity = o.opacity ?? 1;
    this.maps = o.maps ?? {};
    this.doubleSided = o.doubleSided ?? false;
    this.shadowCatcher = o.shadowCatcher ?? false;
  }

  /** Drawn after opaque objects, back to front, with blending. */
  get transparent(): boolean {
    return this.opacity < 1 || this.maps.opacity !== undefined || this.shadowCatcher;
  }
}

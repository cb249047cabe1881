import type { GLContext, GLResource } from './context.js';
import type { RawImage } from './tga.js';
import { downscaleRaw, imageSize, isRawImage, toRawImage, type ImageSource } from './image.js';

export type Wrap = 'repeat' | 'clamp' | 'mirror';
export type Filter = 'nearest' | 'linear';
/** `srgb` colour maps are decoded to linear by the sampler; data maps (normals, masks) stay `linear`. */
export type ColorSpace = 'srgb' | 'linear';

export interface TextureOptions {
  source: ImageSource;
  colorSpace?: ColorSpace;
  mipmaps?: boolean;
  /** Levels 1 and down of a ready-made mip chain (a .valo file's), uploaded in place of generateMipmap. */
  mipLevels?: readonly RawImage[];
  wrapS?: Wrap;
  wrapT?: Wrap;
  minFilter?: Filter;
  magFilter?: Filter;
  /**
   * Anisotropic filtering, up to the device's maximum; default 1 (off), as in three.js.
   * EXT_texture_filter_anisotropic leaves its sample pattern to each implementation, so
   * above 1 the same frame differs between devices (and between valo's two cores).
   */
  anisotropy?: number;
  name?: string;
}

const WRAP: Record<Wrap, number> = { repeat: 0x2901, clamp: 0x812f, mirror: 0x8370 };

/**
 * A 2D RGBA8 texture. Images are uploaded as stored, top row first; valo's shaders sample
 * at (u, 1 - v) so UVs keep the FBX/OpenGL convention without flipping pixels (which
 * WebGL cannot do for ImageBitmap uploads anyway).
 */
export class Texture implements GLResource {
  handle: WebGLTexture | null = null;
  readonly options: Readonly<TextureOptions>;
  width = 0;
  height = 0;
  private source: ImageSource;

  constructor(
    private readonly ctx: GLContext,
    options: TextureOptions,
  ) {
    this.options = { ...options };
    this.source = this.fitToDevice(options.source);
    ctx.track(this);
    this.restore();
  }

  /** Bytes on the GPU, mip chain included. */
  get byteLength(): number {
    const base = this.width * this.height * 4;
    return this.options.mipmaps === false ? base : Math.round((base * 4) / 3);
  }

  private fitToDevice(source: ImageSource): ImageSource {
    const max = this.ctx.caps.maxTextureSize;
    const { width, height } = imageSize(source);
    if (width <= max && height <= max) return source;
    const name = this.options.name ?? 'texture';
    const scaled = downscaleRaw(toRawImage(source), max);
    this.ctx.warn(`${name}: ${width}x${height} is larger than this device's MAX_TEXTURE_SIZE of ${max}; downscaled to ${scaled.width}x${scaled.height}.`);
    return scaled;
  }

  restore(): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const o = this.options;
    this.handle = gl.createTexture();
    state.bindTextureForUpload(0, gl.TEXTURE_2D, this.handle);
    state.pixelStore(gl.UNPACK_ALIGNMENT, 1);
    state.pixelStore(gl.UNPACK_FLIP_Y_WEBGL, false);
    state.pixelStore(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    state.pixelStore(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    const internal = (o.colorSpace ?? 'srgb') === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8;
    const { width, height } = imageSize(this.source);
    this.width = width;
    this.height = height;
    const s = this.source;
    if (isRawImage(s)) {
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, s.data);
    } else {
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, s as TexImageSource);
    }
    state.count();
    const mip = o.mipmaps ?? true;
    const levels = o.mipLevels && this.source === o.source ? o.mipLevels : null;
    if (mip && levels) {
      for (const [i, l] of levels.entries()) gl.texImage2D(gl.TEXTURE_2D, i + 1, internal, l.width, l.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, l.data);
      state.count();
    } else if (mip) {
      gl.generateMipmap(gl.TEXTURE_2D);
      state.count();
    }
    const min = o.minFilter ?? 'linear';
    const minEnum = mip ? (min === 'linear' ? gl.LINEAR_MIPMAP_LINEAR : gl.NEAREST_MIPMAP_NEAREST) : min === 'linear' ? gl.LINEAR : gl.NEAREST;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, minEnum);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, (o.magFilter ?? 'linear') === 'linear' ? gl.LINEAR : gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, WRAP[o.wrapS ?? 'repeat']);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, WRAP[o.wrapT ?? 'repeat']);
    const aniso = this.ctx.anisotropyEnum;
    const level = Math.min(o.anisotropy ?? 1, this.ctx.caps.maxAnisotropy);
    if (aniso !== null && mip && level > 1) gl.texParameterf(gl.TEXTURE_2D, aniso, level);
  }

  dispose(): void {
    disposeTexture(this.ctx, this);
  }
}

/** Deletes a texture resource's GL object, out of the state cache too, and stops tracking it. */
export function disposeTexture(ctx: GLContext, t: GLResource & { handle: WebGLTexture | null }): void {
  if (t.handle) {
    ctx.state.forgetTexture(t.handle);
    ctx.gl.deleteTexture(t.handle);
  }
  t.handle = null;
  ctx.untrack(t);
}

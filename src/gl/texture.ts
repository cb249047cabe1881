import type { GLContext, GLResource } from './context.js';
import {
  downscaleRaw,
  imageSize,
  isRawImage,
  toRawImage,
  type ColorSpace,
  type ImageSource,
  type RawImage,
} from './image-source.js';

export type { ColorSpace } from './image-source.js';
export type Wrap = 'repeat' | 'clamp' | 'mirror';
export type Filter = 'nearest' | 'linear';
/** S3TC's BC1 and BC3, and ETC2 RGB (opaque images only). */
export type BlockFormat = 'bc1' | 'bc3' | 'etc2';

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
  /**
   * Store the texture block-compressed: where the device has S3TC (sRGB formats too for
   * sRGB maps), BC1, 4 bits a texel, or BC3, 8 bits, where alpha varies; else, where it has
   * ETC2 (phones), ETC2 RGB for opaque images. RGBA8 takes 32 bits. Lossy (docs/api.md,
   * "Compressed textures"), so off by default. Sides must be powers of two of at least 4
   * (WebGL's S3TC rule for every mip level; multiples of 4 without mipmaps); otherwise, or
   * with no format that fits, the texture stays RGBA8. The blocks come from `blocks`, or
   * from `encoder`.
   */
  compress?: boolean;
  /** The blocks `compress` uploads, encoded beforehand (`encodeTexture`). */
  blocks?: TextureBlocks;
  /**
   * Makes the blocks where none were given, or where the kept ones suit no format of this
   * device (a context restored on another): valo's CPU encoder is `encodeTextureSync`
   * (src/image/compress.ts). Without one, such a texture stays RGBA8.
   */
  encoder?: TextureEncoder;
  name?: string;
}

/** A compressed texture's levels, level 0 first. The texture keeps them, so a lost context gets them back without encoding again. */
export interface TextureBlocks {
  format: BlockFormat;
  levels: { width: number; height: number; data: Uint8Array }[];
}

/** The device's block formats: what `compress` can use. */
export type BlockCaps = { s3tc: boolean; s3tcSrgb: boolean; etc: boolean };

/** What an encoder is asked for: the colour space, and whether (and which) mip chain goes with level 0. */
export type EncodeOptions = { colorSpace?: ColorSpace; mipmaps?: boolean; mipLevels?: readonly RawImage[] };

/** Makes a texture's blocks in a format the device takes, or null where none fits. */
export type TextureEncoder = (caps: BlockCaps, source: ImageSource, o: EncodeOptions) => TextureBlocks | null;

/** S3TC in the formats a map of this colour space needs. */
export const hasS3tc = (caps: BlockCaps, colorSpace: ColorSpace): boolean =>
  colorSpace === 'srgb' ? caps.s3tcSrgb : caps.s3tc;

/** Whether `compress` may apply: the device has some block format and the sizes suit WebGL's block rule. */
export function canCompress(caps: BlockCaps, source: ImageSource, colorSpace: ColorSpace, mipmaps = true): boolean {
  const { width, height } = imageSize(source);
  return (hasS3tc(caps, colorSpace) || caps.etc) && blockAligned(width, height, mipmaps);
}

/** Whether the device takes blocks of this format (kept ones may come from another device). */
function blockFormatOk(caps: BlockCaps, colorSpace: ColorSpace, format: BlockFormat): boolean {
  return format === 'etc2' ? caps.etc : hasS3tc(caps, colorSpace);
}

/**
 * WebGL's S3TC rule (kept for ETC2 too): level 0 a multiple of 4 on each side, every other
 * level 1, 2 or a multiple of 4, which with a mip chain means powers of two of at least 4.
 */
function blockAligned(width: number, height: number, mipmaps: boolean): boolean {
  const ok = (n: number): boolean => n <= 2 || n % 4 === 0;
  if (width % 4 !== 0 || height % 4 !== 0) return false;
  if (!mipmaps) return true;
  for (let w = width, h = height; w > 1 || h > 1; w = Math.max(1, w >> 1), h = Math.max(1, h >> 1))
    if (!ok(w) || !ok(h)) return false;
  return true;
}

/** GL internal formats of each block format, linear and sRGB. */
const BLOCK_GL_FORMATS = {
  bc1: { linear: 0x83f0, srgb: 0x8c4c }, // COMPRESSED_(S)RGB_S3TC_DXT1_EXT
  bc3: { linear: 0x83f3, srgb: 0x8c4f }, // COMPRESSED_(SRGB_ALPHA|RGBA)_S3TC_DXT5_EXT
  etc2: { linear: 0x9274, srgb: 0x9275 }, // COMPRESSED_(S)RGB8_ETC2
} as const;

const WRAP: Record<Wrap, number> = { repeat: 0x2901, clamp: 0x812f, mirror: 0x8370 };

/**
 * A 2D texture, RGBA8 or (with `compress`) S3TC or ETC2 blocks. Images are uploaded as
 * stored, top row first; valo's shaders sample at (u, 1 - v) so UVs keep the FBX/OpenGL
 * convention without flipping pixels (which WebGL cannot do for ImageBitmap uploads anyway).
 */
export class Texture implements GLResource {
  handle: WebGLTexture | null = null;
  readonly options: Readonly<TextureOptions>;
  width = 0;
  height = 0;
  private source: ImageSource;
  private blocks: TextureBlocks | null;
  /** Whether the texture is on the GPU compressed, as asked and as the device allowed. */
  compressed = false;

  constructor(
    private readonly ctx: GLContext,
    options: TextureOptions,
  ) {
    const { blocks, ...rest } = options;
    this.options = rest;
    this.source = this.fitToDevice(options.source);
    // Blocks made for another size (a downscaled image) or another chain are not used.
    const size = imageSize(this.source);
    const levels = (options.mipmaps ?? true) ? 32 - Math.clz32(Math.max(size.width, size.height)) : 1;
    const fits =
      blocks?.levels[0]?.width === size.width &&
      blocks.levels[0].height === size.height &&
      blocks.levels.length >= levels;
    this.blocks = fits ? { format: blocks!.format, levels: blocks!.levels.slice(0, levels) } : null;
    ctx.track(this);
    this.restore();
  }

  /** Bytes on the GPU, mip chain included. */
  get byteLength(): number {
    if (this.compressed && this.blocks) return this.blocks.levels.reduce((n, l) => n + l.data.length, 0);
    const base = this.width * this.height * 4;
    return this.options.mipmaps === false ? base : Math.round((base * 4) / 3);
  }

  private fitToDevice(source: ImageSource): ImageSource {
    const max = this.ctx.caps.maxTextureSize;
    const { width, height } = imageSize(source);
    if (width <= max && height <= max) return source;
    const name = this.options.name ?? 'texture';
    const scaled = downscaleRaw(toRawImage(source), max);
    this.ctx.warn(
      `${name}: ${width}x${height} is larger than this device's MAX_TEXTURE_SIZE of ${max}; downscaled to ${scaled.width}x${scaled.height}.`,
    );
    return scaled;
  }

  restore(): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const o = this.options;
    this.handle = gl.createTexture();
    // On the last unit, kept for uploads: a texture made in the middle of a draw's bindings
    // (the renderer makes them when first drawn) must not take a unit a sampler reads.
    state.bindTextureForUpload(this.ctx.caps.maxTextureUnits - 1, gl.TEXTURE_2D, this.handle);
    state.pixelStore(gl.UNPACK_ALIGNMENT, 1);
    state.pixelStore(gl.UNPACK_FLIP_Y_WEBGL, false);
    state.pixelStore(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    state.pixelStore(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    const colorSpace = o.colorSpace ?? 'srgb';
    const internal = colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8;
    const { width, height } = imageSize(this.source);
    this.width = width;
    this.height = height;
    const mip = o.mipmaps ?? true;
    const caps = this.ctx.caps;
    // Blocks in a format this device lacks (kept from before a context loss on another device) are made anew.
    if (this.blocks && !blockFormatOk(caps, colorSpace, this.blocks.format)) this.blocks = null;
    this.compressed =
      o.compress === true &&
      canCompress(caps, this.source, colorSpace, mip) &&
      (this.blocks ??= this.encode(mip)) !== null;
    if (o.compress && !this.compressed && !o.encoder && canCompress(caps, this.source, colorSpace, mip)) {
      this.ctx.warn(
        `${o.name ?? 'texture'}: compress needs its blocks (TextureOptions.blocks) or an encoder; it stays RGBA8.`,
      );
    }
    if (this.compressed) {
      const b = this.blocks!;
      for (const [i, l] of b.levels.entries()) {
        gl.compressedTexImage2D(gl.TEXTURE_2D, i, BLOCK_GL_FORMATS[b.format][colorSpace], l.width, l.height, 0, l.data);
        state.count();
      }
    } else {
      const s = this.source;
      if (isRawImage(s)) gl.texImage2D(gl.TEXTURE_2D, 0, internal, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, s.data);
      else gl.texImage2D(gl.TEXTURE_2D, 0, internal, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, s as TexImageSource);
      state.count();
      const levels = this.givenLevels;
      if (mip && levels) {
        for (const [i, l] of levels.entries())
          gl.texImage2D(gl.TEXTURE_2D, i + 1, internal, l.width, l.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, l.data);
        state.count();
      } else if (mip) {
        gl.generateMipmap(gl.TEXTURE_2D);
        state.count();
      }
    }
    const min = o.minFilter ?? 'linear';
    const minEnum = mip
      ? min === 'linear'
        ? gl.LINEAR_MIPMAP_LINEAR
        : gl.NEAREST_MIPMAP_NEAREST
      : min === 'linear'
        ? gl.LINEAR
        : gl.NEAREST;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, minEnum);
    gl.texParameteri(
      gl.TEXTURE_2D,
      gl.TEXTURE_MAG_FILTER,
      (o.magFilter ?? 'linear') === 'linear' ? gl.LINEAR : gl.NEAREST,
    );
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, WRAP[o.wrapS ?? 'repeat']);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, WRAP[o.wrapT ?? 'repeat']);
    const aniso = this.ctx.anisotropyEnum;
    const level = Math.min(o.anisotropy ?? 1, this.ctx.caps.maxAnisotropy);
    if (aniso !== null && mip && level > 1) gl.texParameterf(gl.TEXTURE_2D, aniso, level);
  }

  /** The mip chain the options came with, unless the image was downscaled away from it. */
  private get givenLevels(): readonly RawImage[] | undefined {
    return this.source === this.options.source ? this.options.mipLevels : undefined;
  }

  /** Level 0 and, with mipmaps, the chain down to 1×1 (the .valo file's where it came with one), as blocks. */
  private encode(mip: boolean): TextureBlocks | null {
    const o = this.options;
    if (!o.encoder) return null;
    const given = this.givenLevels;
    return o.encoder(this.ctx.caps, this.source, {
      mipmaps: mip,
      ...(o.colorSpace ? { colorSpace: o.colorSpace } : {}),
      ...(given ? { mipLevels: given } : {}),
    });
  }

  dispose(): void {
    this.blocks = null;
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

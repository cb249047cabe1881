// A texture's blocks, made on the CPU: the format the device takes for the image, and
// level 0 with its mip chain (the given one, or one built here) encoded as BC1, BC3 or
// ETC2. `Texture` uploads them (`TextureOptions.blocks`, or `encoder` for one made when
// it needs them).
import { toRawImage, type ColorSpace, type ImageSource, type RawImage } from '../gl/image-source.js';
import { hasS3tc, type BlockCaps, type BlockFormat, type EncodeOptions, type TextureBlocks } from '../gl/texture.js';
import { blockFormatFor, encodeBlocks, encodeBlocksAsync } from './bc.js';
import { buildMipChain } from './mipmaps.js';

/** The format for an image: S3TC where the device has it, else ETC2 for opaque images; null for none. */
export function blockFormatOn(caps: BlockCaps, colorSpace: ColorSpace, image: RawImage): BlockFormat | null {
  const s3tc = blockFormatFor(image);
  if (hasS3tc(caps, colorSpace)) return s3tc;
  return caps.etc && s3tc === 'bc1' ? 'etc2' : null;
}

/** The format and the levels to encode (level 0 and, with mipmaps, the given chain or one built on the CPU); null where no format fits. */
function plan(
  caps: BlockCaps,
  source: ImageSource,
  o: EncodeOptions,
): { format: BlockFormat; levels: RawImage[] } | null {
  const base = toRawImage(source);
  const format = blockFormatOn(caps, o.colorSpace ?? 'srgb', base);
  if (!format) return null;
  const chain = (o.mipmaps ?? true) ? (o.mipLevels ?? buildMipChain(base, o.colorSpace ?? 'srgb')) : [];
  return { format, levels: [base, ...chain] };
}

/**
 * A texture's blocks in the device's format (`blockFormatOn`), encoded a slice at a time
 * so the page is never held (Renderer.prepare does this for `compressTextures`); hand them
 * to `TextureOptions.blocks`. Null where no format fits.
 */
export async function encodeTexture(
  caps: BlockCaps,
  source: ImageSource,
  o: EncodeOptions = {},
): Promise<TextureBlocks | null> {
  const p = plan(caps, source, o);
  if (!p) return null;
  const out: TextureBlocks['levels'] = [];
  for (const l of p.levels) out.push({ width: l.width, height: l.height, data: await encodeBlocksAsync(l, p.format) });
  return { format: p.format, levels: out };
}

/** The same blocks at once, for `TextureOptions.encoder`: a texture that needs them at its upload. */
export function encodeTextureSync(caps: BlockCaps, source: ImageSource, o: EncodeOptions = {}): TextureBlocks | null {
  const p = plan(caps, source, o);
  if (!p) return null;
  const { format, levels } = p;
  return { format, levels: levels.map((l) => ({ width: l.width, height: l.height, data: encodeBlocks(l, format) })) };
}

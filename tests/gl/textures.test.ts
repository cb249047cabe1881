import { describe, expect, test } from 'vitest';
import {
  Buffer,
  Camera,
  Framebuffer,
  Material,
  Mesh,
  Node,
  Renderer,
  Scene,
  TextureSource,
  createPlane,
  GLContext,
  Program,
  Texture,
  VertexArray,
  blockByteLength,
  blockFormatFor,
  decodeImage,
  encodeBlocks,
  encodeTexture,
  encodeTextureSync,
  type ImageSource,
  type RawImage,
  type TextureOptions,
} from 'valo';
import { decodeBlocks } from '../bc-decode';
import { HEADLESS, makeSurface, pixel } from './helpers';
import texturedVert from './fixtures/textured.vert?raw';
import texturedFrag from './fixtures/textured.frag?raw';

/** 64×64 of 4-pixel red and blue squares, encoded by the browser, or in Node by pngjs and jpeg-js. */
async function checkerBytes(type: 'image/png' | 'image/jpeg' | 'image/webp'): Promise<Uint8Array> {
  if (HEADLESS) {
    const data = new Uint8Array(64 * 64 * 4);
    for (let y = 0; y < 64; y++)
      for (let x = 0; x < 64; x++)
        data.set((Math.floor(x / 4) + Math.floor(y / 4)) % 2 ? [0, 0, 255, 255] : [255, 0, 0, 255], (y * 64 + x) * 4);
    if (type === 'image/png') {
      const { PNG } = await import('pngjs');
      const png = new PNG({ width: 64, height: 64 });
      png.data.set(data);
      return new Uint8Array(PNG.sync.write(png));
    }
    const jpeg = (await import('jpeg-js')).default;
    return new Uint8Array(jpeg.encode({ width: 64, height: 64, data }, 100).data);
  }
  const c = new OffscreenCanvas(64, 64);
  const g = c.getContext('2d')!;
  for (let y = 0; y < 64; y += 4)
    for (let x = 0; x < 64; x += 4) {
      g.fillStyle = ((x + y) / 4) % 2 ? '#0000ff' : '#ff0000';
      g.fillRect(x, y, 4, 4);
    }
  const blob = await c.convertToBlob({ type, quality: 1 });
  return new Uint8Array(await blob.arrayBuffer());
}

/** The browser decodes through createImageBitmap; Node through valo/node's decoders, as the command line does. */
async function decode(bytes: Uint8Array, name: string): Promise<RawImage | ImageSource> {
  if (!HEADLESS) return decodeImage(bytes, name);
  const { decodeImageNode } = await import('valo/node');
  return decodeImageNode(bytes, name);
}

/** What the context has: headless-gl has neither S3TC nor ETC2. */
const CAPS = new GLContext(makeSurface(4, 4)).caps;

/** Draws `source` (or an existing texture) over a `size`×`size` target and returns the pixels. */
function drawTexture(
  source: ImageSource,
  size: number,
  options: Partial<TextureOptions> = {},
  ctx = new GLContext(makeSurface()),
  existing?: Texture,
) {
  const program = Program.createSync(ctx, [
    { name: 'textured.vert', source: texturedVert },
    { name: 'textured.frag', source: texturedFrag },
  ]);
  // valo's CPU encoder makes the blocks `compress` asks for, unless the test hands its own.
  const texture =
    existing ?? new Texture(ctx, { source, colorSpace: 'linear', encoder: encodeTextureSync, ...options });
  const fb = new Framebuffer(ctx, { width: size, height: size });
  const vertices = new Buffer(ctx, {
    kind: 'vertex',
    data: new Float32Array([-1, -1, 0, 0, 0, 1, -1, 0, 1, 0, 1, 1, 0, 1, 1, -1, 1, 0, 0, 1]),
  });
  const indices = new Buffer(ctx, { kind: 'index', data: new Uint16Array([0, 1, 2, 0, 2, 3]) });
  const vao = new VertexArray(ctx, {
    layout: {
      stride: 20,
      attributes: [
        { name: 'aPosition', size: 3, type: 'float', offset: 0 },
        { name: 'aUv', size: 2, type: 'float', offset: 12 },
      ],
    },
    vertices,
    indices,
    locations: program,
  });
  fb.bind();
  program.use();
  program.bindTexture('uMap', texture.handle);
  program.bindTexture('uSecond', texture.handle);
  vao.bind();
  ctx.state.drawElements(ctx.gl.TRIANGLES, 6, ctx.gl.UNSIGNED_SHORT, 0);
  return { img: fb.readPixels(), texture, ctx };
}

const near = (a: number[], b: number[], tol: number) => a.every((v, i) => Math.abs(v - b[i]!) <= tol);

describe('textures', () => {
  for (const [type, tol] of [
    ['image/png', 2],
    ['image/jpeg', 24],
  ] as const) {
    test(`${type} decodes, uploads and mipmaps`, async () => {
      const bytes = await checkerBytes(type);
      const image = await decode(bytes, `checker.${type.slice(6)}`);
      expect(image.width).toBe(64);
      // Full size: the texels themselves.
      const full = drawTexture(image, 64, { mipmaps: true, minFilter: 'nearest', magFilter: 'nearest' }).img;
      // v = 0 is the image's top row and lands at the bottom of the target.
      expect(near(pixel(full, 64, 1, 62), [255, 0, 0, 255], tol)).toBe(true);
      expect(near(pixel(full, 64, 5, 62), [0, 0, 255, 255], tol)).toBe(true);
      // Shrunk to 3×3 the mip chain averages red and blue; without mips a sample lands in one square.
      const mipped = drawTexture(image, 3, { mipmaps: true });
      const { gl } = mipped.ctx;
      mipped.ctx.state.bindTexture(0, gl.TEXTURE_2D, mipped.texture.handle);
      expect(gl.getTexParameter(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER)).toBe(gl.LINEAR_MIPMAP_LINEAR);
      const avg = pixel(mipped.img, 3, 0, 0);
      expect(near(avg, [128, 0, 128, 255], tol + 4)).toBe(true);
      const plain = pixel(drawTexture(image, 3, { mipmaps: false }).img, 3, 0, 0);
      expect(near(plain, [128, 0, 128, 255], 40)).toBe(false);
    });
  }

  test.skipIf(HEADLESS)('WebP, BMP and GIF decode through the browser', async () => {
    const webp = await decodeImage(await checkerBytes('image/webp'), 'a.webp');
    expect(
      near(
        pixel(drawTexture(webp, 64, { mipmaps: false, minFilter: 'nearest', magFilter: 'nearest' }).img, 64, 1, 62),
        [255, 0, 0, 255],
        24,
      ),
    ).toBe(true);

    // 2×1 BMP, 24-bit, bottom-up rows padded to 4 bytes: a green then a white pixel.
    const bmp = new Uint8Array(62);
    const dv = new DataView(bmp.buffer);
    bmp.set([0x42, 0x4d]);
    dv.setUint32(2, 62, true);
    dv.setUint32(10, 54, true);
    dv.setUint32(14, 40, true);
    dv.setInt32(18, 2, true);
    dv.setInt32(22, 1, true);
    dv.setUint16(26, 1, true);
    dv.setUint16(28, 24, true);
    dv.setUint32(34, 8, true);
    bmp.set([0, 255, 0, 255, 255, 255, 0, 0], 54); // BGR BGR + padding
    const b = await decodeImage(bmp, 'a.bmp');
    expect([b.width, b.height]).toEqual([2, 1]);
    const bi = drawTexture(b, 2, { mipmaps: false, minFilter: 'nearest', magFilter: 'nearest' }).img;
    expect(pixel(bi, 2, 0, 0)).toEqual([0, 255, 0, 255]);
    expect(pixel(bi, 2, 1, 0)).toEqual([255, 255, 255, 255]);

    // 1×1 GIF whose only pixel is palette entry 0, red.
    const gif = Uint8Array.from([
      0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 1, 0, 1, 0, 0x80, 0, 0, 0xff, 0, 0, 0, 0, 0, 0x21, 0xf9, 4, 0, 0, 0, 0, 0,
      0x2c, 0, 0, 0, 0, 1, 0, 1, 0, 0, 2, 2, 0x44, 0x01, 0, 0x3b,
    ]);
    const g = await decodeImage(gif, 'a.gif');
    expect(pixel(drawTexture(g, 1, { mipmaps: false }).img, 1, 0, 0)).toEqual([255, 0, 0, 255]);
  });

  test('TGA decodes through our own decoder and uploads', async () => {
    // 2×2, 32-bit, bottom-left origin: rows stored bottom first, pixels BGRA.
    const header = [0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 32, 8];
    const bottom = [0, 0, 255, 255, 0, 255, 0, 255]; // red, green
    const top = [255, 0, 0, 255, 255, 255, 255, 128]; // blue, white half alpha
    const tga = Uint8Array.from([...header, ...bottom, ...top]);
    const image = await decodeImage(tga, 'WOOD.TGA');
    const img = drawTexture(image, 2, { mipmaps: false, minFilter: 'nearest', magFilter: 'nearest' }).img;
    // Uploaded top row first, so row 0 of the target (v = 0, drawn at the bottom) holds the image's top row.
    const bottomRow = [pixel(img, 2, 0, 1), pixel(img, 2, 1, 1)];
    expect(bottomRow).toEqual([
      [0, 0, 255, 255],
      [255, 255, 255, 128],
    ]);
  });

  test("the first frame binds each of a material's maps where its sampler reads, though it makes them as it binds", () => {
    // Diffuse red, emissive blue: unlit, the plane shows both. A map made while the draw bound
    // the one before it once took that one's unit (valo/node draws a single frame).
    const map = (name: string, rgba: number[]) =>
      new TextureSource({ width: 1, height: 1, data: new Uint8Array(rgba) }, { name, colorSpace: 'linear' });
    const material = new Material({ diffuse: [1, 1, 1], emissive: [1, 1, 1] });
    material.maps.diffuse = map('red', [255, 0, 0, 255]);
    material.maps.emissive = map('blue', [0, 0, 255, 255]);
    const scene = new Scene();
    scene.add(new Node({ mesh: new Mesh(createPlane(4, 4), [material]) }));
    const renderer = new Renderer(makeSurface(8, 8), { mode: 'unlit', srgbOutput: false });
    renderer.render(scene, new Camera({ position: [0, 0, 3], target: [0, 0, 0], aspect: 1 }));
    const [r, g, b] = pixel(renderer.readPixels(), 8, 4, 4);
    expect([r! > 200, g! < 20, b! > 200]).toEqual([true, true, true]);
    renderer.dispose();
  });

  test('sRGB textures are decoded to linear by the sampler', () => {
    const source = { width: 1, height: 1, data: new Uint8Array([128, 128, 128, 255]) };
    const linear = pixel(drawTexture(source, 1, { colorSpace: 'linear', mipmaps: false }).img, 1, 0, 0);
    const srgb = pixel(drawTexture(source, 1, { colorSpace: 'srgb', mipmaps: false }).img, 1, 0, 0);
    expect(linear[0]).toBe(128);
    expect(Math.abs(srgb[0]! - 55)).toBeLessThanOrEqual(1); // sRGB 128 is linear 0.2158
  });

  test('textures above MAX_TEXTURE_SIZE are downscaled with a warning', () => {
    const warnings: string[] = [];
    const ctx = new GLContext(makeSurface(), { onWarning: (m) => warnings.push(m) });
    ctx.caps.maxTextureSize = 16; // as on a small device
    const data = new Uint8Array(64 * 32 * 4).fill(200);
    const { texture, img } = drawTexture({ width: 64, height: 32, data }, 4, { name: 'big.png' }, ctx);
    expect([texture.width, texture.height]).toEqual([16, 8]);
    expect(warnings.join()).toMatch(/big\.png: 64x32 is larger than .*MAX_TEXTURE_SIZE of 16; downscaled to 16x8/);
    expect(pixel(img, 4, 1, 1)).toEqual([200, 200, 200, 200]);
  });

  test('anisotropic filtering is off by default and set, up to the maximum, when asked for', () => {
    const { ctx, texture } = drawTexture({ width: 4, height: 4, data: new Uint8Array(64) }, 1, {});
    const gl = ctx.gl;
    expect(ctx.anisotropyEnum).not.toBeNull(); // SwiftShader has the extension
    ctx.state.bindTexture(0, gl.TEXTURE_2D, texture.handle);
    expect(gl.getTexParameter(gl.TEXTURE_2D, ctx.anisotropyEnum!)).toBe(1);
    const asked = drawTexture({ width: 4, height: 4, data: new Uint8Array(64) }, 1, { anisotropy: 64 }, ctx).texture;
    ctx.state.bindTexture(0, gl.TEXTURE_2D, asked.handle);
    expect(gl.getTexParameter(gl.TEXTURE_2D, ctx.anisotropyEnum!)).toBe(ctx.caps.maxAnisotropy);
  });
});

/** 64×64 of smooth colours and, with `alpha`, an alpha ramp: every block holds many colours. */
function colourful(alpha = false): RawImage {
  const n = 64;
  const data = new Uint8Array(n * n * 4);
  for (let y = 0; y < n; y++)
    for (let x = 0; x < n; x++)
      data.set(
        [128 + 120 * Math.sin(x / 5), 128 + 120 * Math.cos(y / 7), (x * y) % 256, alpha ? 255 - x * 3 : 255],
        (y * n + x) * 4,
      );
  return { width: n, height: n, data };
}

/** The drawn target as an image with the texture's top row first (drawTexture puts v = 0 at the bottom). */
function asTexture(img: Uint8Array, size: number): Uint8Array {
  const out = new Uint8Array(img.length);
  for (let y = 0; y < size; y++) out.set(img.subarray(y * size * 4, (y + 1) * size * 4), (size - 1 - y) * size * 4);
  return out;
}

const largest = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
};

describe('compressed textures (S3TC)', () => {
  const texels = { minFilter: 'nearest', magFilter: 'nearest', mipmaps: false } as const;

  test.skipIf(HEADLESS)('Chromium on SwiftShader has S3TC and ETC2, so none of these skip there', () => {
    expect([CAPS.s3tc, CAPS.s3tcSrgb, CAPS.etc]).toEqual([true, true, true]);
  });

  test.skipIf(!CAPS.s3tc)("the GPU decodes valo's BC1 and BC3 blocks as the specification does", () => {
    for (const alpha of [false, true]) {
      const img = colourful(alpha);
      const format = alpha ? 'bc3' : 'bc1';
      expect(blockFormatFor(img)).toBe(format);
      const { img: drawn, texture } = drawTexture(img, 64, { ...texels, compress: true });
      expect(texture.compressed).toBe(true);
      expect(texture.byteLength).toBe(blockByteLength(64, 64, format));
      const reference = decodeBlocks(encodeBlocks(img, format), 64, 64, format);
      // Decoders may round the thirds (and sevenths) either way.
      expect(largest(asTexture(drawn, 64), reference.data)).toBeLessThanOrEqual(1);
    }
  });

  test.skipIf(!CAPS.s3tc)(
    'sRGB maps take the sRGB formats: the same as the decoded blocks uploaded as SRGB8_ALPHA8',
    () => {
      for (const alpha of [false, true]) {
        const img = colourful(alpha);
        const format = alpha ? 'bc3' : 'bc1';
        const compressed = drawTexture(img, 64, { ...texels, colorSpace: 'srgb', compress: true });
        expect(compressed.texture.compressed).toBe(true);
        expect(compressed.texture.byteLength).toBe(blockByteLength(64, 64, format));
        const decoded = decodeBlocks(encodeBlocks(img, format), 64, 64, format);
        const plain = drawTexture(decoded, 64, { ...texels, colorSpace: 'srgb' }).img;
        expect(largest(compressed.img, plain)).toBeLessThanOrEqual(2);
      }
    },
  );

  test.skipIf(!CAPS.s3tc)('non-square chains: each level its own blocks, down to 1×1', () => {
    const img: RawImage = {
      width: 64,
      height: 16,
      data: new Uint8Array(64 * 16 * 4).map((_, i) => (i % 4 === 3 ? 255 : (i * 7) % 256)),
    };
    const t = drawTexture(img, 3, { compress: true });
    expect(t.texture.compressed).toBe(true);
    // 64×16, 32×8, 16×4, 8×2, 4×1, 2×1, 1×1.
    expect(t.texture.byteLength).toBe(512 + 128 + 32 + 16 + 8 + 8 + 8);
    expect(t.ctx.gl.getError()).toBe(t.ctx.gl.NO_ERROR);
  });

  test.skipIf(!CAPS.s3tc)(
    'a context that comes back without the kept format gets the blocks made anew in one it has',
    () => {
      const ctx = new GLContext(makeSurface());
      const img = colourful();
      const { texture } = drawTexture(img, 64, { ...texels, compress: true }, ctx);
      ctx.caps.s3tc = ctx.caps.s3tcSrgb = false; // the new device has ETC2 only
      texture.restore();
      expect(texture.compressed).toBe(true);
      const reference = decodeBlocks(encodeBlocks(img, 'etc2'), 64, 64, 'etc2');
      const restored = drawTexture(img, 64, {}, ctx, texture);
      expect(largest(asTexture(restored.img, 64), reference.data)).toBe(0);
      expect(ctx.gl.getError()).toBe(ctx.gl.NO_ERROR);
    },
  );

  test.skipIf(!CAPS.s3tc)('the mip chain is compressed too, and minifies like the RGBA8 one', () => {
    // A ramp, whose colours lie on one line at every level, as BC1 stores a block.
    const img: RawImage = { width: 64, height: 64, data: new Uint8Array(64 * 64 * 4) };
    for (let i = 0; i < 64 * 64; i++) img.data.set([(i % 64) * 4, 100, 200 - (i % 64) * 2, 255], i * 4);
    const compressed = drawTexture(img, 3, { compress: true });
    // 64² down to 1², each level at least one 8-byte block.
    expect(compressed.texture.byteLength).toBe(2048 + 512 + 128 + 32 + 8 + 8 + 8);
    expect(compressed.ctx.gl.getError()).toBe(compressed.ctx.gl.NO_ERROR);
    const plain = drawTexture(img, 3, {}).img;
    expect(largest(compressed.img, plain)).toBeLessThanOrEqual(8);
  });

  test.skipIf(!CAPS.s3tc)(
    'blocks encoded beforehand are uploaded as they are; ones without the chain the texture needs are not',
    async () => {
      const img = colourful();
      const caps = new GLContext(makeSurface()).caps;
      const full = (await encodeTexture(caps, img, { colorSpace: 'linear' }))!;
      expect(full.levels.map((l) => l.width)).toEqual([64, 32, 16, 8, 4, 2, 1]);
      const own = drawTexture(img, 3, { compress: true });
      // Another image's blocks show that image: the texture uploads what it is given.
      const grey: RawImage = {
        width: 64,
        height: 64,
        data: new Uint8Array(64 * 64 * 4).fill(128).map((v, i) => (i % 4 === 3 ? 255 : v)),
      };
      const marker = (await encodeTexture(caps, grey, { colorSpace: 'linear' }))!;
      expect(pixel(drawTexture(img, 3, { compress: true, blocks: marker }).img, 3, 1, 1)).toEqual([128, 128, 128, 255]);
      const given = drawTexture(img, 3, { compress: true, blocks: full });
      expect(Array.from(given.img)).toEqual(Array.from(own.img));
      // Level 0 alone cannot serve a mipmapped texture: it encodes its own chain.
      const partial = (await encodeTexture(caps, grey, { colorSpace: 'linear', mipmaps: false }))!;
      const fixed = drawTexture(img, 3, { compress: true, blocks: partial });
      expect(fixed.texture.byteLength).toBe(own.texture.byteLength);
      expect(Array.from(fixed.img)).toEqual(Array.from(own.img));
      // And a mipmap-free texture takes level 0 of a full set.
      expect(drawTexture(img, 3, { compress: true, mipmaps: false, blocks: full }).texture.byteLength).toBe(2048);
      // With neither blocks nor an encoder there is nothing to upload compressed: RGBA8, and a warning says why.
      const warnings: string[] = [];
      const bare = drawTexture(
        img,
        3,
        { compress: true, encoder: undefined, name: 'bare.png' },
        new GLContext(makeSurface(), { onWarning: (m) => warnings.push(m) }),
      );
      expect(bare.texture.compressed).toBe(false);
      expect(warnings).toEqual([
        'bare.png: compress needs its blocks (TextureOptions.blocks) or an encoder; it stays RGBA8.',
      ]);
    },
  );

  test.skipIf(!CAPS.etc)(
    'without S3TC, opaque maps take ETC2, decoded by the GPU as the specification does; maps with alpha stay RGBA8',
    () => {
      for (const colorSpace of ['linear', 'srgb'] as const) {
        const ctx = new GLContext(makeSurface());
        ctx.caps.s3tc = ctx.caps.s3tcSrgb = false; // as on a phone
        const img = colourful();
        const { img: drawn, texture } = drawTexture(img, 64, { ...texels, colorSpace, compress: true }, ctx);
        expect(texture.compressed).toBe(true);
        expect(texture.byteLength).toBe(blockByteLength(64, 64, 'etc2'));
        const reference = decodeBlocks(encodeBlocks(img, 'etc2'), 64, 64, 'etc2');
        if (colorSpace === 'linear') expect(largest(asTexture(drawn, 64), reference.data)).toBe(0);
        else expect(largest(drawn, drawTexture(reference, 64, { ...texels, colorSpace }, ctx).img)).toBe(0);
        expect(
          drawTexture(colourful(true), 64, { ...texels, colorSpace, compress: true }, ctx).texture.compressed,
        ).toBe(false);
        expect(ctx.gl.getError()).toBe(ctx.gl.NO_ERROR);
      }
    },
  );

  test('sizes S3TC cannot take stay RGBA8', () => {
    const odd = { width: 6, height: 6, data: new Uint8Array(6 * 6 * 4).fill(90) };
    const { texture, img } = drawTexture(odd, 2, { ...texels, compress: true });
    expect(texture.compressed).toBe(false);
    expect(texture.byteLength).toBe(6 * 6 * 4);
    expect(pixel(img, 2, 0, 0)).toEqual([90, 90, 90, 90]);
    // 12 halves to 6, which WebGL's S3TC rule refuses for a mip level.
    expect(
      drawTexture({ width: 12, height: 12, data: new Uint8Array(12 * 12 * 4) }, 2, { compress: true }).texture
        .compressed,
    ).toBe(false);
  });
});

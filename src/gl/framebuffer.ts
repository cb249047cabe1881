import { ValoError } from '../errors.js';
import type { GLContext, GLResource } from './context.js';

export interface FramebufferOptions {
  width: number;
  height: number;
  /** A DEPTH24_STENCIL8 attachment; on by default. */
  depthStencil?: boolean;
  /**
   * Samples a pixel, for multisample antialiasing: above 1 the colour is a multisampled
   * renderbuffer rather than a texture (at most the device's MAX_SAMPLES), and the frame
   * reaches a texture, another target or the canvas through `resolve`. Default 1.
   */
  samples?: number;
  /**
   * Depth only, into a DEPTH_COMPONENT24 texture that shaders read as a `sampler2DShadow`
   * (compared with GL_LEQUAL, the four texels about a lookup filtered: hardware PCF): a shadow
   * map. No colour attachment.
   */
  depthTexture?: boolean;
}

/** An offscreen target: an RGBA8 colour texture (or multisampled renderbuffer) and a depth-stencil renderbuffer. */
export class Framebuffer implements GLResource {
  handle: WebGLFramebuffer | null = null;
  color: WebGLTexture | null = null;
  private depth: WebGLRenderbuffer | null = null;
  private colorBuffer: WebGLRenderbuffer | null = null;
  /** The depth texture of a `depthTexture` target. */
  depthMap: WebGLTexture | null = null;
  readonly depthTexture: boolean;
  width: number;
  height: number;
  readonly depthStencil: boolean;
  readonly samples: number;

  constructor(
    private readonly ctx: GLContext,
    options: FramebufferOptions,
  ) {
    this.width = options.width;
    this.height = options.height;
    this.depthTexture = options.depthTexture ?? false;
    this.depthStencil = !this.depthTexture && (options.depthStencil ?? true);
    const max = ctx.gl.getParameter(ctx.gl.MAX_SAMPLES) as number | null;
    this.samples = Math.max(1, Math.min(Math.floor(options.samples ?? 1), max ?? 1));
    ctx.track(this);
    this.restore();
  }

  /** Bytes on the GPU. */
  get byteLength(): number {
    return this.width * this.height * this.samples * (this.depthStencil ? 8 : 4);
  }

  /** A texture of the target's size, clamped at its edges, attached to the bound framebuffer. */
  private attachTexture(format: number, attachment: number, filter: number): WebGLTexture | null {
    const gl = this.ctx.gl;
    const texture = gl.createTexture();
    this.ctx.state.bindTextureForUpload(this.ctx.caps.maxTextureUnits - 1, gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, format, this.width, this.height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
    if (filter === gl.NEAREST) gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    this.ctx.state.bindFramebuffer(gl.FRAMEBUFFER, this.handle);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, attachment, gl.TEXTURE_2D, texture, 0);
    return texture;
  }

  bind(): void {
    const state = this.ctx.state;
    state.bindFramebuffer(this.ctx.gl.FRAMEBUFFER, this.handle);
    state.viewport(0, 0, this.width, this.height);
  }

  resize(width: number, height: number): void {
    if (width === this.width && height === this.height) return;
    this.release();
    this.width = width;
    this.height = height;
    this.restore();
  }

  restore(): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    this.handle = gl.createFramebuffer();
    if (this.depthTexture) {
      // Read as a sampler2DShadow: the four texels about a lookup compared with the reference, and filtered.
      this.depthMap = this.attachTexture(gl.DEPTH_COMPONENT24, gl.DEPTH_ATTACHMENT, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL);
      gl.drawBuffers([gl.NONE]);
      gl.readBuffer(gl.NONE);
    } else if (this.samples > 1) {
      this.colorBuffer = gl.createRenderbuffer();
      state.bindRenderbuffer(this.colorBuffer);
      gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.RGBA8, this.width, this.height);
      state.bindFramebuffer(gl.FRAMEBUFFER, this.handle);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, this.colorBuffer);
    } else this.color = this.attachTexture(gl.RGBA8, gl.COLOR_ATTACHMENT0, gl.LINEAR);
    if (this.depthStencil) {
      this.depth = gl.createRenderbuffer();
      state.bindRenderbuffer(this.depth);
      if (this.samples > 1)
        gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.DEPTH24_STENCIL8, this.width, this.height);
      else gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH24_STENCIL8, this.width, this.height);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, this.depth);
    }
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
      throw new ValoError(
        'FRAMEBUFFER_INCOMPLETE',
        `Offscreen framebuffer ${this.width}x${this.height} is incomplete (status 0x${status.toString(16)}).`,
      );
    }
  }

  /**
   * Reads RGBA8 pixels. With `topDown` (the default) row 0 is the top of the image, as in
   * PNG files; GL's own order is bottom row first.
   */
  readPixels(x = 0, y = 0, width = this.width, height = this.height, topDown = true): Uint8Array {
    if (this.samples > 1) {
      // A multisampled buffer is read through a single-sampled copy, resolved here.
      const single = new Framebuffer(this.ctx, { width: this.width, height: this.height, depthStencil: false });
      try {
        this.resolve(single);
        return single.readPixels(x, y, width, height, topDown);
      } finally {
        single.dispose();
      }
    }
    this.ctx.state.bindFramebuffer(this.ctx.gl.READ_FRAMEBUFFER, this.handle);
    return readPixels(this.ctx, x, y, width, height, topDown);
  }

  /**
   * Copies the colour into `target`, or into the canvas with null, of the same size: for a
   * multisampled buffer, its resolve, each pixel the mean of its samples.
   */
  resolve(target: Framebuffer | null): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    state.bindFramebuffer(gl.READ_FRAMEBUFFER, this.handle);
    state.bindFramebuffer(gl.DRAW_FRAMEBUFFER, target ? target.handle : null);
    // Blits are clipped by the scissor test and written through the colour mask.
    state.enable('scissorTest', false);
    state.colorMask(true, true, true, true);
    gl.blitFramebuffer(0, 0, this.width, this.height, 0, 0, this.width, this.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    // The resolved frame is the one bound afterwards, for reading and drawing alike.
    state.bindFramebuffer(gl.FRAMEBUFFER, target ? target.handle : null);
  }

  private release(): void {
    const gl = this.ctx.gl;
    if (this.handle) {
      this.ctx.state.forgetFramebuffer(this.handle);
      gl.deleteFramebuffer(this.handle);
    }
    if (this.color) {
      this.ctx.state.forgetTexture(this.color);
      gl.deleteTexture(this.color);
    }
    if (this.depth) gl.deleteRenderbuffer(this.depth);
    if (this.colorBuffer) gl.deleteRenderbuffer(this.colorBuffer);
    if (this.depthMap) {
      this.ctx.state.forgetTexture(this.depthMap);
      gl.deleteTexture(this.depthMap);
    }
    this.handle = this.color = this.depth = this.colorBuffer = this.depthMap = null;
  }

  dispose(): void {
    this.release();
    this.ctx.untrack(this);
  }
}

/** Reads RGBA8 pixels from the bound read framebuffer. */
export function readPixels(
  ctx: GLContext,
  x: number,
  y: number,
  width: number,
  height: number,
  topDown = true,
): Uint8Array {
  const gl = ctx.gl;
  const out = new Uint8Array(width * height * 4);
  ctx.state.pixelStore(gl.PACK_ALIGNMENT, 1);
  gl.readPixels(x, y, width, height, gl.RGBA, gl.UNSIGNED_BYTE, out);
  ctx.state.count();
  if (!topDown) return out;
  const row = width * 4;
  const flipped = new Uint8Array(out.length);
  for (let r = 0; r < height; r++) flipped.set(out.subarray(r * row, (r + 1) * row), (height - 1 - r) * row);
  return flipped;
}

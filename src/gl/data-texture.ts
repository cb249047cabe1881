import { ValoError } from '../errors.js';
import type { GLContext, GLResource } from './context.js';
import { disposeTexture } from './texture.js';

/** Texels a row: shaders find texel i at (i & 1023, i >> 10). */
export const DATA_TEXTURE_WIDTH = 1024;

/**
 * Floats for a shader to read with texelFetch: an RGBA32F texture, four floats a texel, in
 * rows of DATA_TEXTURE_WIDTH. It keeps its floats on the CPU side, like Buffer, so it comes
 * back after a context loss.
 */
export class DataTexture implements GLResource {
  handle: WebGLTexture | null = null;
  readonly rows: number;
  private data: Float32Array;

  constructor(
    private readonly ctx: GLContext,
    /** Texels it holds; `data`, when given, fills them from the first. */
    readonly texels: number,
    data?: Float32Array,
  ) {
    this.rows = Math.max(1, Math.ceil(texels / DATA_TEXTURE_WIDTH));
    if (this.rows > ctx.caps.maxTextureSize) {
      throw new ValoError(
        'DATA_TEXTURE_TOO_LARGE',
        `${texels} texels of data need ${this.rows} rows; this device's textures have at most ${ctx.caps.maxTextureSize}.`,
      );
    }
    this.data = new Float32Array(this.rows * DATA_TEXTURE_WIDTH * 4);
    if (data) this.data.set(data.subarray(0, this.data.length));
    ctx.track(this);
    this.restore();
  }

  get byteLength(): number {
    return this.data.byteLength;
  }

  /** Replaces floats from texel `at`, uploading only the rows they touch. */
  update(data: Float32Array, at = 0): void {
    if (at * 4 + data.length > this.data.length) {
      throw new ValoError(
        'BUFFER_OVERFLOW',
        `Data texture update of ${data.length / 4} texels at ${at} exceeds its ${this.data.length / 4}.`,
      );
    }
    this.data.set(data, at * 4);
    const first = Math.floor(at / DATA_TEXTURE_WIDTH);
    const last = Math.floor((at + Math.max(1, Math.ceil(data.length / 4)) - 1) / DATA_TEXTURE_WIDTH);
    const gl = this.ctx.gl;
    this.bindForUpload();
    const rows = this.data.subarray(first * DATA_TEXTURE_WIDTH * 4, (last + 1) * DATA_TEXTURE_WIDTH * 4);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, first, DATA_TEXTURE_WIDTH, last - first + 1, gl.RGBA, gl.FLOAT, rows);
    this.ctx.state.count('bufferUploads');
  }

  restore(): void {
    const gl = this.ctx.gl;
    this.handle = gl.createTexture();
    this.bindForUpload();
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, DATA_TEXTURE_WIDTH, this.rows, 0, gl.RGBA, gl.FLOAT, this.data);
    this.ctx.state.count('bufferUploads');
  }

  dispose(): void {
    disposeTexture(this.ctx, this);
  }

  /** Binds on the last unit, kept for uploads so no program's binding is disturbed. */
  private bindForUpload(): void {
    const { gl, state } = this.ctx;
    const unit = this.ctx.caps.maxTextureUnits - 1;
    state.pixelStore(gl.UNPACK_FLIP_Y_WEBGL, false);
    state.pixelStore(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    state.pixelStore(gl.UNPACK_ALIGNMENT, 4);
    state.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
    state.bindTextureForUpload(unit, gl.TEXTURE_2D, this.handle);
  }
}

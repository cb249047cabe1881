import { ValoError } from '../errors.js';
import type { GLContext, GLResource } from './context.js';

export type BufferKind = 'vertex' | 'index' | 'uniform';
export type BufferUsage = 'static' | 'dynamic' | 'stream';

export interface BufferOptions {
  kind: BufferKind;
  /** Initial contents, or a byte size for an empty buffer. */
  data: ArrayBufferView | ArrayBuffer | number;
  usage?: BufferUsage;
}

const TARGET: Record<BufferKind, number> = { vertex: 0x8892, index: 0x8893, uniform: 0x8a11 };
const USAGE: Record<BufferUsage, number> = { static: 0x88e4, dynamic: 0x88e8, stream: 0x88e0 };

/**
 * A GPU buffer that keeps its bytes on the CPU side, so it can be rebuilt after a context
 * loss without asking the caller for them again.
 */
export class Buffer implements GLResource {
  handle: WebGLBuffer | null = null;
  readonly kind: BufferKind;
  readonly usage: BufferUsage;
  /** For index buffers: UNSIGNED_SHORT or UNSIGNED_INT. */
  readonly indexType: number;
  private bytes: Uint8Array;

  constructor(
    private readonly ctx: GLContext,
    options: BufferOptions,
  ) {
    this.kind = options.kind;
    this.usage = options.usage ?? 'static';
    const d = options.data;
    this.bytes =
      typeof d === 'number'
        ? new Uint8Array(d)
        : d instanceof ArrayBuffer
          ? new Uint8Array(d)
          : new Uint8Array(d.buffer, d.byteOffset, d.byteLength);
    // Static data is kept by reference (no second copy); changing buffers get their own bytes
    // so callers may reuse their arrays.
    if (this.usage !== 'static' && typeof d !== 'number') this.bytes = this.bytes.slice();
    if (this.kind === 'index') {
      if (d instanceof Uint16Array) this.indexType = 0x1403;
      else if (d instanceof Uint32Array) this.indexType = 0x1405;
      else throw new ValoError('BUFFER_INDEX_TYPE', 'An index buffer takes a Uint16Array or a Uint32Array.');
    } else {
      this.indexType = 0;
    }
    ctx.track(this);
    this.restore();
  }

  get byteLength(): number {
    return this.bytes.byteLength;
  }

  get target(): number {
    return TARGET[this.kind];
  }

  /** Index buffers are bound through their vertex array; binding one here would touch the current one. */
  bind(): void {
    this.ctx.state.bindBuffer(this.target, this.handle);
  }

  /** Replaces bytes from `byteOffset`, keeping the CPU copy in step. */
  update(data: ArrayBufferView, byteOffset = 0): void {
    const src = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    if (byteOffset + src.byteLength > this.bytes.byteLength) {
      throw new ValoError(
        'BUFFER_OVERFLOW',
        `Buffer update of ${src.byteLength} bytes at ${byteOffset} exceeds its ${this.bytes.byteLength} bytes.`,
      );
    }
    const aliased = src.buffer === this.bytes.buffer && src.byteOffset === this.bytes.byteOffset + byteOffset;
    if (!aliased) this.bytes.set(src, byteOffset);
    this.bindForUpload();
    this.ctx.gl.bufferSubData(this.target, byteOffset, src);
    this.ctx.state.count('bufferUploads');
  }

  /** Replaces bytes only where they differ from what the GPU has; returns whether it uploaded. */
  updateIfChanged(data: ArrayBufferView, byteOffset = 0): boolean {
    const n = data.byteLength;
    const start = this.bytes.byteOffset + byteOffset;
    let same = byteOffset + n <= this.bytes.byteLength;
    if (same && data.byteOffset % 4 === 0 && start % 4 === 0 && n % 4 === 0) {
      // Word by word: this runs every frame for the Frame block, mostly on a cold path.
      const a = new Int32Array(data.buffer, data.byteOffset, n / 4);
      const b = new Int32Array(this.bytes.buffer, start, n / 4);
      for (let i = 0; same && i < a.length; i++) if (a[i] !== b[i]) same = false;
    } else if (same) {
      const a = new Uint8Array(data.buffer, data.byteOffset, n);
      const b = this.bytes.subarray(byteOffset, byteOffset + n);
      for (let i = 0; same && i < n; i++) if (a[i] !== b[i]) same = false;
    }
    if (same) {
      this.ctx.state.skip();
      return false;
    }
    this.update(data, byteOffset);
    return true;
  }

  private bindForUpload(): void {
    const state = this.ctx.state;
    // ELEMENT_ARRAY_BUFFER binding is vertex-array state: upload with no vertex array bound.
    if (this.kind === 'index') state.bindVertexArray(null);
    state.bindBuffer(this.target, this.handle);
  }

  restore(): void {
    const gl = this.ctx.gl;
    this.handle = gl.createBuffer();
    this.bindForUpload();
    gl.bufferData(this.target, this.bytes, USAGE[this.usage]);
    this.ctx.state.count('bufferUploads');
  }

  dispose(): void {
    if (this.handle) {
      this.ctx.state.forgetBuffer(this.handle);
      this.ctx.gl.deleteBuffer(this.handle);
    }
    this.handle = null;
    this.ctx.untrack(this);
  }
}

import { ValoError } from '../errors.js';
import type { BlockBytes, GLContext, GLResource } from './context.js';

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
 * loss without asking the caller for them again. A uniform buffer on a context without
 * uniform blocks is those bytes alone: programs read their members from it (flat-blocks.ts).
 */
export class Buffer implements GLResource, BlockBytes {
  handle: WebGLBuffer | null = null;
  readonly kind: BufferKind;
  readonly usage: BufferUsage;
  /** For index buffers: UNSIGNED_SHORT or UNSIGNED_INT. */
  readonly indexType: number;
  private data: Uint8Array;
  private changes = 0;

  constructor(
    private readonly ctx: GLContext,
    options: BufferOptions,
  ) {
    this.kind = options.kind;
    this.usage = options.usage ?? 'static';
    const d = options.data;
    this.data =
      typeof d === 'number'
        ? new Uint8Array(d)
        : d instanceof ArrayBuffer
          ? new Uint8Array(d)
          : new Uint8Array(d.buffer, d.byteOffset, d.byteLength);
    // Static data is kept by reference (no second copy); changing buffers get their own bytes
    // so callers may reuse their arrays.
    if (this.usage !== 'static' && typeof d !== 'number') this.data = this.data.slice();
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

  /** The bytes as the GPU has them (read-only: change them with update). */
  get bytes(): Uint8Array {
    return this.data;
  }

  get version(): number {
    return this.changes;
  }

  /** A uniform buffer on a context without uniform buffers: no GL object, only the bytes. */
  private get cpuOnly(): boolean {
    return this.kind === 'uniform' && !this.ctx.caps.uniformBlocks;
  }

  get byteLength(): number {
    return this.data.byteLength;
  }

  get target(): number {
    return TARGET[this.kind];
  }

  /** Index buffers are bound through their vertex array; binding one here would touch the current one. */
  bind(): void {
    this.ctx.state.bindBuffer(this.target, this.handle);
  }

  /** A uniform buffer: binds it to a block binding, where programs' blocks read it. */
  bindBase(binding: number): void {
    if (this.cpuOnly) {
      if (this.ctx.blockBytes.get(binding) === this) return this.ctx.state.skip();
      this.ctx.blockBytes.set(binding, this);
      return;
    }
    this.ctx.state.bindBufferBase(this.target, binding, this.handle);
  }

  /** Replaces bytes from `byteOffset`, keeping the CPU copy in step. */
  update(data: ArrayBufferView, byteOffset = 0): void {
    const src = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    if (byteOffset + src.byteLength > this.data.byteLength) {
      throw new ValoError(
        'BUFFER_OVERFLOW',
        `Buffer update of ${src.byteLength} bytes at ${byteOffset} exceeds its ${this.data.byteLength} bytes.`,
      );
    }
    const aliased = src.buffer === this.data.buffer && src.byteOffset === this.data.byteOffset + byteOffset;
    if (!aliased) this.data.set(src, byteOffset);
    this.changes++;
    if (this.cpuOnly) return;
    this.bindForUpload();
    this.ctx.gl.bufferSubData(this.target, byteOffset, src);
    this.ctx.state.count('bufferUploads');
  }

  /** Replaces bytes only where they differ from what the GPU has; returns whether it uploaded. */
  updateIfChanged(data: ArrayBufferView, byteOffset = 0): boolean {
    const n = data.byteLength;
    const start = this.data.byteOffset + byteOffset;
    let same = byteOffset + n <= this.data.byteLength;
    if (same && data.byteOffset % 4 === 0 && start % 4 === 0 && n % 4 === 0) {
      // Word by word: this runs every frame for the Frame block, mostly on a cold path.
      const a = new Int32Array(data.buffer, data.byteOffset, n / 4);
      const b = new Int32Array(this.data.buffer, start, n / 4);
      for (let i = 0; same && i < a.length; i++) if (a[i] !== b[i]) same = false;
    } else if (same) {
      const a = new Uint8Array(data.buffer, data.byteOffset, n);
      const b = this.data.subarray(byteOffset, byteOffset + n);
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
    this.changes++;
    if (this.cpuOnly) return;
    const gl = this.ctx.gl;
    this.handle = gl.createBuffer();
    this.bindForUpload();
    gl.bufferData(this.target, this.data, USAGE[this.usage]);
    this.ctx.state.count('bufferUploads');
  }

  dispose(): void {
    if (this.handle) {
      this.ctx.state.forgetBuffer(this.handle);
      this.ctx.gl.deleteBuffer(this.handle);
    }
    this.handle = null;
    for (const [binding, b] of this.ctx.blockBytes) if (b === this) this.ctx.blockBytes.delete(binding);
    this.ctx.untrack(this);
  }
}

import { ValoError } from '../errors.js';
import type { Buffer } from './buffer.js';
import type { GLContext, GLResource } from './context.js';

export type AttributeType = 'float' | 'byte' | 'ubyte' | 'short' | 'ushort' | 'int' | 'uint' | 'half';

export interface VertexAttribute {
  /** Matched by name to the program's attribute. */
  name: string;
  size: 1 | 2 | 3 | 4;
  type: AttributeType;
  normalized?: boolean;
  /** Read as an integer in the shader (ivec/uvec) rather than converted to float. */
  integer?: boolean;
  /** Byte offset inside one vertex. */
  offset: number;
  /** For a matrix attribute, the column this entry feeds: its location plus this. */
  column?: number;
}

/** One interleaved vertex: its byte stride and its attributes. */
export interface VertexLayout {
  stride: number;
  attributes: readonly VertexAttribute[];
}

const GL_TYPE: Record<AttributeType, number> = {
  float: 0x1406,
  byte: 0x1400,
  ubyte: 0x1401,
  short: 0x1402,
  ushort: 0x1403,
  int: 0x1404,
  uint: 0x1405,
  half: 0x140b,
};

export const ATTRIBUTE_TYPE_BYTES: Record<AttributeType, number> = {
  float: 4,
  byte: 1,
  ubyte: 1,
  short: 2,
  ushort: 2,
  int: 4,
  uint: 4,
  half: 2,
};

export interface VertexArrayOptions {
  layout: VertexLayout;
  vertices: Buffer;
  indices?: Buffer;
  /** Where each attribute goes: a program (its reflected attributes, matched by name) or a fixed table. */
  locations: { readonly attributes: ReadonlyMap<string, { location: number }> } | Readonly<Record<string, number>>;
  /** Per-instance attributes (divisor 1) from a second buffer, for instanced draws. */
  instances?: { buffer: Buffer; layout: VertexLayout };
}

/**
 * A vertex array built from a layout description. Each layout attribute is wired to the
 * location of the same-named program attribute; attributes the program lacks are skipped.
 */
export class VertexArray implements GLResource {
  handle: WebGLVertexArrayObject | null = null;
  readonly layout: VertexLayout;
  readonly vertices: Buffer;
  readonly indices?: Buffer;
  readonly instances?: { buffer: Buffer; layout: VertexLayout };
  private readonly locations: Map<string, number>;

  constructor(
    private readonly ctx: GLContext,
    options: VertexArrayOptions,
  ) {
    this.layout = options.layout;
    this.vertices = options.vertices;
    this.indices = options.indices;
    if (options.instances) this.instances = options.instances;
    const locs = options.locations;
    this.locations =
      'attributes' in locs && locs.attributes instanceof Map
        ? new Map([...locs.attributes].map(([name, a]) => [name, a.location]))
        : new Map(Object.entries(locs as Readonly<Record<string, number>>));
    for (const layout of [this.layout, ...(this.instances ? [this.instances.layout] : [])]) {
      for (const a of layout.attributes) {
        if (a.offset + a.size * ATTRIBUTE_TYPE_BYTES[a.type] > layout.stride) {
          throw new ValoError(
            'LAYOUT_INVALID',
            `Vertex attribute ${a.name} runs past the vertex stride of ${layout.stride} bytes.`,
          );
        }
      }
    }
    ctx.track(this);
    this.restore();
  }

  /** The layout attributes that found a program attribute, with their locations. */
  get bound(): { name: string; location: number }[] {
    return this.layout.attributes
      .filter((a) => this.locations.has(a.name))
      .map((a) => ({ name: a.name, location: this.locations.get(a.name)! }));
  }

  restore(): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    this.handle = gl.createVertexArray();
    state.bindVertexArray(this.handle);
    const wire = (buffer: Buffer, layout: VertexLayout, divisor: number) => {
      state.bindBuffer(gl.ARRAY_BUFFER, buffer.handle);
      for (const a of layout.attributes) {
        const base = this.locations.get(a.name);
        if (base === undefined || base < 0) continue;
        const loc = base + (a.column ?? 0);
        gl.enableVertexAttribArray(loc);
        if (a.integer) gl.vertexAttribIPointer(loc, a.size, GL_TYPE[a.type], layout.stride, a.offset);
        else gl.vertexAttribPointer(loc, a.size, GL_TYPE[a.type], a.normalized ?? false, layout.stride, a.offset);
        if (divisor) gl.vertexAttribDivisor(loc, divisor);
        state.count();
      }
    };
    wire(this.vertices, this.layout, 0);
    if (this.instances) wire(this.instances.buffer, this.instances.layout, 1);
    if (this.indices) state.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indices.handle);
    // Leave no vertex array bound so later index uploads cannot land in this one.
    state.bindVertexArray(null);
  }

  bind(): void {
    this.ctx.state.bindVertexArray(this.handle);
  }

  dispose(): void {
    if (this.handle) this.ctx.gl.deleteVertexArray(this.handle);
    this.handle = null;
    this.ctx.untrack(this);
  }
}

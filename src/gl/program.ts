import { ShaderError, type ShaderStage } from '../errors.js';
import type { GLContext, GLResource } from './context.js';
import type { FlatProgram } from './flat-blocks.js';
import type { VertexArray } from './vertex-array.js';
import {
  assembleSource,
  shaderErrorFromLog,
  stageFromFileName,
  type AssembledSource,
  type ShaderFile,
} from './shader-source.js';

/** What each core puts before the user's source. WebGL2 gets GLSL ES 3.00 with precision. */
export const WEBGL2_PROLOGUE: readonly string[] = [
  '#version 300 es',
  'precision highp float;',
  'precision highp int;',
  'precision highp sampler2D;',
  'precision highp samplerCube;',
];

export interface ProgramOptions {
  defines?: Readonly<Record<string, string | number | boolean>>;
  includes?: Readonly<Record<string, string>>;
  /** Fixed attribute locations by name, so one vertex array serves several programs. */
  attributeLocations?: Readonly<Record<string, number>>;
  /** Uniform block bindings by block name; other blocks get the next free binding. */
  blockBindings?: Readonly<Record<string, number>>;
  /** Outputs captured by transform feedback, interleaved in this order into one buffer. */
  transformFeedbackVaryings?: readonly string[];
  label?: string;
}

export interface AttributeInfo {
  name: string;
  location: number;
  type: number;
  size: number;
}

export interface UniformInfo {
  name: string;
  location: WebGLUniformLocation;
  type: number;
  size: number;
}

export interface UniformBlockInfo {
  name: string;
  /** The block's index; -1 where the context has no blocks and its members are plain uniforms. */
  index: number;
  binding: number;
  size: number;
  uniforms: string[];
}

export interface SamplerInfo {
  name: string;
  unit: number;
  target: number;
}

export interface ProgramInfo {
  label: string;
  files: string[];
  stages: ShaderStage[];
  /** True when a stage runs through emulation rather than in hardware. */
  emulated: boolean;
  /** How the emulated stages run, pass by pass; absent when every stage is in hardware. */
  emulation?: string;
}

export type UniformValue = number | boolean | ArrayLike<number>;

/** One draw of triangles: a vertex array, and a range of its indices (or, without `indexType`, of its vertices). */
export interface ProgramDraw {
  vertexArray: VertexArray;
  /** The type of the vertex array's element buffer (UNSIGNED_SHORT or UNSIGNED_INT); absent for drawArrays. */
  indexType?: number;
  /** First index (or vertex) and how many. */
  start: number;
  count: number;
  /** Draws this many instances with drawElementsInstanced. */
  instances?: number;
  /** The geometry's vertex count and CPU indices: emulated stages fetch their patches through them. */
  vertexCount?: number;
  indices?: Uint16Array | Uint32Array;
}

/**
 * What the renderer draws through: a `Program` linked in hardware, or the tessellation and
 * geometry stages run by emulation (`StagePipeline`). `createProgram` in src/stages/ picks
 * one for the files and the context, as three.js's WebGLPrograms does above its programs.
 */
/**
 * Makes a program, not yet compiled, for a set of stage files. The renderer takes one
 * (RendererOptions.createProgram): plain Programs by default, or valo/stages' createProgram,
 * which emulates tessellation and geometry stages where the context lacks them.
 */
export type ProgramFactory = (ctx: GLContext, files: readonly ShaderFile[], options?: ProgramOptions) => GPUProgram;

/** The default factory: a Program, which links vertex and fragment shaders only. */
export const plainProgram: ProgramFactory = (ctx, files, options) => new Program(ctx, files, options);

export interface GPUProgram extends GLResource {
  readonly info: ProgramInfo;
  readonly options: ProgramOptions;
  readonly attributes: ReadonlyMap<string, AttributeInfo>;
  readonly uniforms: ReadonlyMap<string, UniformInfo>;
  readonly uniformBlocks: ReadonlyMap<string, UniformBlockInfo>;
  readonly samplers: ReadonlyMap<string, SamplerInfo>;
  /** Step 1: hand the sources to the driver. Does not wait. */
  compile(): void;
  /** Step 2: resolves once the driver is done, without blocking where it can say so. */
  ready(): Promise<void>;
  /** Step 3: throws a ShaderError at the user's file and line, else reflects. */
  check(): void;
  setUniform(name: string, value: UniformValue): void;
  bindTexture(name: string, texture: WebGLTexture | null): void;
  /** Makes the program current, before its uniforms are set and it draws. */
  use(): void;
  draw(d: ProgramDraw): void;
}

/** A program's flattened blocks, from the context's flattening; a ShaderError where it has none. */
function flatProgram(ctx: GLContext, file: string): FlatProgram {
  if (!ctx.blockFlattening)
    throw new ShaderError('FEATURE_UNSUPPORTED', `${file}: no uniform blocks here; use valo/node`, {
      stage: 'link',
      file,
      line: 0,
      log: '',
    });
  return ctx.blockFlattening.program(ctx);
}

/** The stage of each file: its extension's, or the one an emulation pass assembled it for. */
export function fileStages(files: readonly ShaderFile[]): ShaderStage[] {
  return files.map((f) => f.emulated?.stage ?? stageFromFileName(f.name));
}

/** A program takes one vertex and one fragment file, and at most one of each other stage. */
export function checkStageFiles(label: string, stages: readonly ShaderStage[]): void {
  for (const stage of ['tess-control', 'tess-evaluation', 'geometry'] as const) {
    const count = stages.filter((s) => s === stage).length;
    if (count > 1) {
      throw new ShaderError(
        'STAGE_MISSING',
        `${label}: a program takes at most one ${stage} shader file, got ${count}.`,
        { stage: 'link', file: label, line: 0, log: '' },
      );
    }
  }
  for (const needed of ['vertex', 'fragment'] as const) {
    const count = stages.filter((s) => s === needed).length;
    if (count !== 1) {
      throw new ShaderError(
        'STAGE_MISSING',
        `${label}: a program needs exactly one ${needed} shader file, got ${count}.`,
        { stage: 'link', file: label, line: 0, log: '' },
      );
    }
  }
}

const GL_SAMPLER_TARGET: Record<number, number> = {
  0x8b5e: 0x0de1, // SAMPLER_2D -> TEXTURE_2D
  0x8b62: 0x0de1, // SAMPLER_2D_SHADOW
  0x8dca: 0x0de1, // INT_SAMPLER_2D
  0x8dd2: 0x0de1, // UNSIGNED_INT_SAMPLER_2D
  0x8b60: 0x8513, // SAMPLER_CUBE -> TEXTURE_CUBE_MAP
  0x8dc5: 0x8513,
  0x8dcc: 0x8513,
  0x8dd4: 0x8513,
  0x8b5f: 0x806f, // SAMPLER_3D -> TEXTURE_3D
  0x8dcb: 0x806f,
  0x8dd3: 0x806f,
  0x8dc1: 0x8c1a, // SAMPLER_2D_ARRAY -> TEXTURE_2D_ARRAY
  0x8dc4: 0x8c1a,
  0x8dcf: 0x8c1a,
  0x8dd7: 0x8c1a,
};

const GL_STAGE: Partial<Record<ShaderStage, number>> = { vertex: 0x8b31, fragment: 0x8b30 };

interface CompiledStage {
  file: ShaderFile;
  stage: ShaderStage;
  assembled: AssembledSource;
  shader: WebGLShader;
}

/**
 * A linked GPU program of a vertex and a fragment shader. Compile, link and check are
 * separate steps (as in PicoGL.js), so many programs can compile at once where
 * KHR_parallel_shader_compile exists. After the check it is reflected, and uniform values
 * are cached so unchanged ones are not re-sent.
 */
export class Program implements GPUProgram {
  handle: WebGLProgram | null = null;
  readonly info: ProgramInfo;
  readonly attributes = new Map<string, AttributeInfo>();
  readonly uniforms = new Map<string, UniformInfo>();
  readonly uniformBlocks = new Map<string, UniformBlockInfo>();
  readonly samplers = new Map<string, SamplerInfo>();
  private stages: CompiledStage[] = [];
  private cache = new Map<string, Float32Array | Int32Array | Uint32Array>();
  private checked = false;
  /** Without uniform blocks: its blocks as plain uniforms (src/gl/flat-blocks.ts). */
  private flat: FlatProgram | null = null;
  constructor(
    private readonly ctx: GLContext,
    readonly files: readonly ShaderFile[],
    readonly options: ProgramOptions = {},
  ) {
    const stages = fileStages(files);
    this.info = {
      label: options.label ?? files.map((f) => f.name).join('+'),
      files: files.map((f) => f.name),
      stages,
      emulated: false,
    };
    checkStageFiles(
      this.info.label,
      files.map((f, i) => (f.emulated ? 'vertex' : stages[i]!)),
    );
    const other = files.find((f, i) => !f.emulated && stages[i] !== 'vertex' && stages[i] !== 'fragment');
    if (other) {
      throw new ShaderError(
        'STAGE_UNSUPPORTED',
        `${other.name}: a Program links vertex and fragment shaders only; make programs with other stages with createProgram from valo/stages (for a Renderer: new Renderer(canvas, { createProgram })), which runs them by emulation where the context lacks them.`,
        { stage: stageFromFileName(other.name), file: other.name, line: 0, log: '' },
      );
    }
    ctx.track(this);
  }

  /** Creates a program and waits for it without blocking, where the driver allows. */
  static async create(ctx: GLContext, files: readonly ShaderFile[], options?: ProgramOptions): Promise<Program> {
    const p = new Program(ctx, files, options);
    p.compile();
    await p.ready();
    p.check();
    return p;
  }

  /** Creates, compiles, links and checks at once. */
  static createSync(ctx: GLContext, files: readonly ShaderFile[], options?: ProgramOptions): Program {
    const p = new Program(ctx, files, options);
    p.compile();
    p.check();
    return p;
  }

  /** Step 1: hand the sources to the driver and start the link. Does not wait. */
  compile(): void {
    const gl = this.ctx.gl;
    const handle = gl.createProgram();
    if (!handle)
      throw new ShaderError('PROGRAM_CREATE', `${this.info.label}: GL gave no program object (context lost?).`, {
        stage: 'link',
        file: this.info.label,
        line: 0,
        log: '',
      });
    this.handle = handle;
    this.flat = null;
    this.stages = this.files.map((file, i) => {
      const stage = this.info.stages[i]!;
      let assembled =
        file.emulated?.assembled ??
        assembleSource(file, {
          prologue: WEBGL2_PROLOGUE,
          defines: this.options.defines,
          includes: this.options.includes,
        });
      if (!this.ctx.caps.uniformBlocks && /\buniform\s+\w+\s*\{/.test(assembled.text)) {
        // headless-gl: blocks become plain uniforms, set from the bound buffer's bytes.
        const flat = (this.flat ??= flatProgram(this.ctx, file.name));
        assembled = flat.flatten(assembled, file.name);
      }
      const shader = gl.createShader(GL_STAGE[file.emulated ? 'vertex' : stage]!)!;
      gl.shaderSource(shader, assembled.text);
      gl.compileShader(shader);
      gl.attachShader(handle, shader);
      return { file, stage, assembled, shader };
    });
    for (const [name, loc] of Object.entries(this.options.attributeLocations ?? {})) {
      gl.bindAttribLocation(handle, loc, name);
    }
    if (this.options.transformFeedbackVaryings?.length)
      gl.transformFeedbackVaryings(handle, [...this.options.transformFeedbackVaryings], gl.INTERLEAVED_ATTRIBS);
    gl.linkProgram(handle);
    this.checked = false;
  }

  /** Resolves once the driver is done, polling COMPLETION_STATUS_KHR instead of blocking. */
  async ready(): Promise<void> {
    const ext = this.ctx.parallelExt;
    const gl = this.ctx.gl;
    if (!ext || !this.handle) return;
    while (!gl.getProgramParameter(this.handle, ext.COMPLETION_STATUS_KHR) && !gl.isContextLost()) {
      await new Promise((r) => setTimeout(r, 4));
    }
  }

  /** Step 3: read the results, throw a ShaderError with the user's file and line, reflect. */
  check(): void {
    if (this.checked) return;
    const gl = this.ctx.gl;
    const handle = this.handle!;
    try {
      if (!gl.getProgramParameter(handle, gl.LINK_STATUS)) {
        for (const s of this.stages) {
          if (!gl.getShaderParameter(s.shader, gl.COMPILE_STATUS)) {
            const log = gl.getShaderInfoLog(s.shader) ?? '';
            throw shaderErrorFromLog('SHADER_COMPILE', s.stage, s.assembled, s.file.name, log);
          }
        }
        const log = gl.getProgramInfoLog(handle) ?? '';
        throw shaderErrorFromLog('SHADER_LINK', 'link', undefined, this.info.label, log);
      }
    } finally {
      for (const s of this.stages) {
        gl.detachShader(handle, s.shader);
        gl.deleteShader(s.shader);
      }
      this.stages = [];
    }
    this.reflect();
    this.checked = true;
  }

  private reflect(): void {
    const gl = this.ctx.gl;
    const handle = this.handle!;
    this.attributes.clear();
    this.uniforms.clear();
    this.uniformBlocks.clear();
    this.samplers.clear();
    this.cache.clear();

    const attribCount = gl.getProgramParameter(handle, gl.ACTIVE_ATTRIBUTES) as number;
    for (let i = 0; i < attribCount; i++) {
      const a = gl.getActiveAttrib(handle, i)!;
      if (a.name.startsWith('gl_')) continue;
      this.attributes.set(a.name, {
        name: a.name,
        location: gl.getAttribLocation(handle, a.name),
        type: a.type,
        size: a.size,
      });
    }

    const blockCount = this.ctx.caps.uniformBlocks
      ? (gl.getProgramParameter(handle, gl.ACTIVE_UNIFORM_BLOCKS) as number)
      : 0;
    const fixed = this.options.blockBindings ?? {};
    let nextBinding = Math.max(-1, ...Object.values(fixed)) + 1;
    const blockOf = new Map<number, string>();
    for (let i = 0; i < blockCount; i++) {
      const name = gl.getActiveUniformBlockName(handle, i)!;
      const binding = fixed[name] ?? nextBinding++;
      gl.uniformBlockBinding(handle, i, binding);
      const indices = gl.getActiveUniformBlockParameter(
        handle,
        i,
        gl.UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES,
      ) as Uint32Array;
      const size = gl.getActiveUniformBlockParameter(handle, i, gl.UNIFORM_BLOCK_DATA_SIZE) as number;
      const uniforms: string[] = [];
      for (const u of indices) {
        const info = gl.getActiveUniform(handle, u)!;
        uniforms.push(info.name);
        blockOf.set(u, name);
      }
      this.uniformBlocks.set(name, { name, index: i, binding, size, uniforms });
    }

    const flatMembers = this.flat?.reflect(handle, (name) => fixed[name] ?? nextBinding++, this.uniformBlocks);
    const uniformCount = gl.getProgramParameter(handle, gl.ACTIVE_UNIFORMS) as number;
    let unit = 0;
    const state = this.ctx.state;
    state.useProgram(handle);
    for (let i = 0; i < uniformCount; i++) {
      if (blockOf.has(i)) continue;
      const u = gl.getActiveUniform(handle, i)!;
      const location = gl.getUniformLocation(handle, u.name);
      if (!location) continue;
      const name = u.name.endsWith('[0]') ? u.name.slice(0, -3) : u.name;
      if (flatMembers?.has(name)) continue;
      this.uniforms.set(name, { name, location, type: u.type, size: u.size });
      const target = GL_SAMPLER_TARGET[u.type];
      if (target !== undefined) {
        // Each sampler gets its own unit once, here; draws only bind textures.
        const units = Int32Array.from({ length: u.size }, () => unit++);
        gl.uniform1iv(location, units);
        state.count('uniformUploads');
        this.samplers.set(name, { name, unit: units[0]!, target });
      }
    }
  }

  /** Sets a uniform, skipping the GL call if the cached value is the same. Unknown names are ignored. */
  setUniform(name: string, value: UniformValue): void {
    const u = this.uniforms.get(name);
    if (u) this.send(u, value);
  }

  /** Sends a uniform's value unless the cache holds it already. */
  private send(u: UniformInfo, value: UniformValue): void {
    const name = u.name;
    const state = this.ctx.state;
    let cached = this.cache.get(name);
    const scalar = typeof value === 'number' || typeof value === 'boolean';
    const n = scalar ? 1 : (value as ArrayLike<number>).length;
    if (cached && cached.length === n) {
      // Compare as stored: a float cache holds fround(value), an int cache truncates.
      const probe =
        cached instanceof Float32Array
          ? Math.fround
          : cached instanceof Uint32Array
            ? (x: number) => x >>> 0
            : (x: number) => x | 0;
      let same = true;
      if (scalar) same = cached[0] === probe(Number(value));
      else
        for (let i = 0; i < n; i++)
          if (cached[i] !== probe((value as ArrayLike<number>)[i]!)) {
            same = false;
            break;
          }
      if (same) return state.skip();
    }
    const isInt = isIntType(u.type);
    const isUint = u.type === 0x1405 || (u.type >= 0x8dc6 && u.type <= 0x8dc8);
    if (!cached || cached.length !== n) {
      cached = isUint ? new Uint32Array(n) : isInt ? new Int32Array(n) : new Float32Array(n);
      this.cache.set(name, cached);
    }
    if (scalar) cached[0] = Number(value);
    else cached.set(value as ArrayLike<number>);
    state.useProgram(this.handle);
    upload(this.ctx.gl, u, cached);
    state.count('uniformUploads');
  }

  /** Binds a texture to the unit this program gave the sampler. */
  bindTexture(name: string, texture: WebGLTexture | null): void {
    const s = this.samplers.get(name);
    if (!s) return;
    this.ctx.state.bindTexture(s.unit, s.target, texture);
  }

  use(): void {
    this.ctx.state.useProgram(this.handle);
  }

  /** Draws triangles through the state cache; use() the program first, with its uniforms set. */
  draw(d: ProgramDraw): void {
    this.flat?.sync((u, v) => this.send(u, v));
    const state = this.ctx.state;
    const TRIANGLES = 0x0004;
    d.vertexArray.bind();
    if (d.indexType === undefined) return state.drawArrays(TRIANGLES, d.start, d.count);
    const offset = d.start * (d.indexType === 0x1405 ? 4 : 2);
    if (d.instances !== undefined) state.drawElementsInstanced(TRIANGLES, d.count, d.indexType, offset, d.instances);
    else state.drawElements(TRIANGLES, d.count, d.indexType, offset);
  }

  restore(): void {
    this.compile();
    this.check();
  }

  dispose(): void {
    if (this.handle) this.ctx.gl.deleteProgram(this.handle);
    this.handle = null;
    this.ctx.untrack(this);
  }
}

function isIntType(type: number): boolean {
  return (
    type === 0x1404 || // INT
    type === 0x8b56 || // BOOL
    (type >= 0x8b53 && type <= 0x8b55) || // INT_VEC2..4
    (type >= 0x8b57 && type <= 0x8b59) // BOOL_VEC2..4
  );
}

function upload(gl: WebGL2RenderingContext, u: UniformInfo, v: Float32Array | Int32Array | Uint32Array): void {
  const l = u.location;
  switch (u.type) {
    case 0x1406:
      return gl.uniform1fv(l, v as Float32Array);
    case 0x8b50:
      return gl.uniform2fv(l, v as Float32Array);
    case 0x8b51:
      return gl.uniform3fv(l, v as Float32Array);
    case 0x8b52:
      return gl.uniform4fv(l, v as Float32Array);
    case 0x8b5a:
      return gl.uniformMatrix2fv(l, false, v as Float32Array);
    case 0x8b5b:
      return gl.uniformMatrix3fv(l, false, v as Float32Array);
    case 0x8b5c:
      return gl.uniformMatrix4fv(l, false, v as Float32Array);
    case 0x1404:
    case 0x8b56:
      return gl.uniform1iv(l, v as Int32Array);
    case 0x8b53:
    case 0x8b57:
      return gl.uniform2iv(l, v as Int32Array);
    case 0x8b54:
    case 0x8b58:
      return gl.uniform3iv(l, v as Int32Array);
    case 0x8b55:
    case 0x8b59:
      return gl.uniform4iv(l, v as Int32Array);
    case 0x1405:
      return gl.uniform1uiv(l, v as Uint32Array);
    case 0x8dc6:
      return gl.uniform2uiv(l, v as Uint32Array);
    case 0x8dc7:
      return gl.uniform3uiv(l, v as Uint32Array);
    case 0x8dc8:
      return gl.uniform4uiv(l, v as Uint32Array);
    default:
      // Samplers are set once at link; other types are not used by valo.
      return;
  }
}

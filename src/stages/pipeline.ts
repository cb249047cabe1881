// Tessellation and geometry stages on WebGL2, which has neither. A program linked from
// .vert/.tesc/.tese/.geom/.frag files runs as a chain of passes:
//   vertex    the user's vertex shader over the mesh's vertices, outputs captured by
//             transform feedback into a record texture (one RGBA32F texel per varying);
//   control   one pass invocation per patch runs every invocation of the control shader,
//             phase by phase between barrier() calls; levels and outputs are captured;
//   generator the levels are read back and the CPU tessellator (tessellator.ts) builds
//             each patch's domain points and primitives, cached per levels;
//   evaluation the evaluation shader as a vertex shader over those points, drawn, or
//             captured when a geometry shader follows;
//   geometry  one pass invocation per output slot (primitive × max_vertices) keeps the
//             slot-th emitted vertex; strips are assembled into an index buffer and drawn.
// Transform feedback can hold only so many components, so a pass whose records are wider
// runs once per chunk of texels.
import { ShaderError, ValoError, type ShaderStage } from '../errors.js';
import type { GLContext } from '../gl/context.js';
import {
  Program,
  checkStageFiles,
  fileStages,
  type AttributeInfo,
  type GPUProgram,
  type ProgramDraw,
  type ProgramInfo,
  type ProgramOptions,
  type SamplerInfo,
  type UniformBlockInfo,
  type UniformInfo,
  type UniformValue,
} from '../gl/program.js';
import type { ShaderFile } from '../gl/shader-source.js';
import { parseStage } from './glsl.js';
import {
  RECORD_TEXTURE_WIDTH,
  chunkCount,
  geometryDrawSource,
  recordSamplers,
  rewriteControl,
  rewriteEvaluation,
  rewriteGeometry,
  rewriteVertex,
  type ControlCapture,
  type EvaluationPass,
  type GeometryCapture,
  type GeometryInput,
  type PassSource,
  type RecordLayout,
  type VertexCapture,
} from './rewrite.js';
import { tessellate } from './tessellator.js';

/** How much work the last draw made, for benchmarks and the viewer. */
export interface StageDrawStats {
  patches: number;
  domainPoints: number;
  /** Primitives the tessellator generated. */
  generated: number;
  /** Primitives drawn after the geometry stage (or the tessellator when there is none). */
  drawn: number;
}

const CAPTURE_FRAGMENT: ShaderFile = {
  name: 'capture.frag',
  source: 'out vec4 _valo_color;\nvoid main() { _valo_color = vec4(0.0); }\n',
};
/** Triangles of the mesh are patches of three control points, as the desktop twin draws them. */
const PATCH_VERTICES = 3;

interface Pass {
  source: PassSource;
  programs: Program[];
}

interface Scratch {
  buffer: WebGLBuffer;
  bytes: number;
  texture: WebGLTexture;
  rows: number;
}

const GL_RASTERIZER_DISCARD = 0x8c89;

/** The stages of a program, run by emulation where the context lacks them (`createProgram` picks it). */
export class StagePipeline implements GPUProgram {
  /** Says how each stage runs; `info.emulation` too. */
  readonly description: string;
  readonly info: ProgramInfo;
  readonly options: ProgramOptions;
  /** The draw program's names, then every pass's own, so `has()` answers for the whole chain. */
  readonly attributes = new Map<string, AttributeInfo>();
  readonly uniforms = new Map<string, UniformInfo>();
  readonly uniformBlocks = new Map<string, UniformBlockInfo>();
  readonly samplers = new Map<string, SamplerInfo>();
  readonly lastDraw: StageDrawStats = { patches: 0, domainPoints: 0, generated: 0, drawn: 0 };
  private readonly perChunk: number;
  private readonly label: string;
  private readonly vertex: Pass;
  private readonly control?: Pass & { source: ControlCapture };
  private readonly evaluation?: Pass & { source: EvaluationPass };
  private readonly geometry?: Pass & { source: GeometryCapture };
  private readonly draw_: Program;
  private readonly all: Program[] = [];
  private textures = new Map<string, WebGLTexture | null>();
  private scratch = new Map<string, Scratch>();
  private indexTextures = new WeakMap<Uint16Array | Uint32Array, { texture: WebGLTexture; rows: number }>();
  /** Every index texture made, so dispose() can free them (the WeakMap cannot be walked). */
  private indexTextureList: WebGLTexture[] = [];
  private emptyVao: WebGLVertexArrayObject | null = null;
  private domainVao: WebGLVertexArrayObject | null = null;
  private domainBuffer: WebGLBuffer | null = null;
  private domainIndexBuffer: WebGLBuffer | null = null;
  private domainIndexTexture: WebGLTexture | null = null;
  private domainKey: Float32Array | null = null;
  private domain: { points: number; indices: Uint32Array; primitives: number } | null = null;
  private drawVao: WebGLVertexArrayObject | null = null;
  private drawIndexBuffer: WebGLBuffer | null = null;

  constructor(
    private readonly ctx: GLContext,
    files: readonly ShaderFile[],
    options: ProgramOptions,
  ) {
    const gl = ctx.gl;
    this.options = options;
    // One texel a varying: as many as one transform feedback captures, and as the vertex
    // shader can output beside gl_Position.
    const tf = (gl.getParameter(gl.MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS) as number) / 4;
    const varyings =
      Math.min(
        gl.getParameter(gl.MAX_VARYING_VECTORS) as number,
        (gl.getParameter(gl.MAX_VERTEX_OUTPUT_COMPONENTS) as number) / 4,
      ) - 1;
    this.perChunk = Math.max(1, Math.floor(Math.min(tf, varyings)));
    const label = options.label ?? files.map((f) => f.name).join('+');
    const stages = fileStages(files);
    checkStageFiles(label, stages);
    const byStage = new Map<ShaderStage, ShaderFile>();
    files.forEach((f, i) => byStage.set(stages[i]!, f));
    const file = (s: ShaderStage) => byStage.get(s);
    const vert = file('vertex')!,
      frag = file('fragment')!;
    const tesc = file('tess-control'),
      tese = file('tess-evaluation'),
      geom = file('geometry');
    this.label = label;
    if (tesc && !tese)
      throw missing(label, `${tesc.name} has no tessellation evaluation shader to go with it; add a .tese file.`);
    if (tese && !tesc) {
      throw new ShaderError(
        'STAGE_UNSUPPORTED',
        `${tese.name}: valo's WebGL2 emulation needs a tessellation control shader (.tesc) before the evaluation shader; add one that sets the levels.`,
        {
          stage: 'tess-evaluation',
          file: tese.name,
          line: 0,
          log: '',
        },
      );
    }
    const src = { defines: options.defines, includes: options.includes };
    const sub = (name: string, f: ShaderFile[], extra: Partial<ProgramOptions>) =>
      this.track(
        new Program(ctx, f, {
          blockBindings: options.blockBindings,
          attributeLocations: options.attributeLocations,
          label: `${label}: ${name}`,
          ...extra,
        }),
      );
    const capturePrograms = (p: PassSource, extra: Partial<ProgramOptions> = {}) =>
      p.chunks.map((c, i) =>
        sub(
          `${p.stage} capture ${i + 1}/${p.chunks.length}`,
          [{ name: p.file, source: '', emulated: { stage: p.stage, assembled: c.source } }, CAPTURE_FRAGMENT],
          {
            transformFeedbackVaryings: c.varyings,
            ...extra,
          },
        ),
      );

    try {
      const v = rewriteVertex(parseStage(vert, 'vertex', src), this.perChunk);
      this.vertex = { source: v, programs: capturePrograms(v) };
      let last: { layout: RecordLayout; file: string; drawn: GeometryInput } = {
        layout: v.layout,
        file: vert.name,
        drawn: 'triangles',
      };
      const parts: string[] = [
        `vertex: ${vert.name} captured by transform feedback (${v.layout.texels} texels a vertex)`,
      ];
      if (tesc && tese) {
        const c = rewriteControl(
          parseStage(tesc, 'tess-control', src),
          v.layout,
          vert.name,
          PATCH_VERTICES,
          this.perChunk,
        );
        this.control = { source: c, programs: capturePrograms(c) };
        const e = rewriteEvaluation(parseStage(tese, 'tess-evaluation', src), c, tesc.name, this.perChunk, !!geom);
        const domainAttr = { attributeLocations: { _valo_domain: 0 } };
        this.evaluation = { source: e, programs: geom ? capturePrograms(e, domainAttr) : [] };
        if (e.layout)
          last = {
            layout: e.layout,
            file: tese.name,
            drawn: e.pointMode ? 'points' : e.mode === 'isolines' ? 'lines' : 'triangles',
          };
        parts.push(
          `tess-control: ${tesc.name} once per patch through transform feedback (${c.vertices} invocations, ${c.chunks.length} pass${c.chunks.length > 1 ? 'es' : ''})`,
          `primitive generator: on the CPU (${e.mode}, ${e.spacing}, ${e.order}${e.pointMode ? ', point_mode' : ''})`,
          `tess-evaluation: ${tese.name} as a vertex shader over the domain points${geom ? ', captured' : ''}`,
        );
        if (!geom)
          this.draw_ = sub(
            'draw',
            [
              { name: tese.name, source: '', emulated: { stage: 'tess-evaluation', assembled: e.chunks[0]!.source } },
              frag,
            ],
            { ...src, ...domainAttr },
          );
      }
      if (geom) {
        const g = rewriteGeometry(parseStage(geom, 'geometry', src), last.layout, last.file, last.drawn, this.perChunk);
        this.geometry = { source: g, programs: capturePrograms(g) };
        parts.push(
          `geometry: ${geom.name} through transform feedback (${g.maxVertices} slots a primitive), strips assembled into an index buffer`,
        );
        this.draw_ = sub(
          'draw',
          [
            {
              name: geom.name,
              source: '',
              emulated: { stage: 'geometry', assembled: geometryDrawSource(g, this.perChunk) },
            },
            frag,
          ],
          src,
        );
      }
      this.draw_ ??= sub('draw', [vert, frag], src);
      this.description = parts.join('; ');
      this.info = { label, files: files.map((f) => f.name), stages, emulated: true, emulation: this.description };
    } catch (e) {
      // A later stage failed to rewrite: the passes made so far go.
      for (const p of this.all) p.dispose();
      throw e;
    }
    ctx.track(this);
  }

  private track(p: Program): Program {
    this.all.push(p);
    return p;
  }

  /** Every program the stages run as, the draw program last. */
  get programs(): readonly Program[] {
    return this.all;
  }

  get drawProgram(): Program {
    return this.draw_;
  }

  compile(): void {
    for (const p of this.all) p.compile();
  }

  async ready(): Promise<void> {
    await Promise.all(this.all.map((p) => p.ready()));
  }

  check(): void {
    for (const p of this.all) p.check();
    // The draw program's reflection stands for the chain (the Frame block, samplers); every
    // pass's names are there too (a uniform only the control shader reads, say), and
    // setUniform and bindTexture reach every pass.
    const d = this.draw_;
    const into = <T>(
      to: Map<string, T>,
      pick: (p: Program) => ReadonlyMap<string, T>,
      internal: boolean,
      passes = true,
    ) => {
      to.clear();
      for (const [k, v] of pick(d)) to.set(k, v);
      if (passes)
        for (const p of this.all)
          for (const [k, v] of pick(p)) if (!to.has(k) && !(internal && k.startsWith('_valo_'))) to.set(k, v);
    };
    into(this.attributes, (p) => p.attributes, false, false);
    into(this.uniformBlocks, (p) => p.uniformBlocks, false);
    into(this.uniforms, (p) => p.uniforms, true);
    into(this.samplers, (p) => p.samplers, true);
  }

  /** Each pass binds its own program as it runs. */
  use(): void {}

  setUniform(name: string, value: UniformValue): void {
    for (const p of this.all) p.setUniform(name, value);
  }

  /** Remembered and bound to each pass's own unit for it as it runs. */
  bindTexture(name: string, texture: WebGLTexture | null): void {
    this.textures.set(name, texture);
  }

  private usePass(p: Program, internal: Record<string, WebGLTexture | null> = {}): void {
    p.use();
    for (const [name, t] of this.textures) p.bindTexture(name, t);
    for (const [name, t] of Object.entries(internal)) p.bindTexture(name, t);
  }

  /** Runs the passes over the draw's triangles, as patches. It needs the geometry's CPU indices and vertex count. */
  draw(d: ProgramDraw): void {
    const ctx = this.ctx;
    const gl = ctx.gl;
    const state = ctx.state;
    if (!d.indices || d.vertexCount === undefined || d.instances !== undefined) {
      throw new ValoError(
        'STAGE_DRAW',
        `${this.label}: emulated stages draw one indexed mesh at a time, with its CPU indices and vertex count.`,
      );
    }
    if (d.count < 3) return;
    this.emptyVao ??= gl.createVertexArray();
    const indexTexture = this.indexTexture(d.indices);
    const stats = this.lastDraw;
    stats.patches = d.count / 3;
    stats.domainPoints = 0;
    stats.generated = stats.drawn = d.count / 3;

    gl.enable(GL_RASTERIZER_DISCARD);
    try {
      const vertexRecords = this.capture('v', this.vertex, d.vertexArray.handle, d.vertexCount, {});
      let input = {
        records: vertexRecords,
        layout: this.vertex.source.layout!,
        indices: indexTexture,
        first: d.start,
        primitives: d.count / 3,
      };
      if (this.control && this.evaluation) {
        const patches = d.count / PATCH_VERTICES;
        const internal: Record<string, WebGLTexture | null> = { _valo_indices: indexTexture };
        recordSamplers('_valo_v', this.vertex.source.layout!, this.perChunk).forEach(
          (n, i) => (internal[n] = vertexRecords[i]!),
        );
        for (const p of this.control.programs) p.setUniform('_valo_first', d.start);
        const controlRecords = this.capture('c', this.control, this.emptyVao, patches, internal);
        const domain = this.generate(patches);
        stats.domainPoints = domain.points;
        stats.generated = stats.drawn = domain.primitives;
        const controlInputs: Record<string, WebGLTexture | null> = {};
        recordSamplers('_valo_c', this.control.source.layout, this.perChunk).forEach(
          (n, i) => (controlInputs[n] = controlRecords[i]!),
        );
        const e = this.evaluation.source;
        if (!this.geometry) {
          gl.disable(GL_RASTERIZER_DISCARD);
          if (!domain.indices.length) return;
          this.usePass(this.draw_, controlInputs);
          state.bindVertexArray(this.domainVao);
          state.drawElements(
            e.pointMode ? gl.POINTS : e.mode === 'isolines' ? gl.LINES : gl.TRIANGLES,
            domain.indices.length,
            gl.UNSIGNED_INT,
            0,
          );
          return;
        }
        const evaluated = this.capture('e', this.evaluation, this.domainVao, domain.points, controlInputs);
        input = {
          records: evaluated,
          layout: e.layout!,
          indices: this.domainIndexTexture!,
          first: 0,
          primitives: domain.primitives,
        };
      }
      if (!this.geometry) return;
      const g = this.geometry.source;
      const internal: Record<string, WebGLTexture | null> = { _valo_indices: input.indices };
      recordSamplers('_valo_v', input.layout, this.perChunk).forEach((n, i) => (internal[n] = input.records[i]!));
      for (const p of this.geometry.programs) p.setUniform('_valo_first', input.first);
      const slots = input.primitives * g.maxVertices;
      const records = this.capture('g', this.geometry, this.emptyVao, slots, internal);
      const indices = this.assemble(slots, g);
      stats.drawn =
        g.output === 'triangle_strip'
          ? indices.length / 3
          : g.output === 'line_strip'
            ? indices.length / 2
            : indices.length;
      gl.disable(GL_RASTERIZER_DISCARD);
      if (!indices.length) return;
      const outputs: Record<string, WebGLTexture | null> = {};
      recordSamplers('_valo_g', g.layout, this.perChunk).forEach((n, i) => (outputs[n] = records[i]!));
      this.usePass(this.draw_, outputs);
      if (!this.drawVao) {
        this.drawVao = gl.createVertexArray();
        this.drawIndexBuffer = gl.createBuffer();
        state.bindVertexArray(this.drawVao);
        gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.drawIndexBuffer);
      }
      state.bindVertexArray(this.drawVao);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STREAM_DRAW);
      state.count('bufferUploads');
      state.drawElements(
        g.output === 'triangle_strip' ? gl.TRIANGLES : g.output === 'line_strip' ? gl.LINES : gl.POINTS,
        indices.length,
        gl.UNSIGNED_INT,
        0,
      );
    } finally {
      gl.disable(GL_RASTERIZER_DISCARD);
    }
  }

  /** Runs a capture pass over `count` invocations, one program per chunk, and returns each chunk's record texture. */
  private capture(
    tag: string,
    pass: Pass,
    vao: WebGLVertexArrayObject | null,
    count: number,
    internal: Record<string, WebGLTexture | null>,
  ): WebGLTexture[] {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const layout = pass.source.layout!;
    const out: WebGLTexture[] = [];
    state.bindVertexArray(vao);
    pass.programs.forEach((program, c) => {
      const texels = Math.min(this.perChunk, layout.texels - c * this.perChunk);
      const s = this.scratchFor(`${tag}${c}`, count * texels);
      this.usePass(program, internal);
      state.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, s.buffer);
      gl.beginTransformFeedback(gl.POINTS);
      state.drawArrays(gl.POINTS, 0, count);
      gl.endTransformFeedback();
      state.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
      // The records become a texture the next pass fetches from, without leaving the GPU.
      state.bindBuffer(gl.PIXEL_UNPACK_BUFFER, s.buffer);
      this.plainUnpack();
      this.bindForUpload(s.texture);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, RECORD_TEXTURE_WIDTH, s.rows, 0, gl.RGBA, gl.FLOAT, 0);
      state.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
      state.count('bufferUploads');
      out.push(s.texture);
    });
    return out;
  }

  /** Unpack state for raw data: WebGL refuses flipped or premultiplied uploads from a buffer. */
  private plainUnpack(): void {
    const { gl, state } = this.ctx;
    state.pixelStore(gl.UNPACK_FLIP_Y_WEBGL, false);
    state.pixelStore(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    state.pixelStore(gl.UNPACK_ALIGNMENT, 4);
  }

  /** Binds on the upload unit (see uploadUnit), active for the upload. */
  private bindForUpload(texture: WebGLTexture): void {
    this.ctx.state.bindTextureForUpload(this.uploadUnit, this.ctx.gl.TEXTURE_2D, texture);
  }

  /** The last texture unit, kept for uploads so no program's binding is disturbed. */
  private get uploadUnit(): number {
    return this.ctx.caps.maxTextureUnits - 1;
  }

  private scratchFor(key: string, texels: number): Scratch {
    const gl = this.ctx.gl;
    const rows = Math.max(1, Math.ceil(texels / RECORD_TEXTURE_WIDTH));
    if (rows > this.ctx.caps.maxTextureSize) {
      throw new ValoError(
        'STAGE_TOO_LARGE',
        `${this.label}: one draw through the emulated stages needs ${texels} record texels, more than a ${RECORD_TEXTURE_WIDTH} × ${this.ctx.caps.maxTextureSize} texture holds; lower the tessellation levels or max_vertices, or split the mesh.`,
      );
    }
    const bytes = rows * RECORD_TEXTURE_WIDTH * 16;
    let s = this.scratch.get(key);
    if (!s) {
      const texture = gl.createTexture()!;
      this.bindForUpload(texture);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      s = { buffer: gl.createBuffer()!, bytes: 0, texture, rows: 0 };
      this.scratch.set(key, s);
    }
    if (s.bytes < bytes) {
      this.ctx.state.bindBuffer(gl.COPY_WRITE_BUFFER, s.buffer);
      gl.bufferData(gl.COPY_WRITE_BUFFER, bytes, gl.DYNAMIC_COPY);
      // WebGL2 refuses a transform feedback into a buffer still bound elsewhere.
      this.ctx.state.bindBuffer(gl.COPY_WRITE_BUFFER, null);
      s.bytes = bytes;
    }
    s.rows = rows;
    return s;
  }

  /** Indices as an R32UI texture, so passes can fetch the vertices of any patch or primitive. */
  private indexTexture(indices: Uint16Array | Uint32Array): WebGLTexture {
    const cached = this.indexTextures.get(indices);
    if (cached) return cached.texture;
    const texture = this.ctx.gl.createTexture()!;
    this.uploadIndices(texture, indices);
    this.indexTextures.set(indices, { texture, rows: 0 });
    this.indexTextureList.push(texture);
    return texture;
  }

  private uploadIndices(texture: WebGLTexture, indices: Uint16Array | Uint32Array): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const rows = Math.max(1, Math.ceil(indices.length / RECORD_TEXTURE_WIDTH));
    const data = new Uint32Array(rows * RECORD_TEXTURE_WIDTH);
    data.set(indices);
    state.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
    this.plainUnpack();
    this.bindForUpload(texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.R32UI, RECORD_TEXTURE_WIDTH, rows, 0, gl.RED_INTEGER, gl.UNSIGNED_INT, data);
    state.count('bufferUploads');
  }

  /**
   * Reads the control pass's levels back and builds every patch's domain: one vertex
   * (u, v, w, patch) per point and the primitives over them. Unchanged levels reuse the
   * last frame's buffers.
   */
  private generate(patches: number): { points: number; indices: Uint32Array; primitives: number } {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const e = this.evaluation!.source;
    const layout = this.control!.source.layout;
    const texels = Math.min(this.perChunk, layout.texels);
    const records = new Float32Array(patches * texels * 4);
    state.bindBuffer(gl.COPY_READ_BUFFER, this.scratch.get('c0')!.buffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, records);
    state.bindBuffer(gl.COPY_READ_BUFFER, null);
    const levels = new Float32Array(patches * 8);
    for (let p = 0; p < patches; p++) levels.set(records.subarray(p * texels * 4, p * texels * 4 + 8), p * 8);
    const key = this.domainKey;
    if (this.domain && key && key.length === levels.length && key.every((x, i) => Object.is(x, levels[i])))
      return this.domain;

    const domains = [];
    let points = 0,
      indexCount = 0,
      primitives = 0;
    for (let p = 0; p < patches; p++) {
      const l = levels.subarray(p * 8, p * 8 + 8);
      const outer =
        e.mode === 'triangles'
          ? [l[0]!, l[1]!, l[2]!]
          : e.mode === 'quads'
            ? [l[0]!, l[1]!, l[2]!, l[3]!]
            : [l[0]!, l[1]!];
      const inner = e.mode === 'triangles' ? [l[4]!] : e.mode === 'quads' ? [l[4]!, l[5]!] : [];
      const d = tessellate(e.mode, e.spacing, { outer, inner }, e.pointMode, e.order);
      domains.push(d);
      points += d.coords.length / 3;
      indexCount += d.indices.length;
      primitives += d.primitives;
    }
    const vertices = new Float32Array(points * 4);
    const indices = new Uint32Array(indexCount);
    let base = 0,
      at = 0;
    domains.forEach((d, p) => {
      const n = d.coords.length / 3;
      for (let k = 0; k < n; k++) {
        vertices.set(d.coords.subarray(k * 3, k * 3 + 3), (base + k) * 4);
        vertices[(base + k) * 4 + 3] = p;
      }
      for (let k = 0; k < d.indices.length; k++) indices[at + k] = d.indices[k]! + base;
      base += n;
      at += d.indices.length;
    });
    if (!this.domainVao) {
      this.domainVao = gl.createVertexArray();
      this.domainBuffer = gl.createBuffer();
      this.domainIndexBuffer = gl.createBuffer();
      state.bindVertexArray(this.domainVao);
      state.bindBuffer(gl.ARRAY_BUFFER, this.domainBuffer);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 4, gl.FLOAT, false, 16, 0);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.domainIndexBuffer);
    }
    state.bindVertexArray(this.domainVao);
    state.bindBuffer(gl.ARRAY_BUFFER, this.domainBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.DYNAMIC_DRAW);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.DYNAMIC_DRAW);
    state.count('bufferUploads');
    if (this.geometry) {
      this.domainIndexTexture ??= gl.createTexture();
      this.uploadIndices(this.domainIndexTexture!, indices);
    }
    this.domainKey = levels;
    this.domain = { points, indices, primitives };
    return this.domain;
  }

  /** Reads the geometry pass's slot flags back and joins each primitive's strips into a list. */
  private assemble(slots: number, g: GeometryCapture): Uint32Array {
    const gl = this.ctx.gl;
    const texels = Math.min(this.perChunk, g.layout.texels);
    const records = new Float32Array(slots * texels * 4);
    this.ctx.state.bindBuffer(gl.COPY_READ_BUFFER, this.scratch.get('g0')!.buffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, records);
    this.ctx.state.bindBuffer(gl.COPY_READ_BUFFER, null);
    const out: number[] = [];
    const m = g.maxVertices;
    const run: number[] = [];
    const flush = () => {
      if (g.output === 'points') out.push(...run);
      else if (g.output === 'line_strip') for (let k = 0; k + 1 < run.length; k++) out.push(run[k]!, run[k + 1]!);
      // GL's strip order: odd triangles swap their first two vertices, keeping one winding.
      else
        for (let k = 0; k + 2 < run.length; k++)
          out.push(...(k & 1 ? [run[k + 1]!, run[k]!, run[k + 2]!] : [run[k]!, run[k + 1]!, run[k + 2]!]));
      run.length = 0;
    };
    for (let p = 0; p * m < slots; p++) {
      let strip = -1;
      for (let s = 0; s < m; s++) {
        const r = p * m + s;
        if (records[r * texels * 4]! < 0.5) continue;
        const id = records[r * texels * 4 + 1]!;
        if (id !== strip) {
          flush();
          strip = id;
        }
        run.push(r);
      }
      flush();
    }
    return Uint32Array.from(out);
  }

  restore(): void {
    // Scratch objects died with the context; they are made again on the next draw.
    this.scratch.clear();
    this.indexTextures = new WeakMap();
    this.indexTextureList = [];
    this.emptyVao = this.domainVao = this.drawVao = null;
    this.domainBuffer = this.domainIndexBuffer = this.drawIndexBuffer = null;
    this.domainIndexTexture = null;
    this.domain = this.domainKey = null;
  }

  dispose(): void {
    const gl = this.ctx.gl;
    const state = this.ctx.state;
    const buffers = [
      ...[...this.scratch.values()].map((s) => s.buffer),
      this.domainBuffer,
      this.domainIndexBuffer,
      this.drawIndexBuffer,
    ];
    const textures = [
      ...[...this.scratch.values()].map((s) => s.texture),
      ...this.indexTextureList,
      this.domainIndexTexture,
    ];
    for (const b of buffers) if (b) gl.deleteBuffer(b), state.forgetBuffer(b);
    for (const t of textures) if (t) gl.deleteTexture(t), state.forgetTexture(t);
    for (const v of [this.emptyVao, this.domainVao, this.drawVao]) {
      if (!v) continue;
      // Unbind first so the cache does not skip binding a new vertex array of the same handle.
      state.bindVertexArray(null);
      gl.deleteVertexArray(v);
    }
    for (const p of this.all) p.dispose();
    this.restore();
    this.ctx.untrack(this);
  }
}

function missing(label: string, message: string): ShaderError {
  return new ShaderError('STAGE_MISSING', `${label}: ${message}`, { stage: 'link', file: label, line: 0, log: '' });
}

export { chunkCount };

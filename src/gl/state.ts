import { createStats, type GLStats } from './stats.js';

type GL = WebGL2RenderingContext;

export type Capability = 'depthTest' | 'blend' | 'cullFace' | 'scissorTest' | 'stencilTest' | 'polygonOffsetFill';

const CAP_ENUM: Record<Capability, number> = {
  depthTest: 0x0b71,
  blend: 0x0be2,
  cullFace: 0x0b44,
  scissorTest: 0x0c11,
  stencilTest: 0x0b90,
  polygonOffsetFill: 0x8037,
};

type Rect = [number, number, number, number];

/**
 * Every bind and state change goes through here. It compares with what GL already has
 * and calls GL only on a change, counting each real call (the sokol_gfx approach).
 * Mirrors GL's defaults; `reset()` after context loss or foreign GL use.
 */
export class StateCache {
  readonly stats: GLStats = createStats();
  private program: WebGLProgram | null = null;
  private vertexArray: WebGLVertexArrayObject | null = null;
  private buffers = new Map<number, WebGLBuffer | null>();
  private baseBuffers = new Map<string, WebGLBuffer | null>();
  private activeUnit = 0;
  private textures = new Map<string, WebGLTexture | null>();
  private framebuffers = new Map<number, WebGLFramebuffer | null>();
  private renderbuffer: WebGLRenderbuffer | null = null;
  private caps = new Map<Capability, boolean>();
  private values = new Map<string, readonly (number | boolean)[]>();

  constructor(readonly gl: GL) {}

  /** Forget everything: GL's state is back to its defaults (a new or restored context). */
  reset(): void {
    this.program = null;
    this.vertexArray = null;
    this.buffers.clear();
    this.baseBuffers.clear();
    this.activeUnit = 0;
    this.textures.clear();
    this.framebuffers.clear();
    this.renderbuffer = null;
    this.caps.clear();
    this.values.clear();
  }

  private real(kind: keyof GLStats): void {
    this.stats[kind]++;
    this.stats.glCalls++;
  }

  /** Counts a GL call that the cache does not own (uploads, clears, reads). */
  count(kind: 'bufferUploads' | 'uniformUploads' | 'glCalls' = 'glCalls'): void {
    if (kind === 'glCalls') this.stats.glCalls++;
    else this.real(kind);
  }

  skip(): void {
    this.stats.skipped++;
  }

  useProgram(p: WebGLProgram | null): void {
    if (this.program === p) return this.skip();
    this.program = p;
    this.gl.useProgram(p);
    this.real('programBinds');
  }

  bindVertexArray(vao: WebGLVertexArrayObject | null): void {
    if (this.vertexArray === vao) return this.skip();
    this.vertexArray = vao;
    this.gl.bindVertexArray(vao);
    this.real('vertexArrayBinds');
  }

  /** ELEMENT_ARRAY_BUFFER belongs to the bound vertex array, so it is not cached here. */
  bindBuffer(target: number, buffer: WebGLBuffer | null): void {
    const elementArray = target === this.gl.ELEMENT_ARRAY_BUFFER;
    if (!elementArray && this.buffers.get(target) === buffer && this.buffers.has(target)) return this.skip();
    if (!elementArray) this.buffers.set(target, buffer);
    this.gl.bindBuffer(target, buffer);
    this.real('bufferBinds');
  }

  bindBufferBase(target: number, index: number, buffer: WebGLBuffer | null): void {
    const key = `${target}:${index}`;
    if (this.baseBuffers.has(key) && this.baseBuffers.get(key) === buffer) return this.skip();
    this.baseBuffers.set(key, buffer);
    // bindBufferBase also binds the generic target.
    this.buffers.set(target, buffer);
    this.gl.bindBufferBase(target, index, buffer);
    this.real('bufferBinds');
  }

  /** A buffer is gone: drop it so a new GL object reusing the handle is not skipped. */
  forgetBuffer(buffer: WebGLBuffer): void {
    for (const [k, b] of this.buffers) if (b === buffer) this.buffers.delete(k);
    for (const [k, b] of this.baseBuffers) if (b === buffer) this.baseBuffers.delete(k);
  }

  forgetTexture(texture: WebGLTexture): void {
    for (const [k, t] of this.textures) if (t === texture) this.textures.delete(k);
  }

  activeTexture(unit: number): void {
    if (this.activeUnit === unit) return;
    this.activeUnit = unit;
    this.gl.activeTexture(this.gl.TEXTURE0 + unit);
    this.real('stateChanges');
  }

  bindTexture(unit: number, target: number, texture: WebGLTexture | null): void {
    const key = `${unit}:${target}`;
    if (this.textures.get(key) === texture && this.textures.has(key)) return this.skip();
    this.activeTexture(unit);
    this.textures.set(key, texture);
    this.gl.bindTexture(target, texture);
    this.real('textureBinds');
  }

  /**
   * Binds a texture to work on it (upload, parameters): its unit is made active too. A bind
   * the cache skips makes no activeTexture call, and uploads go to whichever unit is active.
   */
  bindTextureForUpload(unit: number, target: number, texture: WebGLTexture | null): void {
    this.bindTexture(unit, target, texture);
    this.activeTexture(unit);
  }

  bindFramebuffer(target: number, fb: WebGLFramebuffer | null): void {
    const gl = this.gl;
    const draw = target === gl.FRAMEBUFFER || target === gl.DRAW_FRAMEBUFFER;
    const read = target === gl.FRAMEBUFFER || target === gl.READ_FRAMEBUFFER;
    const same =
      (!draw || (this.framebuffers.has(gl.DRAW_FRAMEBUFFER) && this.framebuffers.get(gl.DRAW_FRAMEBUFFER) === fb)) &&
      (!read || (this.framebuffers.has(gl.READ_FRAMEBUFFER) && this.framebuffers.get(gl.READ_FRAMEBUFFER) === fb));
    if (same) return this.skip();
    if (draw) this.framebuffers.set(gl.DRAW_FRAMEBUFFER, fb);
    if (read) this.framebuffers.set(gl.READ_FRAMEBUFFER, fb);
    gl.bindFramebuffer(target, fb);
    this.real('framebufferBinds');
  }

  forgetFramebuffer(fb: WebGLFramebuffer): void {
    for (const [k, f] of this.framebuffers) if (f === fb) this.framebuffers.delete(k);
  }

  bindRenderbuffer(rb: WebGLRenderbuffer | null): void {
    if (this.renderbuffer === rb) return this.skip();
    this.renderbuffer = rb;
    this.gl.bindRenderbuffer(this.gl.RENDERBUFFER, rb);
    this.real('stateChanges');
  }

  enable(cap: Capability, on: boolean): void {
    const known = this.caps.get(cap);
    // GL's defaults: everything off except none of ours; treat unknown as "must set".
    if (known === on) return this.skip();
    this.caps.set(cap, on);
    if (on) this.gl.enable(CAP_ENUM[cap]);
    else this.gl.disable(CAP_ENUM[cap]);
    this.real('stateChanges');
  }

  /** Sets one piece of state through `apply` unless its value is unchanged. */
  private set(key: string, value: readonly (number | boolean)[], apply: () => void): void {
    const old = this.values.get(key);
    if (old && old.length === value.length && old.every((v, i) => v === value[i])) return this.skip();
    this.values.set(key, value.slice());
    apply();
    this.real('stateChanges');
  }

  viewport(x: number, y: number, w: number, h: number): void {
    this.set('viewport', [x, y, w, h], () => this.gl.viewport(x, y, w, h));
  }
  scissor(x: number, y: number, w: number, h: number): void {
    this.set('scissor', [x, y, w, h], () => this.gl.scissor(x, y, w, h));
  }
  clearColor(r: number, g: number, b: number, a: number): void {
    this.set('clearColor', [r, g, b, a], () => this.gl.clearColor(r, g, b, a));
  }
  clearDepth(d: number): void {
    this.set('clearDepth', [d], () => this.gl.clearDepth(d));
  }
  clearStencil(s: number): void {
    this.set('clearStencil', [s], () => this.gl.clearStencil(s));
  }
  depthFunc(f: number): void {
    this.set('depthFunc', [f], () => this.gl.depthFunc(f));
  }
  depthMask(on: boolean): void {
    this.set('depthMask', [on], () => this.gl.depthMask(on));
  }
  colorMask(r: boolean, g: boolean, b: boolean, a: boolean): void {
    this.set('colorMask', [r, g, b, a], () => this.gl.colorMask(r, g, b, a));
  }
  blendFunc(srcRGB: number, dstRGB: number, srcA: number, dstA: number): void {
    this.set('blendFunc', [srcRGB, dstRGB, srcA, dstA], () => this.gl.blendFuncSeparate(srcRGB, dstRGB, srcA, dstA));
  }
  blendEquation(mode: number): void {
    this.set('blendEquation', [mode], () => this.gl.blendEquation(mode));
  }
  cullFace(mode: number): void {
    this.set('cullFace', [mode], () => this.gl.cullFace(mode));
  }
  frontFace(mode: number): void {
    this.set('frontFace', [mode], () => this.gl.frontFace(mode));
  }
  polygonOffset(factor: number, units: number): void {
    this.set('polygonOffset', [factor, units], () => this.gl.polygonOffset(factor, units));
  }
  stencilFunc(func: number, ref: number, mask: number): void {
    this.set('stencilFunc', [func, ref, mask], () => this.gl.stencilFunc(func, ref, mask));
  }
  stencilOp(fail: number, zfail: number, zpass: number): void {
    this.set('stencilOp', [fail, zfail, zpass], () => this.gl.stencilOp(fail, zfail, zpass));
  }
  stencilMask(mask: number): void {
    this.set('stencilMask', [mask], () => this.gl.stencilMask(mask));
  }
  pixelStore(pname: number, value: number | boolean): void {
    this.set(`pixelStore:${pname}`, [value], () => this.gl.pixelStorei(pname, value as number));
  }

  clear(mask: number): void {
    this.gl.clear(mask);
    this.stats.glCalls++;
  }

  drawElements(mode: number, count: number, type: number, offsetBytes: number): void {
    this.gl.drawElements(mode, count, type, offsetBytes);
    this.countDraw(mode, count);
  }

  drawElementsInstanced(mode: number, count: number, type: number, offsetBytes: number, instances: number): void {
    this.gl.drawElementsInstanced(mode, count, type, offsetBytes, instances);
    this.countDraw(mode, count * instances);
  }

  drawArrays(mode: number, first: number, count: number): void {
    this.gl.drawArrays(mode, first, count);
    this.countDraw(mode, count);
  }

  private countDraw(mode: number, count: number): void {
    this.real('drawCalls');
    if (mode === this.gl.TRIANGLES) this.stats.triangles += Math.floor(count / 3);
  }
}

import { describe, expect, test } from 'vitest';
import { Buffer, Framebuffer, GLContext, Program, VertexArray } from 'valo';
import { FLAT_FILES, FLAT_LAYOUT, flatQuad, makeCanvas, pixel, quad } from './helpers';

function setup(size = 32) {
  const ctx = new GLContext(makeCanvas(size, size));
  const program = Program.createSync(ctx, FLAT_FILES);
  const fb = new Framebuffer(ctx, { width: size, height: size });
  fb.bind();
  program.use();
  program.setUniform('uTint', [1, 1, 1, 1]);
  program.setUniform('uOffset', [0, 0]);
  const clear = () => {
    ctx.state.clearColor(0, 0, 0, 1);
    ctx.state.clearDepth(1);
    ctx.state.clearStencil(0);
    ctx.state.clear(ctx.gl.COLOR_BUFFER_BIT | ctx.gl.DEPTH_BUFFER_BIT | ctx.gl.STENCIL_BUFFER_BIT);
  };
  const draw = (q: ReturnType<typeof flatQuad>) => {
    q.vao.bind();
    ctx.state.drawElements(ctx.gl.TRIANGLES, q.count, q.index.indexType, 0);
  };
  return { ctx, gl: ctx.gl, program, fb, clear, draw };
}

describe('indexed draws', () => {
  test('uint16 and uint32 indices both draw', () => {
    const { ctx, gl, program, fb, clear, draw } = setup();
    clear();
    const left = flatQuad(ctx, program, quad(-1, -1, 0, 1, 0, [1, 0, 0, 1]), new Uint16Array([0, 1, 2, 0, 2, 3]));
    const right = flatQuad(ctx, program, quad(0, -1, 1, 1, 0, [0, 0, 1, 1]), new Uint32Array([0, 1, 2, 0, 2, 3]));
    expect(left.index.indexType).toBe(gl.UNSIGNED_SHORT);
    expect(right.index.indexType).toBe(gl.UNSIGNED_INT);
    draw(left);
    draw(right);
    const img = fb.readPixels();
    expect(pixel(img, 32, 8, 16)).toEqual([255, 0, 0, 255]);
    expect(pixel(img, 32, 24, 16)).toEqual([0, 0, 255, 255]);
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });

  test('uint32 indices address vertices past 65535', () => {
    const { ctx, gl, program, fb, clear } = setup();
    clear();
    // 70,000 vertices; only the last four form the quad.
    const count = 70000;
    const data = new Float32Array(count * 7);
    data.set(quad(-1, -1, 1, 1, 0, [0, 1, 0, 1]), (count - 4) * 7);
    const vertices = new Buffer(ctx, { kind: 'vertex', data });
    const base = count - 4;
    const indices = new Buffer(ctx, {
      kind: 'index',
      data: new Uint32Array([base, base + 1, base + 2, base, base + 2, base + 3]),
    });
    const vao = new VertexArray(ctx, { layout: FLAT_LAYOUT, vertices, indices, locations: program });
    vao.bind();
    ctx.state.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_INT, 0);
    expect(pixel(fb.readPixels(), 32, 16, 16)).toEqual([0, 255, 0, 255]);
  });

  test('a dynamic buffer can be rewritten, and layout attributes the program lacks are skipped', () => {
    const { ctx, gl, program, fb, clear } = setup();
    const vertices = new Buffer(ctx, { kind: 'vertex', data: quad(-1, -1, 1, 1, 0, [1, 0, 0, 1]), usage: 'dynamic' });
    const indices = new Buffer(ctx, { kind: 'index', data: new Uint16Array([0, 1, 2, 0, 2, 3]) });
    const layout = {
      ...FLAT_LAYOUT,
      attributes: [...FLAT_LAYOUT.attributes, { name: 'aUnused', size: 2 as const, type: 'float' as const, offset: 0 }],
    };
    const vao = new VertexArray(ctx, { layout, vertices, indices, locations: program });
    expect(vao.bound.map((b) => b.name).sort()).toEqual(['aColor', 'aPosition']);
    clear();
    vao.bind();
    ctx.state.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0);
    expect(pixel(fb.readPixels(), 32, 16, 16)).toEqual([255, 0, 0, 255]);
    vertices.update(quad(-1, -1, 1, 1, 0, [1, 1, 0, 1]));
    clear();
    ctx.state.drawElements(gl.TRIANGLES, 6, gl.UNSIGNED_SHORT, 0);
    expect(pixel(fb.readPixels(), 32, 16, 16)).toEqual([255, 255, 0, 255]);
  });
});

describe('framebuffer, depth, stencil and scissor', () => {
  test('readPixels returns the known scene, top row first', () => {
    const { ctx, program, fb, clear, draw } = setup();
    clear();
    draw(flatQuad(ctx, program, quad(-1, 0, 1, 1, 0, [1, 1, 1, 1]))); // top half white
    const img = fb.readPixels();
    expect(img.length).toBe(32 * 32 * 4);
    expect(pixel(img, 32, 5, 2)).toEqual([255, 255, 255, 255]);
    expect(pixel(img, 32, 5, 29)).toEqual([0, 0, 0, 255]);
    const bottomUp = fb.readPixels(0, 0, 32, 32, false);
    expect(pixel(bottomUp, 32, 5, 2)).toEqual([0, 0, 0, 255]);
  });

  test('depth test keeps the nearer surface whatever the draw order', () => {
    const { ctx, gl, program, fb, clear, draw } = setup();
    clear();
    ctx.state.enable('depthTest', true);
    ctx.state.depthFunc(gl.LESS);
    draw(flatQuad(ctx, program, quad(-1, -1, 1, 1, -0.5, [0, 1, 0, 1]))); // near, drawn first
    draw(flatQuad(ctx, program, quad(-1, -1, 1, 1, 0.5, [1, 0, 0, 1]))); // far
    expect(pixel(fb.readPixels(), 32, 16, 16)).toEqual([0, 255, 0, 255]);
    ctx.state.enable('depthTest', false);
    draw(flatQuad(ctx, program, quad(-1, -1, 1, 1, 0.5, [1, 0, 0, 1])));
    expect(pixel(fb.readPixels(), 32, 16, 16)).toEqual([255, 0, 0, 255]);
  });

  test('stencil masks a later draw to the marked region', () => {
    const { ctx, gl, program, fb, clear, draw } = setup();
    clear();
    const s = ctx.state;
    s.enable('stencilTest', true);
    s.stencilMask(0xff);
    s.stencilFunc(gl.ALWAYS, 1, 0xff);
    s.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE);
    s.colorMask(false, false, false, false);
    draw(flatQuad(ctx, program, quad(-1, -1, 0, 0, 0, [1, 1, 1, 1]))); // bottom-left quarter marks 1
    s.colorMask(true, true, true, true);
    s.stencilFunc(gl.EQUAL, 1, 0xff);
    s.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP);
    draw(flatQuad(ctx, program, quad(-1, -1, 1, 1, 0, [0, 0, 1, 1]))); // full screen, blue
    s.enable('stencilTest', false);
    const img = fb.readPixels();
    expect(pixel(img, 32, 4, 28)).toEqual([0, 0, 255, 255]); // bottom-left
    expect(pixel(img, 32, 28, 4)).toEqual([0, 0, 0, 255]); // top-right untouched
    expect(pixel(img, 32, 28, 28)).toEqual([0, 0, 0, 255]);
  });

  test('scissor limits clears and draws to its rectangle', () => {
    const { ctx, gl, program, fb, clear, draw } = setup();
    clear();
    const s = ctx.state;
    s.enable('scissorTest', true);
    s.scissor(0, 0, 8, 8); // GL coordinates: bottom-left corner
    s.clearColor(1, 0, 1, 1);
    s.clear(gl.COLOR_BUFFER_BIT);
    s.scissor(24, 24, 8, 8);
    draw(flatQuad(ctx, program, quad(-1, -1, 1, 1, 0, [0, 1, 1, 1])));
    s.enable('scissorTest', false);
    const img = fb.readPixels();
    expect(pixel(img, 32, 2, 29)).toEqual([255, 0, 255, 255]);
    expect(pixel(img, 32, 29, 2)).toEqual([0, 255, 255, 255]);
    expect(pixel(img, 32, 16, 16)).toEqual([0, 0, 0, 255]);
  });

  test('the state cache skips redundant changes and counts real ones', () => {
    const { ctx, gl } = setup();
    const s = ctx.state;
    const before = { ...s.stats };
    s.enable('blend', true);
    s.enable('blend', true);
    s.depthFunc(gl.GREATER);
    s.depthFunc(gl.GREATER);
    expect(s.stats.stateChanges - before.stateChanges).toBe(2);
    expect(s.stats.skipped - before.skipped).toBeGreaterThanOrEqual(2);
    expect(gl.getParameter(gl.DEPTH_FUNC)).toBe(gl.GREATER);
  });
});

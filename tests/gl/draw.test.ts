import { describe, expect, test } from 'vitest';
import { Buffer, Framebuffer, GLContext, Program, VertexArray } from 'valo';
import { FLAT_FILES, FLAT_LAYOUT, flatQuad, makeSurface, pixel, quad } from './helpers';

function setup(size = 32) {
  const ctx = new GLContext(makeSurface(size, size));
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

describe('uniform blocks', () => {
  test('a std140 block of every kind of member reads the same bytes, as a block or flattened (headless-gl)', () => {
    const ctx = new GLContext(makeSurface(8, 1));
    const frag = `layout(std140) uniform Mixed {
  float a; vec2 b; vec3 c; float d;
  mat3 m; float arr[3]; ivec4 i; vec4 last;
};
in vec4 vColor;
out vec4 o;
void main() {
  int x = int(gl_FragCoord.x);
  if (x == 0) o = vec4(a, b, 1.0);
  else if (x == 1) o = vec4(c, d);
  else if (x == 2) o = vec4(m[0], 1.0);
  else if (x == 3) o = vec4(m[1], 1.0);
  else if (x == 4) o = vec4(m[2], 1.0);
  else if (x == 5) o = vec4(arr[0], arr[1], arr[2], 1.0);
  else if (x == 6) o = vec4(i) / 255.0;
  else o = last + 0.0 * vColor;
}`;
    const program = Program.createSync(ctx, [FLAT_FILES[0]!, { name: 'mixed.frag', source: frag }], {
      blockBindings: { Mixed: 2 },
    });
    expect(program.uniformBlocks.get('Mixed')!.size).toBe(160);
    // std140: a 0, b 8, c 16, d 28, m 32 (columns 16 apart), arr 80 (16 apart), i 128, last 144.
    const f = new Float32Array(40);
    const v = (at: number, ...x: number[]) =>
      f.set(
        x.map((n) => n / 255),
        at,
      );
    v(0, 10);
    v(2, 20, 30);
    v(4, 40, 50, 60);
    v(7, 70);
    v(8, 80, 90, 100);
    v(12, 110, 120, 130);
    v(16, 140, 150, 160);
    v(20, 170);
    v(24, 180);
    v(28, 190);
    new Int32Array(f.buffer).set([200, 210, 220, 230], 32);
    v(36, 240, 250, 5, 15);
    const block = new Buffer(ctx, { kind: 'uniform', data: f, usage: 'dynamic' });
    block.bindBase(2);
    const fb = new Framebuffer(ctx, { width: 8, height: 1 });
    fb.bind();
    program.use();
    program.setUniform('uOffset', [0, 0]);
    const q = flatQuad(ctx, program, quad(-1, -1, 1, 1, 0, [1, 1, 1, 1]));
    const draw = () => program.draw({ vertexArray: q.vao, indexType: q.index.indexType, start: 0, count: q.count });
    draw();
    const row = (img: Uint8Array) => Array.from({ length: 8 }, (_, x) => pixel(img, 8, x, 0));
    expect(row(fb.readPixels())).toEqual([
      [10, 20, 30, 255],
      [40, 50, 60, 70],
      [80, 90, 100, 255],
      [110, 120, 130, 255],
      [140, 150, 160, 255],
      [170, 180, 190, 255],
      [200, 210, 220, 230],
      [240, 250, 5, 15],
    ]);
    // A change to the buffer reaches the next draw.
    block.update(new Float32Array([1, 0, 0, 0]), 144);
    draw();
    expect(pixel(fb.readPixels(), 8, 7, 0)).toEqual([255, 0, 0, 0]);
    expect(ctx.gl.getError()).toBe(ctx.gl.NO_ERROR);
  });
});

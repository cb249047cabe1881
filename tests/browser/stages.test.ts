// Tessellation and geometry stages on WebGL2, by emulation (src/stages/): programs link
// the same .tesc/.tese/.geom files as the desktop core, say how they run, draw, and report
// what the emulation cannot do as a ShaderError at the user's line.
import { describe, expect, test } from 'vitest';
import { GLContext, Program, ShaderError, type GPUProgram, type ShaderFile } from 'valo';
import { StagePipeline, createProgram, linkProgram, tessellate } from 'valo/stages';
import { FLAT_FILES, flatQuad, makeCanvas, pixel, quad } from '../gl/helpers';

const ctx = () => new GLContext(makeCanvas(64, 64));

const SHRINK_GEOM = `layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 vColor[];
out vec4 gColor;
void main() {
  vec4 c = (gl_in[0].gl_Position + gl_in[1].gl_Position + gl_in[2].gl_Position) / 3.0;
  for (int i = 0; i < 3; i++) {
    gl_Position = mix(c, gl_in[i].gl_Position, 0.5);
    gColor = vColor[i].bgra;
    EmitVertex();
  }
  EndPrimitive();
}
`;
const G_FRAG: ShaderFile = { name: 'g.frag', source: 'in vec4 gColor;\nout vec4 o;\nvoid main() { o = gColor; }\n' };
const vert = FLAT_FILES.find((f) => f.name.endsWith('.vert'))!;

/** The stages that run by emulation on WebGL2. */
function emulated(p: GPUProgram): StagePipeline {
  expect(p).toBeInstanceOf(StagePipeline);
  return p as StagePipeline;
}

function draw(
  c: GLContext,
  p: GPUProgram,
  corners: Float32Array,
  indices = new Uint16Array([0, 1, 2, 0, 2, 3]),
): Uint8Array {
  const gl = c.gl;
  const { vao, count } = flatQuad(c, emulated(p).programs[0]!, corners, indices);
  gl.viewport(0, 0, 64, 64);
  gl.clearColor(0, 0, 0, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  p.setUniform('uOffset', [0, 0]);
  p.draw({ vertexArray: vao, vertexCount: corners.length / 7, indices, start: 0, count });
  const px = new Uint8Array(64 * 64 * 4);
  gl.readPixels(0, 0, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE, px);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  return px;
}

function caught(f: () => unknown): ShaderError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(ShaderError);
    return e as ShaderError;
  }
  throw new Error('expected a ShaderError');
}

describe('stage emulation on WebGL2', () => {
  test('the factory picks the emulation only for stages the context lacks; a plain Program refuses them by name', () => {
    const c = ctx();
    const files = [vert, { name: 'shrink.geom', source: SHRINK_GEOM }, G_FRAG];
    expect(createProgram(c, files)).toBeInstanceOf(StagePipeline);
    expect(createProgram(c, FLAT_FILES)).toBeInstanceOf(Program);
    const e = caught(() => new Program(c, files));
    expect(e.code).toBe('STAGE_UNSUPPORTED');
    expect(e.message).toMatch(
      /^shrink\.geom: a Program links vertex and fragment shaders only; make programs with other stages with createProgram/,
    );
  });

  test('a geometry shader runs through transform feedback: each triangle shrinks about its centre, in its own colour', () => {
    const c = ctx();
    const p = linkProgram(c, [vert, { name: 'shrink.geom', source: SHRINK_GEOM }, G_FRAG]);
    expect(p.info.emulated).toBe(true);
    expect(p.info.stages).toEqual(['vertex', 'geometry', 'fragment']);
    expect(p.info.emulation).toMatch(/geometry: shrink\.geom through transform feedback \(3 slots a primitive\)/);
    // One red quad over the whole view, drawn as two triangles.
    const px = draw(c, p, quad(-1, -1, 1, 1, 0, [1, 0, 0, 1]));
    // readPixels counts rows from the bottom. The corners fall outside both shrunk triangles;
    // the centre of each triangle is covered, blue (red read as .bgra).
    expect(pixel(px, 64, 1, 1)).toEqual([0, 0, 0, 255]);
    expect(pixel(px, 64, 62, 62)).toEqual([0, 0, 0, 255]);
    expect(pixel(px, 64, 42, 21)).toEqual([0, 0, 255, 255]);
    expect(pixel(px, 64, 21, 42)).toEqual([0, 0, 255, 255]);
    expect(emulated(p).lastDraw.drawn).toBe(2);
  });

  test('tessellation: the control shader sets the levels, the CPU generator makes the primitives, the evaluation shader places them', () => {
    const c = ctx();
    const tesc = `layout(vertices = 3) out;
in vec4 vColor[];
out vec4 tColor[];
void main() {
  tColor[gl_InvocationID] = vColor[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  // Invocation 1 writes the levels, after everyone's outputs are there.
  barrier();
  if (gl_InvocationID == 1) {
    gl_TessLevelOuter[0] = 3.0; gl_TessLevelOuter[1] = 3.0; gl_TessLevelOuter[2] = 3.0;
    gl_TessLevelInner[0] = tColor[0].r > 0.5 ? 4.0 : 1.0;
  }
}
`;
    const tese = `layout(triangles, equal_spacing, ccw) in;
in vec4 tColor[];
out vec4 gColor;
void main() {
  gColor = tColor[0] * gl_TessCoord.x + tColor[1] * gl_TessCoord.y + tColor[2] * gl_TessCoord.z;
  gl_Position = gl_in[0].gl_Position * gl_TessCoord.x + gl_in[1].gl_Position * gl_TessCoord.y + gl_in[2].gl_Position * gl_TessCoord.z;
}
`;
    const p = linkProgram(c, [vert, { name: 't.tesc', source: tesc }, { name: 't.tese', source: tese }, G_FRAG]);
    expect(p.info.emulation).toMatch(/tess-control: t\.tesc once per patch/);
    expect(p.info.emulation).toMatch(/primitive generator: on the CPU \(triangles, equal_spacing, ccw\)/);
    const px = draw(c, p, quad(-1, -1, 1, 1, 0, [1, 0.5, 0, 1]));
    const perPatch = tessellate('triangles', 'equal_spacing', { outer: [3, 3, 3], inner: [4] }).primitives;
    expect(emulated(p).lastDraw).toEqual({
      patches: 2,
      domainPoints: (2 * tessellate('triangles', 'equal_spacing', { outer: [3, 3, 3], inner: [4] }).coords.length) / 3,
      generated: 2 * perPatch,
      drawn: 2 * perPatch,
    });
    // The surface is the quad again, in its colour.
    expect(pixel(px, 64, 10, 50)).toEqual([255, 128, 0, 255]);
    expect(pixel(px, 64, 50, 10)).toEqual([255, 128, 0, 255]);
  });

  test('a geometry shader with an unsupported construct gets a ShaderError at its line, naming the construct', () => {
    const geom = `layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 vColor[];
out vec4 gColor;
void main() {
  gColor = vColor[0];
  EmitStreamVertex(0);
}
`;
    const e = caught(() => linkProgram(ctx(), [vert, { name: 'streams.geom', source: geom }, G_FRAG]));
    expect(e.code).toBe('STAGE_UNSUPPORTED');
    expect(e.stage).toBe('geometry');
    expect(e.file).toBe('streams.geom');
    expect(e.line).toBe(7);
    expect(e.sourceLine).toBe('  EmitStreamVertex(0);');
    expect(e.message).toMatch(
      /^streams\.geom:7: EmitStreamVertex is outside what valo's WebGL2 geometry stage emulation supports/,
    );
    // Interface blocks, adjacency and instancing are outside the subset too, each at its line.
    const block = caught(() =>
      linkProgram(ctx(), [
        vert,
        {
          name: 'block.geom',
          source:
            'layout(triangles) in;\nlayout(points, max_vertices = 1) out;\n\nin VertexData { vec4 color; } inputs[];\nvoid main() {}\n',
        },
        G_FRAG,
      ]),
    );
    expect([block.code, block.line]).toEqual(['STAGE_UNSUPPORTED', 4]);
    expect(block.message).toMatch(/interface block "VertexData"/);
    const adjacency = caught(() =>
      linkProgram(ctx(), [
        vert,
        {
          name: 'adj.geom',
          source: '\nlayout(triangles_adjacency) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {}\n',
        },
        G_FRAG,
      ]),
    );
    expect([adjacency.code, adjacency.line]).toEqual(['STAGE_UNSUPPORTED', 2]);
    const viewport = caught(() =>
      linkProgram(ctx(), [
        vert,
        {
          name: 'vp.geom',
          source:
            'layout(points) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {\n  gl_ViewportIndex = 1;\n}\n',
        },
        G_FRAG,
      ]),
    );
    expect([viewport.code, viewport.line, viewport.file]).toEqual(['STAGE_UNSUPPORTED', 4, 'vp.geom']);
  });

  test("the driver's errors in a rewritten stage point at the user's file and line, past includes and defines", () => {
    const geom = `#include "inc.glsl"
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 vColor[];
out vec4 gColor;
#if FLAG
void main() {
  float wrong = vColor[0];
  EmitVertex();
}
#endif
`;
    const e = caught(() =>
      linkProgram(ctx(), [vert, { name: 'typo.geom', source: geom }, G_FRAG], {
        defines: { FLAG: 1 },
        includes: { 'inc.glsl': '// two\n// lines\nfloat helper() { return 1.0; }\n' },
      }),
    );
    expect(e.code).toBe('SHADER_COMPILE');
    expect(e.file).toBe('typo.geom');
    expect(e.line).toBe(8);
    expect(e.sourceLine).toBe('  float wrong = vColor[0];');
    // And a syntax error, found by the parser before any driver sees it.
    // A local of an unknown type in a control shader with barrier(): it lives on per
    // invocation as a global, and its error still points at the user's line.
    const tesc = `layout(vertices = 3) out;
in vec4 vColor[];
out vec4 tColor[];
void main() {
  foo bar;
  tColor[gl_InvocationID] = vColor[gl_InvocationID];
  barrier();
  gl_TessLevelOuter[0] = 1.0;
}
`;
    const tese = {
      name: 'x.tese',
      source:
        'layout(triangles) in;\nin vec4 tColor[];\nout vec4 gColor;\nvoid main() { gColor = tColor[0]; gl_Position = vec4(gl_TessCoord, 1.0); }\n',
    };
    const local = caught(() => linkProgram(ctx(), [vert, { name: 'local.tesc', source: tesc }, tese, G_FRAG]));
    expect([local.code, local.file, local.line, local.sourceLine]).toEqual([
      'SHADER_COMPILE',
      'local.tesc',
      5,
      '  foo bar;',
    ]);
    const syntax = caught(() =>
      linkProgram(ctx(), [
        vert,
        {
          name: 'syntax.geom',
          source: 'layout(points) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {\n  float x = ;\n}\n',
        },
        G_FRAG,
      ]),
    );
    expect([syntax.code, syntax.file, syntax.line]).toEqual(['SHADER_COMPILE', 'syntax.geom', 4]);
  });

  test('stage sets GL would refuse are refused: a control shader alone, or a geometry input the draw does not give', () => {
    const tesc = {
      name: 'alone.tesc',
      source: 'layout(vertices = 3) out;\nvoid main() { gl_TessLevelOuter[0] = 2.0; }\n',
    };
    expect(caught(() => linkProgram(ctx(), [...FLAT_FILES, tesc])).code).toBe('STAGE_MISSING');
    const tese = {
      name: 'alone.tese',
      source: 'layout(triangles) in;\nvoid main() { gl_Position = vec4(gl_TessCoord, 1.0); }\n',
    };
    expect(caught(() => linkProgram(ctx(), [...FLAT_FILES, tese])).code).toBe('STAGE_UNSUPPORTED');
    const lines = {
      name: 'lines.geom',
      source: 'layout(lines) in;\nlayout(points, max_vertices = 1) out;\nvoid main() { EmitVertex(); }\n',
    };
    const e = caught(() => linkProgram(ctx(), [vert, lines, G_FRAG]));
    expect(e.code).toBe('SHADER_LINK');
    expect(e.message).toMatch(/takes lines but the draw gives triangles/);
    const mismatch = {
      name: 'm.geom',
      source:
        'layout(triangles) in;\nlayout(points, max_vertices = 1) out;\nin vec3 vColor[];\nvoid main() { EmitVertex(); }\n',
    };
    expect(caught(() => linkProgram(ctx(), [vert, mismatch, G_FRAG])).message).toMatch(
      /vColor is vec3 but flat\.vert writes it as vec4/,
    );
  });

  test("user names that match the emulation's own (p, v, k, c, i) and shadowed locals compile and draw", () => {
    const c = ctx();
    const vertP = {
      name: 'p.vert',
      source:
        'in vec3 aPosition;\nin vec4 aColor;\nuniform vec2 uOffset;\nout vec4 p;\nout vec4 v;\nvoid main() { p = aColor; v = aColor; gl_Position = vec4(aPosition.xy + uOffset, aPosition.z, 1.0); }\n',
    };
    const geom = `layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 p[];
in vec4 v[];
out vec4 gColor;
void main() {
  for (int k = 0; k < 3; k++) { gColor = p[k] * 0.5 + v[k] * 0.5; gl_Position = gl_in[k].gl_Position; EmitVertex(); }
}
`;
    const px = draw(
      c,
      linkProgram(c, [vertP, { name: 'n.geom', source: geom }, G_FRAG]),
      quad(-1, -1, 1, 1, 0, [0, 1, 0, 1]),
    );
    expect(pixel(px, 64, 10, 50), 'geometry').toEqual([0, 255, 0, 255]);
    const tesc = `layout(vertices = 3) out;
in vec4 p[];
out vec4 c[];
void main() {
  float i = 1.0;
  { float i = 0.25; c[gl_InvocationID] = p[gl_InvocationID] * i * 4.0; }
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  barrier();
  gl_TessLevelOuter[0] = i; gl_TessLevelOuter[1] = i; gl_TessLevelOuter[2] = i; gl_TessLevelInner[0] = i;
}
`;
    const tese =
      'layout(triangles) in;\nin vec4 c[];\nout vec4 gColor;\nvoid main() { gColor = c[0]; gl_Position = gl_in[0].gl_Position * gl_TessCoord.x + gl_in[1].gl_Position * gl_TessCoord.y + gl_in[2].gl_Position * gl_TessCoord.z; }\n';
    const t = linkProgram(c, [vertP, { name: 'c.tesc', source: tesc }, { name: 'c.tese', source: tese }, G_FRAG]);
    const px2 = draw(c, t, quad(-1, -1, 1, 1, 0, [0, 1, 0, 1]));
    expect(pixel(px2, 64, 10, 50), 'tessellation').toEqual([0, 255, 0, 255]);
    expect(emulated(t).lastDraw.generated).toBe(2);
    t.dispose();
  });
});

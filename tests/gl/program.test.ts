import { describe, expect, test } from 'vitest';
import { GLContext, Program, ShaderError, ValoError, type ShaderFile } from 'valo';
import { FLAT_FILES, HEADLESS, makeSurface } from './helpers';
import brokenFrag from './fixtures/broken.frag?raw';
import flatVert from './fixtures/flat.vert?raw';
import texturedVert from './fixtures/textured.vert?raw';
import texturedFrag from './fixtures/textured.frag?raw';

const ctx = () => new GLContext(makeSurface());

describe('program linker', () => {
  test.skipIf(HEADLESS)('captures the listed outputs with transform feedback, interleaved in order', () => {
    const c = ctx();
    const gl = c.gl;
    const p = Program.createSync(
      c,
      [
        {
          name: 'capture.vert',
          source:
            'out vec2 vIndex;\nout float vSquare;\nvoid main() {\n  float i = float(gl_VertexID);\n  vIndex = vec2(i, -i);\n  vSquare = i * i;\n  gl_Position = vec4(0.0);\n}\n',
        },
        { name: 'capture.frag', source: 'out vec4 o;\nvoid main() { o = vec4(1.0); }\n' },
      ],
      { transformFeedbackVaryings: ['vSquare', 'vIndex'] },
    );
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 4 * 3 * 3, gl.STATIC_READ);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    p.use();
    gl.enable(gl.RASTERIZER_DISCARD);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, 3);
    gl.endTransformFeedback();
    gl.disable(gl.RASTERIZER_DISCARD);
    const out = new Float32Array(9);
    gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, out);
    expect(Array.from(out)).toEqual([0, 0, -0, 1, 1, -1, 4, 2, -2]);
  });

  test.skipIf(!HEADLESS)(
    'where transform feedback is missing (headless-gl), stages that need it are a ShaderError saying so',
    async () => {
      const c = ctx();
      expect(c.caps.transformFeedback).toBe(false);
      const { linkProgram } = await import('valo/stages');
      const files = [
        { name: 'a.vert', source: 'in vec3 aPosition;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }\n' },
        {
          name: 'a.geom',
          source:
            'layout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\nvoid main() { for (int i = 0; i < 3; i++) { gl_Position = gl_in[i].gl_Position; EmitVertex(); } EndPrimitive(); }\n',
        },
        { name: 'a.frag', source: 'out vec4 o;\nvoid main() { o = vec4(1.0); }\n' },
      ];
      let err: unknown;
      try {
        linkProgram(c, files);
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(ShaderError);
      expect((err as ShaderError).code).toBe('FEATURE_UNSUPPORTED');
      expect((err as ShaderError).file).toBe('a.geom');
      expect((err as ShaderError).message).toMatch(/transform feedback.*chromium engine/);
    },
  );

  test('links files with the stage taken from each extension', () => {
    const p = Program.createSync(ctx(), FLAT_FILES);
    expect(p.info.stages).toEqual(['vertex', 'fragment']);
    expect(p.info.files).toEqual(['flat.vert', 'flat.frag']);
    expect(p.handle).not.toBeNull();
    // Order does not matter: the extension decides.
    const q = Program.createSync(ctx(), [...FLAT_FILES].reverse());
    expect(q.info.stages).toEqual(['fragment', 'vertex']);
  });

  test('a syntax error on line 6 of a .frag names the file, the stage and line 6', () => {
    const files: ShaderFile[] = [
      { name: 'flat.vert', source: flatVert },
      { name: 'broken.frag', source: brokenFrag },
    ];
    let err: unknown;
    try {
      Program.createSync(ctx(), files);
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(ShaderError);
    const e = err as ShaderError;
    expect(e.code).toBe('SHADER_COMPILE');
    expect(e.stage).toBe('fragment');
    expect(e.file).toBe('broken.frag');
    expect(e.line).toBe(6);
    expect(e.sourceLine).toBe('  fragColor = c * 2.0 +;');
    expect(e.log).toMatch(/ERROR/);
    expect(e.message).toContain('broken.frag:6');
    expect(e.message).toContain('6 |   fragColor = c * 2.0 +;');
  });

  test('errors inside an #include point into the included file', () => {
    const files: ShaderFile[] = [
      { name: 'flat.vert', source: flatVert },
      { name: 'main.frag', source: 'out vec4 fragColor;\n#include "lib.glsl"\nvoid main() { fragColor = f(); }\n' },
    ];
    const includes = { 'lib.glsl': 'vec4 f() {\n  return vec4(1.0) * undefinedThing;\n}\n' };
    const p = new Program(ctx(), files, { includes });
    p.compile();
    let e: ShaderError | undefined;
    try {
      p.check();
    } catch (x) {
      e = x as ShaderError;
    }
    expect(e).toBeInstanceOf(ShaderError);
    expect(e!.file).toBe('lib.glsl');
    expect(e!.line).toBe(2);
  });

  test('link errors are ShaderErrors too', () => {
    const files: ShaderFile[] = [
      { name: 'a.vert', source: 'out vec3 vThing;\nvoid main() { vThing = vec3(1.0); gl_Position = vec4(0.0); }' },
      { name: 'a.frag', source: 'in vec4 vThing;\nout vec4 o;\nvoid main() { o = vThing; }' },
    ];
    try {
      Program.createSync(ctx(), files);
      expect.unreachable();
    } catch (e) {
      expect(e).toBeInstanceOf(ShaderError);
      expect((e as ShaderError).code).toBe('SHADER_LINK');
      expect((e as ShaderError).stage).toBe('link');
      expect((e as ShaderError).message).toMatch(/vThing/);
    }
  });

  test('reflection lists attributes, uniforms, blocks and samplers with their own units', () => {
    const c = ctx();
    const p = Program.createSync(c, [
      { name: 'textured.vert', source: texturedVert },
      { name: 'textured.frag', source: texturedFrag },
    ]);
    expect([...p.attributes.keys()].sort()).toEqual(['aPosition', 'aUv']);
    expect([...p.uniforms.keys()].sort()).toEqual(['uMap', 'uSecond']);
    expect(p.samplers.get('uMap')!.unit).not.toBe(p.samplers.get('uSecond')!.unit);
    const gl = c.gl;
    expect(gl.getUniform(p.handle!, p.uniforms.get('uSecond')!.location)).toBe(p.samplers.get('uSecond')!.unit);

    const flat = Program.createSync(c, FLAT_FILES);
    expect([...flat.attributes.keys()].sort()).toEqual(['aColor', 'aPosition']);
    expect([...flat.uniforms.keys()].sort()).toEqual(['uOffset', 'uTint']);
    expect(flat.uniforms.get('uTint')!.type).toBe(gl.FLOAT_VEC4);

    const block = Program.createSync(
      c,
      [
        {
          name: 'b.vert',
          source:
            'layout(std140) uniform Camera { mat4 uViewProj; vec4 uEye; };\nin vec3 aPosition;\nvoid main() { gl_Position = uViewProj * vec4(aPosition, 1.0) + uEye; }',
        },
        { name: 'b.frag', source: 'out vec4 o;\nvoid main() { o = vec4(1.0); }' },
      ],
      { blockBindings: { Camera: 3 } },
    );
    const info = block.uniformBlocks.get('Camera')!;
    expect(info.size).toBe(80);
    expect(info.binding).toBe(3);
    expect(info.uniforms.sort()).toEqual(['uEye', 'uViewProj']);
    expect(block.uniforms.has('uEye')).toBe(false);
  });

  test('unchanged uniforms are not re-sent', () => {
    const c = ctx();
    const p = Program.createSync(c, FLAT_FILES);
    const before = c.stats.uniformUploads;
    p.setUniform('uTint', [1, 0.5, 0.25, 1]);
    p.setUniform('uTint', [1, 0.5, 0.25, 1]);
    p.setUniform('uTint', new Float32Array([1, 0.5, 0.25, 1]));
    expect(c.stats.uniformUploads - before).toBe(1);
    p.setUniform('uTint', [1, 0.5, 0.25, 0.5]);
    expect(c.stats.uniformUploads - before).toBe(2);
    expect(Array.from(c.gl.getUniform(p.handle!, p.uniforms.get('uTint')!.location) as Float32Array)).toEqual([
      1, 0.5, 0.25, 0.5,
    ]);
  });

  test('async creation waits for the driver, with or without KHR_parallel_shader_compile', async () => {
    const c = ctx();
    const [a, b] = await Promise.all([
      Program.create(c, FLAT_FILES),
      Program.create(c, FLAT_FILES, { defines: { UNUSED: 1 } }),
    ]);
    expect(a.attributes.size).toBe(2);
    expect(b.attributes.size).toBe(2);
    await expect(Program.create(c, [FLAT_FILES[0]!, { name: 'broken.frag', source: brokenFrag }])).rejects.toThrowError(
      ShaderError,
    );
  });
});

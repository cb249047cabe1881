// What headless-gl's WebGL2 has and lacks, probed on the raw context: what valo/node builds
// on (docs/node.md). A new release of the `gl` package is judged by this one file: where it
// gains what it lacked, the test that says "lacks" fails, and valo's workaround can go.
import { describe, expect, test } from 'vitest';
import { HEADLESS } from './helpers';

// Node only: the page never loads valo/node.
const node = HEADLESS ? await import('valo/node') : null;

describe.skipIf(!node)(`headless-gl ${node?.HEADLESS_GL_VERSION}`, () => {
  // The describe body runs in the page too, where it is skipped: nothing is made there.
  const surface = node?.createHeadlessSurface(8, 8);
  const gl = surface?.gl as WebGL2RenderingContext;
  const drain = () => {
    while (gl.getError() !== gl.NO_ERROR);
  };
  const link = (vs: string, fs: string, varyings?: string[]) => {
    const p = gl.createProgram()!;
    for (const [type, text] of [
      [gl.VERTEX_SHADER, vs],
      [gl.FRAGMENT_SHADER, fs],
    ] as const) {
      const s = gl.createShader(type)!;
      gl.shaderSource(s, `#version 300 es\nprecision highp float;\n${text}`);
      gl.compileShader(s);
      expect(gl.getShaderParameter(s, gl.COMPILE_STATUS), gl.getShaderInfoLog(s) ?? '').toBe(true);
      gl.attachShader(p, s);
    }
    if (varyings) gl.transformFeedbackVaryings(p, varyings, gl.INTERLEAVED_ATTRIBS);
    gl.linkProgram(p);
    return p;
  };
  const FRAG = 'out vec4 o;\nvoid main() { o = vec4(1.0); }';

  test('has: GLSL ES 3.00 with gl_VertexID and texelFetch, VAOs, instancing, texture storage, 3D textures, fences, queries', () => {
    const p = link(
      'uniform highp sampler2D uData;\nvoid main() { gl_Position = texelFetch(uData, ivec2(gl_VertexID, 0), 0); }',
      FRAG,
    );
    expect(gl.getProgramParameter(p, gl.LINK_STATUS)).toBe(true);
    for (const f of [
      'createVertexArray',
      'drawArraysInstanced',
      'drawElementsInstanced',
      'vertexAttribDivisor',
      'texStorage2D',
      'texImage3D',
      'fenceSync',
      'clientWaitSync',
      'createQuery',
    ] as const)
      expect(typeof gl[f], f).toBe('function');
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 2, gl.RGBA8, 4, 4);
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    expect(sync).not.toBeNull();
    gl.deleteSync(sync);
    gl.bindVertexArray(null);
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });

  test('has: float colour buffers and linear float filtering', () => {
    const ext = gl.getSupportedExtensions() ?? [];
    expect(ext).toContain('EXT_color_buffer_float');
    expect(ext).toContain('OES_texture_float_linear');
  });

  test('lacks: uniform blocks (listed as members without locations; UNIFORM_BUFFER binds nothing)', () => {
    const p = link(
      'layout(std140) uniform Frame { mat4 uView; vec4 uTint; };\nin vec3 aPosition;\nvoid main() { gl_Position = uView * vec4(aPosition, 1.0) + uTint; }',
      FRAG,
    );
    expect(gl.getProgramParameter(p, gl.LINK_STATUS)).toBe(true);
    drain();
    expect(gl.getProgramParameter(p, gl.ACTIVE_UNIFORM_BLOCKS)).toBeNull();
    drain();
    expect(gl.getUniformBlockIndex(p, 'Frame')).toBe(gl.INVALID_INDEX);
    const names = Array.from(
      { length: gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS) as number },
      (_, i) => gl.getActiveUniform(p, i)!.name,
    );
    expect(names.sort()).toEqual(['uTint', 'uView']);
    expect(gl.getUniformLocation(p, 'uView')).toBeNull();
    drain();
    gl.bindBuffer(gl.UNIFORM_BUFFER, gl.createBuffer());
    expect(gl.getError()).toBe(gl.INVALID_ENUM);
  });

  test('lacks: transform feedback (TRANSFORM_FEEDBACK_BUFFER binds nothing, varyings are refused)', () => {
    drain();
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, gl.createBuffer());
    expect(gl.getError()).toBe(gl.INVALID_ENUM);
    link('out float vOut;\nvoid main() { vOut = 1.0; gl_Position = vec4(0.0); }', FRAG, ['vOut']);
    expect(gl.getError()).not.toBe(gl.NO_ERROR);
  });

  test('lacks: S3TC, ETC2 and parallel compile; says WebGL 1.0; names itself ANGLE', () => {
    const ext = gl.getSupportedExtensions() ?? [];
    for (const e of ['WEBGL_compressed_texture_s3tc', 'WEBGL_compressed_texture_etc', 'KHR_parallel_shader_compile'])
      expect(ext).not.toContain(e);
    expect(String(gl.getParameter(gl.VERSION))).toMatch(/^WebGL 1\.0/);
    expect(String(gl.getParameter(gl.RENDERER))).toBe('ANGLE');
    surface!.destroy();
  });
});

import { describe, expect, test } from 'vitest';
import { ShaderError, ValoError, assembleSource, parseShaderLog, stageFromFileName } from 'valo';

describe('shader sources', () => {
  test('the stage comes from the extension, as in the original engine', () => {
    expect(stageFromFileName('a.vert')).toBe('vertex');
    expect(stageFromFileName('dir/a.FRAG')).toBe('fragment');
    expect(stageFromFileName('a.tesc')).toBe('tess-control');
    expect(stageFromFileName('a.tcs')).toBe('tess-control');
    expect(stageFromFileName('a.tese')).toBe('tess-evaluation');
    expect(stageFromFileName('a.tes')).toBe('tess-evaluation');
    expect(stageFromFileName('a.geom')).toBe('geometry');
    expect(() => stageFromFileName('a.txt')).toThrowError(ValoError);
  });

  test('the line table maps driver lines back through the prologue, defines and includes', () => {
    const a = assembleSource(
      { name: 'main.frag', source: 'line1\n#include "inc.glsl"\nline3' },
      {
        prologue: ['#version 300 es', 'precision highp float;'],
        defines: { MODE: 2, WIRE: true },
        includes: { 'inc.glsl': 'incA\nincB' },
      },
    );
    expect(a.text.split('\n')).toEqual([
      '#version 300 es',
      'precision highp float;',
      '#define MODE 2',
      '#define WIRE 1',
      'line1',
      'incA',
      'incB',
      'line3',
    ]);
    expect(a.lines[4]).toEqual({ file: 'main.frag', line: 1, text: 'line1' });
    expect(a.lines[6]).toEqual({ file: 'inc.glsl', line: 2, text: 'incB' });
    expect(a.lines[7]).toEqual({ file: 'main.frag', line: 3, text: 'line3' });
  });

  test('missing and circular includes and #version lines are clear errors', () => {
    expect(() => assembleSource({ name: 'a.frag', source: 'x\n#include "nope.glsl"' }, { prologue: [] })).toThrow(
      /a\.frag:2: #include "nope\.glsl" not found/,
    );
    expect(() =>
      assembleSource(
        { name: 'a.frag', source: '#include "a.glsl"' },
        { prologue: [], includes: { 'a.glsl': '#include "a.glsl"' } },
      ),
    ).toThrow(/circular/);
    try {
      assembleSource({ name: 'a.frag', source: '// hi\n#version 300 es\n' }, { prologue: [] });
      expect.unreachable();
    } catch (e) {
      expect(e).toBeInstanceOf(ShaderError);
      expect((e as ShaderError).line).toBe(2);
    }
  });

  test('driver logs of the common shapes are read', () => {
    expect(
      parseShaderLog(
        "ERROR: 0:12: 'foo' : undeclared identifier\nERROR: 0:12: '' : compilation terminated\n2 compilation errors.  No code generated.",
      ),
    ).toEqual([
      { line: 12, message: "'foo' : undeclared identifier" },
      { line: 12, message: "'' : compilation terminated" },
    ]);
    expect(parseShaderLog("0:7(14): error: syntax error, unexpected ';'")).toEqual([
      { line: 7, message: "syntax error, unexpected ';'" },
    ]);
    expect(parseShaderLog('0(3) : error C0000: syntax error')).toEqual([{ line: 3, message: 'syntax error' }]);
    expect(parseShaderLog('Link failed: varyings')).toEqual([{ line: 0, message: 'Link failed: varyings' }]);
  });
});

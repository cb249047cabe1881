// The stage rewriting without a GPU: what each emulated stage becomes, that user lines keep
// their numbers in the generated text, and where the subset's edges are reported.
import { describe, expect, test } from 'vitest';
import { ShaderError } from '../../src/errors';
import { SHADER_FILES } from '../../src/render/shader-library';
import { stageFile } from '../../src/stages/stage-files';
import { parseStage } from '../../src/stages/glsl';
import { rewriteControl, rewriteEvaluation, rewriteGeometry, rewriteVertex } from '../../src/stages/rewrite';

const opts = { defines: { MODE: 0, NUM_DIRECTIONAL: 1, NUM_POINT: 0, NUM_SPOT: 0, MAPS: 0 }, includes: SHADER_FILES };
const at = (f: () => unknown): string => {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(ShaderError);
    const s = e as ShaderError;
    return `${s.code} ${s.file}:${s.line}`;
  }
  return 'ok';
};
const file = (path: string) => ({ ...stageFile(path), name: path.slice(path.lastIndexOf('/') + 1) });

describe('stage rewriting', () => {
  test('every user line keeps its file and number in the generated vertex shader', () => {
    const tesc = file('stages/quad-patch.tesc');
    const v = rewriteVertex(parseStage(file('stages/world.vert'), 'vertex', opts), 16);
    const c = rewriteControl(parseStage(tesc, 'tess-control', opts), v.layout, 'world.vert', 3, 16);
    const { text, lines } = c.chunks[0]!.source;
    // Lines as the driver numbers them, `#line` directives and all.
    const numbered: { n: number; text: string }[] = [];
    let n = 1;
    for (const t of text.split('\n')) {
      const m = /^#line (\d+)$/.exec(t);
      if (m) n = Number(m[1]);
      else numbered.push({ n: n++, text: t });
    }
    const generated: string[] = [];
    for (const l of numbered) generated[l.n - 1] ??= l.text;
    expect(generated).toHaveLength(lines.length);
    const own = tesc.source.split('\n');
    // Each rewritten line is still on the table at the user's line, renames and all.
    for (const [mine, theirs] of <[string, string][]>[
      ['const float LEVEL = 6.0;', 'const float LEVEL = 6.0;'],
      ['tUv[_valo_invocation] = vUv[_valo_l_src[_valo_invocation]];', 'tUv[gl_InvocationID] = vUv[src];'],
      ['float edges = distance(tPosition[0], tPosition[1])', 'float edges = distance(tPosition[0], tPosition[1])'],
      ['} void _valo_phase1() {', 'barrier();'],
      ['vec3 vWorldPosition[3];', 'in vec3 vWorldPosition[];'],
    ]) {
      const i = generated.findIndex((t) => t.includes(mine));
      expect(i, mine).toBeGreaterThan(0);
      expect(lines[i], mine).toMatchObject({
        file: 'quad-patch.tesc',
        line: own.findIndex((t) => t.includes(theirs)) + 1,
        text: own.find((t) => t.includes(theirs)),
      });
    }
  });

  test("a control shader's locals live on per invocation across barrier(), which splits main() into phases", () => {
    const v = rewriteVertex(parseStage(file('stages/world.vert'), 'vertex', opts), 16);
    const c = rewriteControl(
      parseStage(file('stages/quad-patch.tesc'), 'tess-control', opts),
      v.layout,
      'world.vert',
      3,
      16,
    );
    const text = c.chunks[0]!.source.text;
    expect(c.vertices).toBe(4);
    expect(text).toContain('int _valo_l_src[4];');
    expect(text).toMatch(/_valo_l_src\[_valo_invocation\] = _valo_invocation == 3 \? 2 : _valo_invocation;/);
    expect(text).toContain('} void _valo_phase1() {');
    expect(text).toMatch(
      /for \(int _valo_i = 0; _valo_i < 4; _valo_i\+\+\) \{ _valo_invocation = _valo_i; _valo_phase0\(\); \} for \(int _valo_i = 0; _valo_i < 4; _valo_i\+\+\) \{ _valo_invocation = _valo_i; _valo_phase1\(\); \}/,
    );
  });

  test('records wider than one transform feedback are captured in chunks, the levels in the first', () => {
    const v = rewriteVertex(parseStage(file('stages/world.vert'), 'vertex', opts), 16);
    const c = rewriteControl(
      parseStage(file('stages/pn-triangles.tesc'), 'tess-control', opts),
      v.layout,
      'world.vert',
      3,
      16,
    );
    // 2 level texels, 3 × (position + 4 outputs), 10 patch outputs.
    expect(c.layout.texels).toBe(27);
    expect(c.chunks.map((k) => k.varyings.length)).toEqual([16, 11]);
    expect(c.chunks[0]!.varyings[0]).toBe('_valo_o0');
    expect(c.layout.slots.get('gl_TessLevelOuter')!.texel).toBe(0);
    const e = rewriteEvaluation(
      parseStage(file('stages/pn-triangles.tese'), 'tess-evaluation', opts),
      c,
      'pn-triangles.tesc',
      16,
      false,
    );
    expect([e.mode, e.spacing, e.order, e.pointMode]).toEqual(['triangles', 'equal_spacing', 'ccw', false]);
    // The evaluation shader reads the second chunk for the later patch outputs.
    expect(e.chunks[0]!.source.text).toContain('uniform highp sampler2D _valo_c1;');
  });

  test('a geometry shader keeps the slot-th emitted vertex and numbers its strips', () => {
    const v = rewriteVertex(parseStage(file('stages/to-geometry.vert'), 'vertex', opts), 16);
    const g = rewriteGeometry(
      parseStage(file('stages/normals.geom'), 'geometry', opts),
      v.layout,
      'to-geometry.vert',
      'triangles',
      16,
    );
    expect([g.input, g.output, g.maxVertices]).toEqual(['triangles', 'triangle_strip', 19]);
    const text = g.chunks[0]!.source.text;
    expect(text).toContain('void _valo_emit() { if (_valo_count == _valo_slot) {');
    expect(text).toContain('void _valo_end() { _valo_strip++; }');
    expect(text).not.toMatch(/\bEmitVertex\s*\(/);
    expect(g.outputs.map((o) => o.name)).toEqual(['vWorldPosition', 'vNormal', 'vUv', 'vColor', 'vMarker']);
  });

  test('constructs outside the subset are ShaderErrors at their line', () => {
    const v = rewriteVertex(parseStage(file('stages/to-geometry.vert'), 'vertex', opts), 16);
    const geom = (source: string) => () =>
      rewriteGeometry(
        parseStage({ name: 'x.geom', source }, 'geometry', opts),
        v.layout,
        'to-geometry.vert',
        'triangles',
        16,
      );
    const head = 'layout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n';
    expect(at(geom(`${head}void main() {\n  EndStreamPrimitive(0);\n}\n`))).toBe('STAGE_UNSUPPORTED x.geom:4');
    expect(at(geom(`${head}out mat3 vBasis;\nvoid main() {}\n`))).toBe('STAGE_UNSUPPORTED x.geom:3');
    expect(at(geom(`${head}\n\nvoid main() { gl_Layer = 1; }\n`))).toBe('STAGE_UNSUPPORTED x.geom:5');
    expect(
      at(geom(`layout(triangles, invocations = 2) in;\nlayout(points, max_vertices = 1) out;\nvoid main() {}\n`)),
    ).toBe('STAGE_UNSUPPORTED x.geom:1');
    expect(at(geom(`${head}in vec3 gsNormal[][2];\nvoid main() {}\n`))).toBe('STAGE_UNSUPPORTED x.geom:3');
    // Found where the parser meets the `}`, as drivers report it too.
    expect(at(geom(`${head}void main() {\n  float x = 1.0\n}\n`))).toBe('SHADER_COMPILE x.geom:5');
    const tesc = (source: string) => () =>
      rewriteControl(parseStage({ name: 'x.tesc', source }, 'tess-control', opts), v.layout, 'to-geometry.vert', 3, 16);
    expect(at(tesc('layout(vertices = 3) out;\nvoid main() {\n  if (true) { barrier(); }\n}\n'))).toBe(
      'STAGE_UNSUPPORTED x.tesc:3',
    );
    expect(at(tesc('void main() {}\n'))).toBe('STAGE_UNSUPPORTED x.tesc:1');
  });

  test('only the uses bound to a hoisted local are renamed; inner locals that shadow it keep their own', () => {
    const v = rewriteVertex(parseStage(file('stages/world.vert'), 'vertex', opts), 16);
    const tesc = `layout(vertices = 3) out;
in vec3 vNormal[];
out vec3 tNormal[];
float t = 5.0;
void main() {
  float t = 1.0;
  { float t = 2.0; t += 1.0; }
  for (float t = 0.0; t < 1.0; t += 1.0) {}
  tNormal[gl_InvocationID] = vNormal[gl_InvocationID] * t;
  barrier();
  gl_TessLevelOuter[0] = t;
}
`;
    const c = rewriteControl(
      parseStage({ name: 's.tesc', source: tesc }, 'tess-control', opts),
      v.layout,
      'world.vert',
      3,
      16,
    );
    const text = c.chunks[0]!.source.text;
    expect(text).toContain('float _valo_l_t[3];');
    expect(text).toContain('_valo_l_t[_valo_invocation] = 1.0;');
    expect(text).toContain('{ float t = 2.0; t += 1.0; }');
    expect(text).toContain('for (float t = 0.0; t < 1.0; t += 1.0) {}');
    expect(text).toContain('vNormal[_valo_invocation] * _valo_l_t[_valo_invocation];');
    expect(text).toContain('_valo_levelOuter[0] = _valo_l_t[_valo_invocation];');
    // The global of the same name is left alone.
    expect(text).toContain('float t = 5.0;');
  });

  test("macros continued over lines, #error and preprocessor errors, at the user's lines", () => {
    const stage = (source: string) => () => parseStage({ name: 'm.geom', source }, 'geometry', opts);
    expect(at(stage('#define SCALE(x) \\\n  ((x) * 2.0)\nfloat f() { return SCALE(1.0); }\nvoid main() {}\n'))).toBe(
      'ok',
    );
    expect(at(stage('\n\n#error not in this version\nvoid main() {}\n'))).toBe('SHADER_COMPILE m.geom:3');
    expect(at(stage('\n#if 0\n#error skipped\n#endif\nvoid main() {}\n'))).toBe('ok');
  });

  test('a return before barrier(), and noperspective, are outside the subset', () => {
    const v = rewriteVertex(parseStage(file('stages/world.vert'), 'vertex', opts), 16);
    const tesc = 'layout(vertices = 3) out;\nvoid main() {\n  if (gl_InvocationID == 1) return;\n  barrier();\n}\n';
    expect(
      at(() =>
        rewriteControl(
          parseStage({ name: 'r.tesc', source: tesc }, 'tess-control', opts),
          v.layout,
          'world.vert',
          3,
          16,
        ),
      ),
    ).toBe('STAGE_UNSUPPORTED r.tesc:3');
    const geom =
      'layout(triangles) in;\nlayout(points, max_vertices = 1) out;\nnoperspective out vec2 q;\nvoid main() {}\n';
    expect(
      at(() =>
        rewriteGeometry(
          parseStage({ name: 'n.geom', source: geom }, 'geometry', opts),
          v.layout,
          'world.vert',
          'triangles',
          16,
        ),
      ),
    ).toBe('STAGE_UNSUPPORTED n.geom:3');
  });
});

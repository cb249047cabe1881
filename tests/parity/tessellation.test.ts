// The WebGL2 tessellation emulation's primitive generator (src/stages/tessellator.ts)
// against the desktop twin's real tessellation stage on llvmpipe: for every mode, spacing
// and point mode, over integer and fractional levels (1, 2.5, 7.3 and 64 among them, alike
// and mixed), in both windings, the same GL_PRIMITIVES_GENERATED count and the same
// primitives: every emitted vertex's domain point, in order, captured with transform
// feedback by valo-tess-capture, to 1e-6.
import { describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { tessellate, type TessMode, type TessOrder, type TessSpacing } from '../../src/stages/tessellator';
import { NATIVE_BUILD, ROOT, buildNative } from '../native-build';

const MODES: TessMode[] = ['triangles', 'quads', 'isolines'];
const SPACINGS: TessSpacing[] = ['equal_spacing', 'fractional_even_spacing', 'fractional_odd_spacing'];
const LEVELS = [1, 2, 2.5, 3, 4, 7.3, 16, 33.3, 64];

/** [inner0, inner1, outer0..3]: each level alike everywhere, then mixed ones, then a fixed pseudo-random spread. */
function levelSets(): number[][] {
  const sets = LEVELS.map((l) => [l, l, l, l, l, l]);
  sets.push(
    [1, 1, 3, 3, 3, 3],
    [3, 1, 1, 5, 2, 7.3],
    [2.5, 7.3, 1, 2, 3, 4],
    [64, 1, 7.3, 2.5, 1, 64],
    [7.3, 2.5, 2, 2, 2, 2],
    [1, 7.3, 1, 1, 1, 1],
    [4, 6, 3, 5, 7, 9],
  );
  let seed = 7;
  const next = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  for (let i = 0; i < 24; i++) sets.push(Array.from({ length: 6 }, () => Number((0.5 + next() * 64).toFixed(2))));
  return sets;
}

interface Case {
  mode: TessMode;
  spacing: TessSpacing;
  points: boolean;
  order: TessOrder;
  levels: number[];
}

describe('the tessellation primitive generator', () => {
  test("gives llvmpipe's primitives, in its order and winding, for every mode, spacing, winding and point mode", () => {
    buildNative();
    const cases: Case[] = [];
    for (const mode of MODES)
      for (const spacing of SPACINGS)
        for (const levels of levelSets())
          for (const [points, order] of [
            [false, 'ccw'],
            [false, 'cw'],
            [true, 'ccw'],
          ] as const)
            cases.push({ mode, spacing, points, order, levels });
    const input =
      cases
        .map((c) => `${c.mode} ${c.spacing} ${c.points ? 'point' : 'lines'} ${c.levels.join(' ')} ${c.order}`)
        .join('\n') + '\n';
    const r = spawnSync(join(NATIVE_BUILD, 'valo-tess-capture'), [], {
      cwd: ROOT,
      input,
      encoding: 'utf8',
      maxBuffer: 1 << 30,
      timeout: 300_000,
    });
    expect(r.status, r.stderr).toBe(0);
    const results = r.stdout
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l) as { primitives: number; coords: number[] });
    expect(results).toHaveLength(cases.length);
    const problems: string[] = [];
    let maxDiff = 0;
    cases.forEach((c, i) => {
      const gl = results[i]!;
      const d = tessellate(
        c.mode,
        c.spacing,
        { inner: c.levels.slice(0, 2), outer: c.levels.slice(2) },
        c.points,
        c.order,
      );
      // Every emitted vertex, primitive by primitive, as transform feedback captured them.
      // gl_TessCoord.z is 0 for quads and isolines.
      const ours: number[] = [];
      for (const k of d.indices)
        ours.push(d.coords[k * 3]!, d.coords[k * 3 + 1]!, c.mode === 'triangles' ? d.coords[k * 3 + 2]! : 0);
      const theirs = gl.coords.map((v, k) => (c.mode !== 'triangles' && k % 3 === 2 ? 0 : v));
      let caseDiff = ours.length === theirs.length ? 0 : Infinity;
      for (let k = 0; k < ours.length && caseDiff < Infinity; k++)
        caseDiff = Math.max(caseDiff, Math.abs(ours[k]! - theirs[k]!));
      if (caseDiff < Infinity) maxDiff = Math.max(maxDiff, caseDiff);
      if (gl.primitives !== d.primitives || caseDiff > 1e-6) {
        problems.push(
          `${c.mode} ${c.spacing} ${c.points ? 'point_mode' : c.order} [${c.levels.join(', ')}]: ${d.primitives} primitives, GL ${gl.primitives}; ${ours.length / 3} vertices emitted, GL ${theirs.length / 3}; largest difference ${caseDiff}`,
        );
      }
    });
    process.stdout.write(
      `tessellation: ${cases.length} patches against llvmpipe, ${cases.length - problems.length} alike vertex for vertex; largest coordinate difference ${maxDiff}\n`,
    );
    expect(problems.slice(0, 10)).toEqual([]);
    expect(maxDiff).toBeLessThanOrEqual(1e-6);
  }, 600_000);

  test('caches domains per mode, spacing and levels, and culls patches with a level of 0 or less', () => {
    const a = tessellate('quads', 'equal_spacing', { inner: [3, 3], outer: [3, 3, 3, 3] });
    expect(tessellate('quads', 'equal_spacing', { inner: [3, 3], outer: [3, 3, 3, 3] })).toBe(a);
    expect(tessellate('triangles', 'fractional_odd_spacing', { inner: [2], outer: [0, 2, 2] }).primitives).toBe(0);
    expect(tessellate('isolines', 'equal_spacing', { inner: [], outer: [2, Number.NaN] }).primitives).toBe(0);
  });
});

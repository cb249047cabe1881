import { describe, expect, test } from 'vitest';
import { readFileSync } from 'node:fs';
import { AnimationCurve, INTERPOLATIONS, type Extrapolation, type Interpolation } from '../../src/scene/curve';

interface Case {
  name: string;
  keys: {
    times: number[];
    values: number[];
    interpolation: Interpolation[];
    leftDx: number[];
    leftDy: number[];
    rightDx: number[];
    rightDy: number[];
  };
  pre?: Extrapolation;
  post?: Extrapolation;
  defaultValue?: number;
  samples: [number, number][];
}

// Shared with the C++ twin's tests (native/tests): the same keys, times and values.
const vectors = JSON.parse(readFileSync('tests/vectors/curves.json', 'utf8')) as { cases: Case[] };

describe('animation curves, as the FBX SDK evaluates them (tests/vectors/curves.json)', () => {
  for (const c of vectors.cases)
    test(c.name, () => {
      const k = c.keys;
      const curve = new AnimationCurve(
        {
          times: Float64Array.from(k.times),
          values: Float32Array.from(k.values),
          interpolation: Uint8Array.from(k.interpolation, (i) => INTERPOLATIONS.indexOf(i)),
          leftDx: Float32Array.from(k.leftDx),
          leftDy: Float32Array.from(k.leftDy),
          rightDx: Float32Array.from(k.rightDx),
          rightDy: Float32Array.from(k.rightDy),
        },
        { ...(c.pre ? { pre: c.pre } : {}), ...(c.post ? { post: c.post } : {}), defaultValue: c.defaultValue ?? 0 },
      );
      for (const [t, v] of c.samples) expect(curve.evaluate(t), `at ${t}`).toBeCloseTo(v, 5);
    });
});

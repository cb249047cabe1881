import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';

// linearToSrgb() in shaders/lighting.glsl fits the sRGB curve with a polynomial in c^(1/4)
// rather than calling pow(). This evaluates the shader's own coefficients in float32, as the
// GPU does, against the exact transfer function.
const source = readFileSync(new URL('../../shaders/lighting.glsl', import.meta.url), 'utf8');
const f = Math.fround;

function shaderCurve(): (q: number) => number {
  const line = /vec3 curve = (.*);/.exec(source)?.[1];
  if (!line) throw new Error('lighting.glsl: no `vec3 curve = …;` line in linearToSrgb()');
  // Horner's form, ((a * q + b) * q + c) * q + d: the coefficients from the highest degree.
  expect(line).toMatch(/^\(*-?\d+\.\d+ \* q( [+-] \d+\.\d+\) \* q)+ [+-] \d+\.\d+$/);
  const coefficients = [...line.matchAll(/([+-]?)\s*(\d+\.\d+)/g)].map((m) => (m[1] === '-' ? -1 : 1) * Number(m[2]));
  return (q) => coefficients.reduce((acc, k, i) => (i === 0 ? f(k) : f(f(acc * q) + f(k))), 0);
}

function shaderSrgb(c: number): number {
  const x = Math.min(Math.max(f(c), 0), 1);
  const q = f(Math.sqrt(f(Math.sqrt(x))));
  return x < 0.0031308 ? f(x * 12.92) : shaderCurve()(q);
}

const exact = (c: number) => (c < 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055);

describe("the shaders' sRGB encoding", () => {
  test('stays within 0.002/255 of the exact curve everywhere in [0, 1]', () => {
    const curve = shaderCurve();
    let worst = 0;
    for (let i = 0; i <= 200_000; i++) {
      const c = i / 200_000;
      const x = f(c);
      const got = x < 0.0031308 ? f(x * 12.92) : curve(f(Math.sqrt(f(Math.sqrt(x)))));
      worst = Math.max(worst, Math.abs(got - exact(x)));
    }
    expect(worst * 255).toBeLessThan(0.002);
    expect(worst).toBeGreaterThan(0); // it is a fit, and the test reads it
  });

  test('gives the exact 8-bit value for nearly every level, and is never more than 1 off', () => {
    let off = 0;
    const n = 1 << 16;
    for (let i = 0; i <= n; i++) {
      const c = i / n;
      const d = Math.abs(Math.round(255 * shaderSrgb(c)) - Math.round(255 * exact(c)));
      expect(d).toBeLessThanOrEqual(1);
      off += d;
    }
    expect(off / n).toBeLessThan(0.005);
  });

  test('keeps 0 and 1 and rises monotonically', () => {
    expect(shaderSrgb(0)).toBe(0);
    expect(Math.abs(shaderSrgb(1) - 1)).toBeLessThan(0.002 / 255);
    let last = -1;
    for (let i = 0; i <= 10_000; i++) {
      const v = shaderSrgb(i / 10_000);
      expect(v).toBeGreaterThanOrEqual(last);
      last = v;
    }
  });
});

import { describe, expect, test } from 'vitest';
import type { FBXNode } from '../../src/fbx/fbx-tree';
import { tessellateNurbsSurface } from '../../src/fbx/nurbs';

const node = (name: string, ...props: FBXNode['props']): FBXNode => ({ name, props, children: [] });

/** A Geometry node as the FBX tree reader gives it. */
function surface(o: {
  order: [number, number];
  dims: [number, number];
  step: [number, number];
  form?: [string, string];
  points: number[];
  ku: number[];
  kv: number[];
}): FBXNode {
  return {
    name: 'Geometry',
    props: [1, 'Geometry::', 'NurbsSurface'],
    children: [
      node('NurbsSurfaceOrder', ...o.order),
      node('Dimensions', ...o.dims),
      node('Step', ...o.step),
      node('Form', ...(o.form ?? ['Open', 'Open'])),
      node('Points', Float64Array.from(o.points)),
      node('KnotVectorU', Float64Array.from(o.ku)),
      node('KnotVectorV', Float64Array.from(o.kv)),
    ],
  };
}

describe('NURBS surfaces', () => {
  test('a bilinear patch is sampled Step times per span, on the exact plane', () => {
    const s = tessellateNurbsSurface(
      surface({
        order: [2, 2],
        dims: [2, 2],
        step: [4, 2],
        points: [0, 0, 0, 1, 2, 0, 0, 1, 0, 0, 2, 1, 2, 0, 2, 1],
        ku: [0, 0, 1, 1],
        kv: [0, 0, 1, 1],
      }),
    )!;
    expect(s.positions.length / 3).toBe(5 * 3);
    expect(s.faces).toHaveLength(4 * 2);
    expect(s.positions.slice(3, 6)).toEqual([0.5, 0, 0]);
    expect(s.positions.slice(-3)).toEqual([2, 0, 2]);
  });

  test('weights make a rational quarter circle exact', () => {
    // The classic quadratic arc: control points (1,0) (1,1) (0,1) with weights 1, √½, 1, swept along Z.
    const w = Math.SQRT1_2;
    const row = (z: number) => [1, 0, z, 1, 1, 1, z, w, 0, 1, z, 1];
    const s = tessellateNurbsSurface(
      surface({
        order: [3, 2],
        dims: [3, 2],
        step: [8, 1],
        points: [...row(0), ...row(1)],
        ku: [0, 0, 0, 1, 1, 1],
        kv: [0, 0, 1, 1],
      }),
    )!;
    for (let i = 0; i < s.positions.length; i += 3)
      expect(Math.hypot(s.positions[i]!, s.positions[i + 1]!)).toBeCloseTo(1, 9);
  });

  test('knots that do not fit the control points give no surface rather than garbage', () => {
    expect(
      tessellateNurbsSurface(
        surface({
          order: [2, 2],
          dims: [2, 2],
          step: [1, 1],
          points: new Array(16).fill(0),
          ku: [0, 1],
          kv: [0, 0, 1, 1],
        }),
      ),
    ).toBeNull();
  });
});

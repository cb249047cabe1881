import { describe, expect, test } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { composeRig, effectiveTransform, eulerMatrix, geometricMatrix, rootState } from '../../src/fbx/transform';

const world = (parent: mat4, local: mat4) => mat4.multiply(mat4.create(), parent, local);
const column = (m: mat4, c: number) => vec3.fromValues(m[c * 4]!, m[c * 4 + 1]!, m[c * 4 + 2]!);

describe('FBX node transforms', () => {
  const parent = mat4.fromScaling(mat4.create(), [1, 2, 1]);
  // The parent: a model scaled (1, 2, 1), as its rig composes it.
  const scaled = composeRig({ scale: [1, 2, 1] }, rootState()).state;
  const child = { rotation: [0, 0, 45], inheritType: 1 };
  const worldOf = (rig: Parameters<typeof composeRig>[0]) => world(parent, composeRig(rig, scaled).local);

  test('InheritType 1 (RSrs) is plain composition, and the shear it makes is kept', () => {
    const w = worldOf(child);
    const plain = mat4.multiply(mat4.create(), parent, eulerMatrix([0, 0, 45]));
    expect(Array.from(w).map((x) => +x.toFixed(6))).toEqual(Array.from(plain).map((x) => +x.toFixed(6)));
    // A rotated child of a non-uniformly scaled parent is sheared: its axes are no longer at right angles.
    expect(Math.abs(vec3.dot(column(w, 0), column(w, 1)))).toBeGreaterThan(0.1);
  });

  test('InheritType 0 (RrSs) scales in the child frame after its rotation: no shear', () => {
    const w = worldOf({ ...child, inheritType: 0 });
    expect(Math.abs(vec3.dot(column(w, 0), column(w, 1)))).toBeLessThan(1e-6);
    expect(vec3.length(column(w, 1))).toBeCloseTo(2, 6); // the parent's Y scale, along the child's own Y
  });

  test("InheritType 2 (Rrs) leaves out the parent's own Lcl Scaling", () => {
    const w = worldOf({ inheritType: 2 });
    expect(Array.from(w).map((x) => +x.toFixed(6))).toEqual(Array.from(mat4.create()));
  });

  test('pivots, offsets and pre/post-rotation compose as the FBX SDK does', () => {
    const m = composeRig({ translation: [1, 0, 0], rotation: [0, 0, 90], rotationPivot: [0, 1, 0] }, rootState()).local;
    // Rotating about the pivot (0, 1, 0): the origin lands at (1, 1, 0) before the translation.
    const p = vec3.transformMat4(vec3.create(), [0, 0, 0], m);
    expect(Array.from(p).map((x) => +x.toFixed(6))).toEqual([2, 1, 0]);
  });

  test('without RotationActive, or with RotationSpaceForLimitOnly, the order and pre/post-rotations do not apply', () => {
    const t = { rotation: [10, 20, 30], preRotation: [5, 0, 0], postRotation: [0, 5, 0], eulerOrder: 'YZX' };
    expect(effectiveTransform(t, { active: true, limitOnly: false })).toBe(t);
    for (const flags of [
      { active: false, limitOnly: false },
      { active: true, limitOnly: true },
    ]) {
      expect(effectiveTransform(t, flags)).toEqual({
        rotation: [10, 20, 30],
        preRotation: [0, 0, 0],
        postRotation: [0, 0, 0],
        eulerOrder: 'ZYX',
      });
    }
  });

  test('a geometric transform is T · R · S', () => {
    const g = geometricMatrix({ translation: [0, 0, 5], rotation: [90, 0, 0], scale: [2, 2, 2] });
    const p = vec3.transformMat4(vec3.create(), [0, 1, 0], g);
    expect(Array.from(p).map((x) => +x.toFixed(6))).toEqual([0, 0, 7]);
  });
});

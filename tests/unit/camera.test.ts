import { describe, expect, test } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { Camera, boundsInFrustum, frustumFromMatrix, pointOnTargetPlane, transformBounds, type Bounds } from 'valo';

const box = (min: number[], max: number[]): Bounds => ({
  min: vec3.fromValues(min[0]!, min[1]!, min[2]!),
  max: vec3.fromValues(max[0]!, max[1]!, max[2]!),
});

describe('camera', () => {
  test('lookAt puts the target at the centre of the view, in front of the camera', () => {
    const c = new Camera({ position: [3, 4, 5], target: [1, 1, 1] });
    const ndc = c.project([1, 1, 1]);
    expect(ndc[0]).toBeCloseTo(0, 6);
    expect(ndc[1]).toBeCloseTo(0, 6);
    expect(ndc[2]).toBeGreaterThan(-1);
    expect(ndc[2]).toBeLessThan(1);
    const f = c.forward();
    expect(vec3.length(f)).toBeCloseTo(1, 6);
    expect(vec3.dot(f, vec3.normalize(vec3.create(), [-2, -3, -4]))).toBeCloseTo(1, 6);
  });

  test('perspective matrix follows fov and aspect', () => {
    const c = new Camera({ fov: 90, aspect: 2, near: 1, far: 100, position: [0, 0, 0], target: [0, 0, -1] });
    // A point at 45° up in a 90° vertical fov sits on the top edge.
    expect(c.project([0, 1, -1])[1]).toBeCloseTo(1, 5);
    // Horizontally the view is twice as wide.
    expect(c.project([2, 0, -1])[0]).toBeCloseTo(1, 5);
    expect(c.project([0, 0, -1])[2]).toBeCloseTo(-1, 5);
    expect(c.project([0, 0, -100])[2]).toBeCloseTo(1, 5);
  });

  test('orthographic projection keeps sizes with distance', () => {
    const c = new Camera({
      projection: 'orthographic',
      orthoHeight: 4,
      aspect: 1,
      position: [0, 0, 10],
      target: [0, 0, 0],
    });
    expect(c.project([0, 2, 0])[1]).toBeCloseTo(1, 6);
    expect(c.project([0, 2, -5])[1]).toBeCloseTo(1, 6);
  });

  test('fitToBounds frames the bounding sphere in the narrower field of view', () => {
    for (const aspect of [0.5, 1, 2]) {
      const c = new Camera({ fov: 50, aspect, position: [0, 0, 1], target: [0, 0, 0] });
      const b = box([-1, -2, -3], [3, 2, 1]);
      c.fitToBounds(b, { padding: 1 });
      expect(Array.from(c.target)).toEqual([1, 0, -1]);
      // Direction kept: the camera is straight along +Z from the centre.
      expect(c.position[0]).toBeCloseTo(1, 5);
      const r = Math.sqrt(16 + 16 + 16) / 2;
      const half = Math.min((50 * Math.PI) / 360, Math.atan(Math.tan((50 * Math.PI) / 360) * aspect));
      expect(c.distance()).toBeCloseTo(r / Math.sin(half), 4);
      // Every corner is inside the view.
      for (let i = 0; i < 8; i++) {
        const p = [i & 1 ? 3 : -1, i & 2 ? 2 : -2, i & 4 ? 1 : -3];
        const ndc = c.project(p as [number, number, number]);
        expect(Math.abs(ndc[0]!)).toBeLessThanOrEqual(1);
        expect(Math.abs(ndc[1]!)).toBeLessThanOrEqual(1);
        expect(Math.abs(ndc[2]!)).toBeLessThanOrEqual(1);
      }
    }
  });

  test('screenRay goes through the pixel it was asked for', () => {
    const c = new Camera({ fov: 60, aspect: 4 / 3, position: [1, 2, 3], target: [0, 0, 0] });
    const ray = c.screenRay(100, 50, 400, 300);
    const p = vec3.scaleAndAdd(vec3.create(), ray.origin, ray.direction, 2.5);
    const ndc = c.project(p);
    expect(((ndc[0]! + 1) / 2) * 400).toBeCloseTo(100, 3);
    expect(((1 - ndc[1]!) / 2) * 300).toBeCloseTo(50, 3);
    const hit = pointOnTargetPlane(c, ray);
    expect(vec3.dot(vec3.subtract(vec3.create(), hit, c.target), c.forward())).toBeCloseTo(0, 5);
  });
});

describe('bounds and frustum', () => {
  test('transformBounds encloses the moved corners', () => {
    const m = mat4.fromRotationTranslationScale(
      mat4.create(),
      [0, Math.SQRT1_2, 0, Math.SQRT1_2],
      [10, 0, 0],
      [2, 2, 2],
    );
    const b = transformBounds(box([-1, -1, -1], [1, 1, 1]), m);
    expect(b.min[0]).toBeCloseTo(8, 5);
    expect(b.max[0]).toBeCloseTo(12, 5);
    expect(b.max[1]).toBeCloseTo(2, 5);
  });

  test('boxes outside any plane are culled, boxes inside or crossing are kept', () => {
    const c = new Camera({ fov: 60, aspect: 1, near: 0.1, far: 50, position: [0, 0, 10], target: [0, 0, 0] });
    const f = frustumFromMatrix(c.viewProjection);
    expect(boundsInFrustum(f, box([-1, -1, -1], [1, 1, 1]))).toBe(true);
    expect(boundsInFrustum(f, box([-1, -1, 11], [1, 1, 12]))).toBe(false); // behind
    expect(boundsInFrustum(f, box([-1, -1, -100], [1, 1, -90]))).toBe(false); // past far
    expect(boundsInFrustum(f, box([30, -1, -1], [31, 1, 1]))).toBe(false); // off to the side
    expect(boundsInFrustum(f, box([5, -1, -1], [30, 1, 1]))).toBe(true); // crossing the edge
  });
});

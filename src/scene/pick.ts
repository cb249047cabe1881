import { mat4, vec3, type ReadonlyVec3 } from 'gl-matrix';
import type { Ray } from './camera.js';
import type { Node } from './node.js';

export interface PickHit {
  node: Node;
  /** World-space point on the surface. */
  point: vec3;
  distance: number;
}

/** Slab test against a local box; returns the entry distance or null. */
function rayBox(o: ReadonlyVec3, d: ReadonlyVec3, min: ReadonlyVec3, max: ReadonlyVec3): number | null {
  let t0 = -Infinity;
  let t1 = Infinity;
  for (let i = 0; i < 3; i++) {
    const inv = 1 / d[i]!;
    let a = (min[i]! - o[i]!) * inv;
    let b = (max[i]! - o[i]!) * inv;
    if (a > b) [a, b] = [b, a];
    t0 = Math.max(t0, a);
    t1 = Math.min(t1, b);
    if (t0 > t1) return null;
  }
  return t1 < 0 ? null : t0;
}

/**
 * The nearest visible mesh surface along a world-space ray, tested on the CPU against each
 * mesh's triangles in its own space (boxes first). For one-off picks, not per frame.
 */
export function pick(root: Node, ray: Ray): PickHit | null {
  root.updateWorldMatrix();
  let best: PickHit | null = null;
  const inv = mat4.create();
  const o = vec3.create(),
    d = vec3.create(),
    e1 = vec3.create(),
    e2 = vec3.create(),
    p = vec3.create(),
    q = vec3.create(),
    s = vec3.create();
  const a = vec3.create(),
    b = vec3.create(),
    c = vec3.create(),
    hit = vec3.create();
  root.traverse((n) => {
    if (!n.visible) return false;
    const mesh = n.mesh;
    if (!mesh || !mat4.invert(inv, n.worldMatrix)) return;
    vec3.transformMat4(o, ray.origin, inv);
    const far = vec3.add(vec3.create(), ray.origin, ray.direction);
    vec3.subtract(d, vec3.transformMat4(far, far, inv), o);
    const g = mesh.geometry;
    if (rayBox(o, d, g.bounds.min, g.bounds.max) === null) return;
    const pos = g.attribute('aPosition')!;
    const idx = g.indices;
    for (let t = 0; t + 2 < idx.length; t += 3) {
      const i0 = idx[t]! * 3,
        i1 = idx[t + 1]! * 3,
        i2 = idx[t + 2]! * 3;
      vec3.set(a, pos[i0]!, pos[i0 + 1]!, pos[i0 + 2]!);
      vec3.set(b, pos[i1]!, pos[i1 + 1]!, pos[i1 + 2]!);
      vec3.set(c, pos[i2]!, pos[i2 + 1]!, pos[i2 + 2]!);
      vec3.subtract(e1, b, a);
      vec3.subtract(e2, c, a);
      vec3.cross(p, d, e2);
      const det = vec3.dot(e1, p);
      if (Math.abs(det) < 1e-12) continue;
      vec3.subtract(s, o, a);
      const u = vec3.dot(s, p) / det;
      if (u < 0 || u > 1) continue;
      vec3.cross(q, s, e1);
      const v = vec3.dot(d, q) / det;
      if (v < 0 || u + v > 1) continue;
      const tl = vec3.dot(e2, q) / det;
      if (tl <= 0) continue;
      vec3.transformMat4(hit, vec3.scaleAndAdd(hit, o, d, tl), n.worldMatrix);
      const dist = vec3.distance(hit, ray.origin);
      if (!best || dist < best.distance) best = { node: n, point: vec3.clone(hit), distance: dist };
    }
  });
  return best;
}

// A CPU oracle for shaders/lighting.glsl: the same formula, evaluated in JS, used to check
// rendered pixels. Kept deliberately plain so it can be read against the thesis.
import { vec3, type ReadonlyVec3 } from 'gl-matrix';
import type { Geometry } from 'valo';

export interface RefLight {
  position: ReadonlyVec3;
  color: ReadonlyVec3; // colour × intensity
}

export interface RefMaterial {
  ka: ReadonlyVec3;
  kd: ReadonlyVec3;
  ks: ReadonlyVec3;
  shininess: number;
}

export interface RefScene {
  eye: ReadonlyVec3;
  ambient: ReadonlyVec3;
  lights: RefLight[];
  material: RefMaterial;
  blinn?: boolean;
}

export function lightSums(s: RefScene, P: ReadonlyVec3, N: ReadonlyVec3): { diffuse: vec3; specular: vec3 } {
  const diffuse = vec3.create();
  const specular = vec3.create();
  const V = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), s.eye, P));
  for (const l of s.lights) {
    const L = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), l.position, P));
    const nl = vec3.dot(N, L);
    vec3.scaleAndAdd(diffuse, diffuse, l.color, Math.max(nl, 0));
    if (nl > 0) {
      let term: number;
      if (s.blinn) {
        const H = vec3.normalize(vec3.create(), vec3.add(vec3.create(), L, V));
        term = Math.max(vec3.dot(N, H), 0) ** s.material.shininess;
      } else {
        // R = reflect(-L, N) = -L + 2 (N·L) N
        const R = vec3.scaleAndAdd(vec3.create(), vec3.negate(vec3.create(), L), N, 2 * nl);
        term = Math.max(vec3.dot(R, V), 0) ** s.material.shininess;
      }
      vec3.scaleAndAdd(specular, specular, l.color, term);
    }
  }
  return { diffuse, specular };
}

export function combine(s: RefScene, diffuse: ReadonlyVec3, specular: ReadonlyVec3): number[] {
  const m = s.material;
  return [0, 1, 2].map((i) =>
    Math.min(1, Math.max(0, m.ka[i]! * s.ambient[i]! + m.kd[i]! * diffuse[i]! + m.ks[i]! * specular[i]!)),
  );
}

/**
 * three.js's MeshPhongMaterial (lights_phong_pars_fragment, BRDF_BlinnPhong) in valo's light
 * units, three's times π: kd·(ia + Σ (N·L)·id) + Σ F(ks, V·H)·¼·(α/2 + 1)·(N·H)^α·(N·L)·is.
 */
export function threeLighting(s: RefScene, P: ReadonlyVec3, N: ReadonlyVec3): number[] {
  const m = s.material;
  const V = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), s.eye, P));
  const out = [0, 1, 2].map((i) => m.kd[i]! * s.ambient[i]!);
  for (const l of s.lights) {
    const L = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), l.position, P));
    const nl = Math.max(vec3.dot(N, L), 0);
    const H = vec3.normalize(vec3.create(), vec3.add(vec3.create(), L, V));
    const vh = Math.max(vec3.dot(V, H), 0);
    const fresnel = 2 ** ((-5.55473 * vh - 6.98316) * vh);
    const a = Math.max(m.shininess, 1e-4);
    const d = 0.25 * (a * 0.5 + 1) * Math.max(vec3.dot(N, H), 0) ** a;
    for (let i = 0; i < 3; i++) {
      const F = m.ks[i]! * (1 - fresnel) + fresnel;
      out[i]! += nl * l.color[i]! * (m.kd[i]! + F * d);
    }
  }
  return out.map((c) => Math.min(1, Math.max(0, c)));
}

export function srgb8(linear: number[]): number[] {
  return linear.map((c) => Math.round(255 * (c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055)));
}

export interface Hit {
  triangle: number;
  /** Weights of the triangle's three corners. */
  weights: [number, number, number];
  point: vec3;
  indices: [number, number, number];
}

/** Nearest triangle hit by a ray (Möller–Trumbore); ray barycentrics are perspective-correct. */
export function raycast(g: Geometry, origin: ReadonlyVec3, dir: ReadonlyVec3): Hit | null {
  const pos = g.attribute('aPosition')!;
  const idx = g.indices;
  let best: Hit | null = null;
  let bestT = Infinity;
  const e1 = vec3.create(),
    e2 = vec3.create(),
    p = vec3.create(),
    q = vec3.create(),
    t0 = vec3.create();
  const a = vec3.create(),
    b = vec3.create(),
    c = vec3.create();
  for (let t = 0; t < idx.length; t += 3) {
    const [i0, i1, i2] = [idx[t]!, idx[t + 1]!, idx[t + 2]!];
    vec3.set(a, pos[i0 * 3]!, pos[i0 * 3 + 1]!, pos[i0 * 3 + 2]!);
    vec3.set(b, pos[i1 * 3]!, pos[i1 * 3 + 1]!, pos[i1 * 3 + 2]!);
    vec3.set(c, pos[i2 * 3]!, pos[i2 * 3 + 1]!, pos[i2 * 3 + 2]!);
    vec3.subtract(e1, b, a);
    vec3.subtract(e2, c, a);
    vec3.cross(p, dir, e2);
    const det = vec3.dot(e1, p);
    if (Math.abs(det) < 1e-12) continue;
    vec3.subtract(t0, origin, a);
    const u = vec3.dot(t0, p) / det;
    if (u < 0 || u > 1) continue;
    vec3.cross(q, t0, e1);
    const v = vec3.dot(dir, q) / det;
    if (v < 0 || u + v > 1) continue;
    const dist = vec3.dot(e2, q) / det;
    if (dist > 0 && dist < bestT) {
      bestT = dist;
      best = {
        triangle: t / 3,
        weights: [1 - u - v, u, v],
        point: vec3.scaleAndAdd(vec3.create(), origin, dir, dist),
        indices: [i0, i1, i2],
      };
    }
  }
  return best;
}

export function interpolate(data: Float32Array, size: number, hit: Hit): number[] {
  const out = new Array<number>(size).fill(0);
  hit.indices.forEach((v, k) => {
    for (let i = 0; i < size; i++) out[i]! += data[v * size + i]! * hit.weights[k]!;
  });
  return out;
}

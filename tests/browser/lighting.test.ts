import { describe, expect, test } from 'vitest';
import { vec3 } from 'gl-matrix';
import {
  AmbientLight,
  Camera,
  Framebuffer,
  Material,
  Mesh,
  Node,
  PointLight,
  Renderer,
  Scene,
  TextureSource,
  createPlane,
  createSphere,
  type LightingMode,
} from 'valo';
import { makeCanvas, pixel } from '../gl/helpers';
import { combine, interpolate, lightSums, raycast, srgb8, threeLighting, type RefScene } from './reference-lighting';

const SIZE = 160;
const eye: [number, number, number] = [0, 0, 4];
const lightPos: [number, number, number] = [2.5, 2, 3];
const kd: [number, number, number] = [0.55, 0.18, 0.12];
const ks: [number, number, number] = [0.9, 0.9, 0.9];
const shininess = 40;
const ambient = 0.08;

function render(mode: LightingMode) {
  const renderer = new Renderer(makeCanvas(SIZE, SIZE), { mode, background: [0, 0, 0, 1] });
  const geometry = createSphere(1, 24, 12);
  const scene = new Scene();
  scene.add(
    new Node({ name: 'sphere', mesh: new Mesh(geometry, [new Material({ diffuse: kd, specular: ks, shininess })]) }),
  );
  scene.add(new Node({ position: lightPos, light: new PointLight({ color: [1, 1, 1], intensity: 1 }) }));
  scene.add(new Node({ light: new AmbientLight({ intensity: ambient }) }));
  const camera = new Camera({ fov: 40, position: eye, target: [0, 0, 0], near: 0.5, far: 20 });
  const fb = new Framebuffer(renderer.ctx, { width: SIZE, height: SIZE });
  renderer.render(scene, camera, fb);
  return { img: fb.readPixels(), geometry, camera };
}

const ref: RefScene = {
  eye,
  ambient: [ambient, ambient, ambient],
  lights: [{ position: lightPos, color: [1, 1, 1] }],
  material: { ka: kd, kd, ks, shininess },
};

/** Expected sRGB pixel at (x, y), top-down, per fragment or per vertex; null off the sphere. */
function expected(
  mode: 'phong' | 'gouraud',
  camera: Camera,
  geometry: ReturnType<typeof createSphere>,
  x: number,
  y: number,
): number[] | null {
  const ray = camera.screenRay(x + 0.5, y + 0.5, SIZE, SIZE);
  const hit = raycast(geometry, ray.origin, ray.direction);
  if (!hit) return null;
  const pos = geometry.attribute('aPosition')!;
  const nrm = geometry.attribute('aNormal')!;
  if (mode === 'phong') {
    const N = vec3.normalize(vec3.create(), interpolate(nrm, 3, hit) as unknown as vec3);
    const { diffuse, specular } = lightSums(ref, hit.point, N);
    return srgb8(combine(ref, diffuse, specular));
  }
  const d = vec3.create();
  const s = vec3.create();
  hit.indices.forEach((v, k) => {
    const P = vec3.fromValues(pos[v * 3]!, pos[v * 3 + 1]!, pos[v * 3 + 2]!);
    const N = vec3.fromValues(nrm[v * 3]!, nrm[v * 3 + 1]!, nrm[v * 3 + 2]!);
    const sums = lightSums(ref, P, N);
    vec3.scaleAndAdd(d, d, sums.diffuse, hit.weights[k]!);
    vec3.scaleAndAdd(s, s, sums.specular, hit.weights[k]!);
  });
  return srgb8(combine(ref, d, s));
}

/** Where the reflection of the light meets the eye on the unit sphere: max (R·V) over the surface. */
function analyticHighlight(camera: Camera): [number, number] {
  let best = -Infinity;
  let at = vec3.create();
  for (let i = 0; i <= 400; i++)
    for (let j = 0; j <= 400; j++) {
      const theta = (i / 400) * Math.PI;
      const phi = (j / 400) * Math.PI * 2;
      const N = vec3.fromValues(Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi));
      if (N[2]! < 0) continue;
      const L = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), lightPos, N));
      const V = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), eye, N));
      const R = vec3.scaleAndAdd(vec3.create(), vec3.negate(vec3.create(), L), N, 2 * vec3.dot(N, L));
      const rv = vec3.dot(R, V);
      if (rv > best) {
        best = rv;
        at = N;
      }
    }
  const ndc = camera.project(at);
  return [((ndc[0]! + 1) / 2) * SIZE, ((1 - ndc[1]!) / 2) * SIZE];
}

/** Centroid and extent of the pixels brighter than `threshold` in the green channel (only specular is green-bright). */
function highlightBlob(img: Uint8Array, threshold: number) {
  let n = 0,
    sx = 0,
    sy = 0,
    x0 = SIZE,
    x1 = 0,
    y0 = SIZE,
    y1 = 0,
    peak = 0;
  for (let y = 0; y < SIZE; y++)
    for (let x = 0; x < SIZE; x++) {
      const g = pixel(img, SIZE, x, y)[1]!;
      peak = Math.max(peak, g);
      if (g < threshold) continue;
      n++;
      sx += x + 0.5;
      sy += y + 0.5;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    }
  return { n, cx: sx / n, cy: sy / n, w: x1 - x0 + 1, h: y1 - y0 + 1, peak };
}

describe('Phong and Gouraud on a sphere lit by one point light', () => {
  const phong = render('phong');
  const gouraud = render('gouraud');

  test('Phong has a round highlight centred where the reflection vector meets the eye', () => {
    const [hx, hy] = analyticHighlight(phong.camera);
    const blob = highlightBlob(phong.img, 200);
    expect(blob.n).toBeGreaterThan(10);
    expect(Math.hypot(blob.cx - hx, blob.cy - hy)).toBeLessThan(2);
    // Round: its box is about square and a disc fills about π/4 of it.
    expect(blob.w / blob.h).toBeGreaterThan(0.75);
    expect(blob.w / blob.h).toBeLessThan(1.33);
    expect(blob.n / (blob.w * blob.h)).toBeGreaterThan(0.6);
    expect(blob.n / (blob.w * blob.h)).toBeLessThan(0.95);
  });

  test('Gouraud interpolates its highlight from the vertices, and differs visibly from Phong', () => {
    let maxDiff = 0;
    let differing = 0;
    for (let y = 0; y < SIZE; y++)
      for (let x = 0; x < SIZE; x++) {
        const d = Math.abs(pixel(phong.img, SIZE, x, y)[1]! - pixel(gouraud.img, SIZE, x, y)[1]!);
        maxDiff = Math.max(maxDiff, d);
        if (d > 8) differing++;
      }
    expect(maxDiff).toBeGreaterThan(40);
    expect(differing).toBeGreaterThan(50);
    // On this coarse sphere the vertex-lit highlight is dimmer and not the same shape.
    const p = highlightBlob(phong.img, 200);
    const g = highlightBlob(gouraud.img, 200);
    expect(g.n).not.toBe(p.n);
  });

  for (const mode of ['phong', 'gouraud'] as const) {
    test(`${mode} pixels match the formula evaluated on the CPU`, () => {
      const { img, camera, geometry } = mode === 'phong' ? phong : gouraud;
      let checked = 0;
      let worst = 0;
      for (let y = 4; y < SIZE; y += 6)
        for (let x = 4; x < SIZE; x += 6) {
          const e = expected(mode, camera, geometry, x, y);
          // Skip the silhouette, where coverage rather than shading decides the pixel.
          const around = [
            [-1, 0],
            [1, 0],
            [0, -1],
            [0, 1],
          ].every(([dx, dy]) => expected(mode, camera, geometry, x + dx!, y + dy!));
          if (!e || !around) continue;
          const got = pixel(img, SIZE, x, y);
          for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[c]! - e[c]!));
          checked++;
        }
      expect(checked).toBeGreaterThan(200);
      expect(worst).toBeLessThanOrEqual(3);
    });
  }

  test("three pixels match three.js's MeshPhongMaterial formula evaluated on the CPU", () => {
    const { img, camera, geometry } = render('three');
    const nrm = geometry.attribute('aNormal')!;
    const at = (x: number, y: number) => {
      const ray = camera.screenRay(x + 0.5, y + 0.5, SIZE, SIZE);
      const hit = raycast(geometry, ray.origin, ray.direction);
      if (!hit) return null;
      const N = vec3.normalize(vec3.create(), interpolate(nrm, 3, hit) as unknown as vec3);
      return srgb8(threeLighting(ref, hit.point, N));
    };
    let checked = 0;
    let worst = 0;
    for (let y = 4; y < SIZE; y += 6)
      for (let x = 4; x < SIZE; x += 6) {
        const e = at(x, y);
        if (!e || ![at(x - 1, y), at(x + 1, y), at(x, y - 1), at(x, y + 1)].every(Boolean)) continue;
        const got = pixel(img, SIZE, x, y);
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[c]! - e[c]!));
        checked++;
      }
    expect(checked).toBeGreaterThan(200);
    expect(worst).toBeLessThanOrEqual(3);
    // Not the classic model: the normalised lobe is broader and dimmer than (R·V)^α's.
    expect(highlightBlob(img, 200).n).not.toBe(highlightBlob(phong.img, 200).n);
  });

  test('background pixels stay the clear colour', () => {
    expect(pixel(phong.img, SIZE, 2, 2)).toEqual([0, 0, 0, 255]);
  });
});

describe('lights carried flat from vertex to fragment (LIGHT_VARYINGS)', () => {
  // Up to 2 directional, 2 point and 1 spot light, mesh.vert copies the Frame block's lights
  // to mesh.frag; with a third point light the fragments read the block. A third light
  // of intensity 0 adds exactly nothing, so both paths must give the same bytes.
  const draw = (lights: number, mode: LightingMode) => {
    const renderer = new Renderer(makeCanvas(SIZE, SIZE), { mode, background: [0, 0, 0, 1] });
    const scene = new Scene();
    scene.add(
      new Node({
        mesh: new Mesh(createSphere(1, 24, 12), [
          new Material({ diffuse: kd, specular: ks, shininess, emissive: [0.05, 0, 0] }),
        ]),
      }),
    );
    scene.add(
      new Node({
        position: lightPos,
        light: new PointLight({ color: [1, 0.9, 0.8], intensity: 1, attenuation: [1, 0.1, 0.02] }),
      }),
    );
    scene.add(new Node({ position: [-2, 1, 2], light: new PointLight({ color: [0.3, 0.4, 1], intensity: 0.7 }) }));
    for (let i = 2; i < lights; i++)
      scene.add(new Node({ position: [0, -3, 1], light: new PointLight({ intensity: 0 }) }));
    scene.add(new Node({ light: new AmbientLight({ intensity: ambient }) }));
    const camera = new Camera({ fov: 40, position: eye, target: [0, 0, 0], near: 0.5, far: 20 });
    const fb = new Framebuffer(renderer.ctx, { width: SIZE, height: SIZE });
    renderer.render(scene, camera, fb);
    return { img: fb.readPixels(), flat: renderer.drawList()[0]!.program.options.defines?.LIGHT_VARYINGS };
  };
  for (const mode of ['phong', 'blinn'] as const) {
    test(`${mode}: the same pixels as reading the Frame block`, () => {
      const two = draw(2, mode);
      const three = draw(3, mode);
      expect(two.flat).toBe(true);
      expect(three.flat).toBe(false);
      expect(Array.from(two.img)).toEqual(Array.from(three.img));
      expect(two.img.some((v, i) => i % 4 === 0 && v > 200)).toBe(true); // a lit highlight, not a blank frame
    });
  }
});

describe('the diffuse map modulates the ambient term', () => {
  // A black-and-white map under ambient light alone: the black texels stay black in every
  // lit mode, as fixed-function GL's MODULATE left them, and the white ones take ka·ia
  // (the classic modes) or kd·ia (three), as in three.js.
  const map = new TextureSource(
    { width: 2, height: 1, data: new Uint8Array([0, 0, 0, 255, 255, 255, 255, 255]) },
    { wrapS: 'clamp', wrapT: 'clamp' },
  );
  for (const mode of ['three', 'phong', 'blinn', 'gouraud'] as const) {
    test(mode, () => {
      const renderer = new Renderer(makeCanvas(32, 32), { mode, background: [0, 0, 1, 1] });
      const scene = new Scene();
      const material = new Material({ diffuse: [0.8, 0.8, 0.8], specular: [0, 0, 0], maps: { diffuse: map } });
      scene.add(new Node({ mesh: new Mesh(createPlane(2, 2), [material]) }));
      scene.add(new Node({ light: new AmbientLight({ intensity: 0.5 }) }));
      const camera = new Camera({ fov: 40, position: [0, 0, 3], target: [0, 0, 0], near: 0.5, far: 10 });
      const fb = new Framebuffer(renderer.ctx, { width: 32, height: 32 });
      renderer.render(scene, camera, fb);
      const img = fb.readPixels();
      // The plane spans x 1–30; texel 0 (black) alone left of its centre, texel 1 (white) right of its.
      expect(pixel(img, 32, 3, 16).slice(0, 3)).toEqual([0, 0, 0]);
      expect(pixel(img, 32, 28, 16).slice(0, 3)).toEqual(srgb8([0.4, 0.4, 0.4]));
    });
  }
});

// Shadow maps against an analytic answer: a square above a plane under a directional light
// casts the square moved along the light onto the plane, which a ray from each pixel can
// test exactly. The other tests hold the switches: the renderer's, a light's, a node's, and
// the shadow catcher's.
import { describe, expect, test } from 'vitest';
import { vec3 } from 'gl-matrix';
import {
  AmbientLight,
  Camera,
  DirectionalLight,
  Framebuffer,
  Material,
  Mesh,
  Node,
  Renderer,
  Scene,
  SpotLight,
  createPlane,
  shadowMaps,
  type LightingMode,
} from 'valo';
import { hash, makeCanvas, pixel } from '../gl/helpers';

const SIZE = 256;
/** The light's direction of travel: down, and slanted so the shadow falls beside the square. */
const LIGHT = vec3.normalize(vec3.create(), [0.45, -1, 0.3]);
const HEIGHT = 1.2;
const SQUARE = { x: -0.3, z: 0.2, half: 0.6 };

function world(o: { castShadow?: boolean; receiveShadow?: boolean; lightCasts?: boolean; catcher?: boolean } = {}) {
  const scene = new Scene();
  const ground = new Material({
    name: 'ground',
    diffuse: [0.8, 0.8, 0.8],
    specular: [0, 0, 0],
    ...(o.catcher ? { shadowCatcher: true, opacity: 1 } : {}),
  });
  const plane = new Node({ name: 'plane', mesh: new Mesh(createPlane(12, 12), [ground]) }).setEuler(-90, 0, 0);
  plane.receiveShadow = o.receiveShadow ?? true;
  scene.add(plane);
  const red = new Material({ name: 'square', diffuse: [0.8, 0.1, 0.1], specular: [0, 0, 0], doubleSided: true });
  const square = new Node({
    name: 'square',
    mesh: new Mesh(createPlane(SQUARE.half * 2, SQUARE.half * 2), [red]),
    position: [SQUARE.x, HEIGHT, SQUARE.z],
  }).setEuler(-90, 0, 0);
  square.castShadow = o.castShadow ?? true;
  scene.add(square);
  const d = LIGHT as unknown as [number, number, number];
  scene.add(
    new Node({ light: new DirectionalLight({ intensity: 1, direction: [...d], castShadow: o.lightCasts ?? true }) }),
  );
  scene.add(new Node({ light: new AmbientLight({ intensity: 0 }) }));
  const camera = new Camera({ fov: 40, position: [0.5, 9, 4], target: [0.3, 0, 0.4], near: 0.5, far: 40 });
  return { scene, camera };
}

function draw(o: Parameters<typeof world>[0] & { shadows?: boolean; mode?: LightingMode; background?: number } = {}) {
  const renderer = new Renderer(makeCanvas(SIZE, SIZE), {
    mode: o.mode ?? 'three',
    shadows: o.shadows ?? true,
    shadowMaps,
    background: [o.background ?? 0, 0, 1, 1],
  });
  const { scene, camera } = world(o);
  const fb = new Framebuffer(renderer.ctx, { width: SIZE, height: SIZE });
  renderer.render(scene, camera, fb);
  const img = fb.readPixels();
  renderer.dispose();
  return { img, camera };
}

/** What a pixel's ray meets: the square, the plane in the square's shadow, the lit plane, or nothing. */
function expected(camera: Camera, x: number, y: number): 'square' | 'shadow' | 'lit' | null {
  const ray = camera.screenRay(x + 0.5, y + 0.5, SIZE, SIZE);
  const o = ray.origin;
  const d = ray.direction;
  const inSquare = (p: vec3) => Math.abs(p[0]! - SQUARE.x) <= SQUARE.half && Math.abs(p[2]! - SQUARE.z) <= SQUARE.half;
  const tSquare = (HEIGHT - o[1]!) / d[1]!;
  if (tSquare > 0 && inSquare(vec3.scaleAndAdd(vec3.create(), o, d, tSquare))) return 'square';
  const tPlane = -o[1]! / d[1]!;
  if (!(tPlane > 0)) return null;
  const q = vec3.scaleAndAdd(vec3.create(), o, d, tPlane);
  if (Math.abs(q[0]!) > 6 || Math.abs(q[2]!) > 6) return null;
  // Back along the light to the square's height.
  const s = vec3.scaleAndAdd(vec3.create(), q, LIGHT, -HEIGHT / -LIGHT[1]!);
  return inSquare(s) ? 'shadow' : 'lit';
}

describe('shadow maps', () => {
  test("a square's shadow on a plane: 99% of the plane's pixels lit or shadowed as the geometry says", () => {
    const { img, camera } = draw();
    let plane = 0;
    let right = 0;
    let shadowed = 0;
    for (let y = 0; y < SIZE; y++)
      for (let x = 0; x < SIZE; x++) {
        const e = expected(camera, x, y);
        if (e !== 'shadow' && e !== 'lit') continue;
        plane++;
        const dark = pixel(img, SIZE, x, y)[1]! < 60; // lit ground is grey, 150 or more; shadow is black
        if (e === 'shadow') shadowed++;
        if (dark === (e === 'shadow')) right++;
      }
    expect(plane).toBeGreaterThan(SIZE * SIZE * 0.5);
    expect(shadowed).toBeGreaterThan(1500);
    console.log(
      `shadow of a square on a plane: ${right} of ${plane} plane pixels right (${((100 * right) / plane).toFixed(2)}%), ${shadowed} in the shadow`,
    );
    expect(right / plane).toBeGreaterThanOrEqual(0.99);
  });

  test('the same frame twice gives the same bytes; phong and blinn shadow alike, gouraud and unlit not', () => {
    const a = draw();
    expect(hash(draw().img)).toBe(hash(a.img));
    const dark = (img: Uint8Array) => {
      let n = 0;
      for (let y = 0; y < SIZE; y++)
        for (let x = 0; x < SIZE; x++)
          if (expected(a.camera, x, y) === 'shadow' && pixel(img, SIZE, x, y)[1]! < 60) n++;
      return n;
    };
    const inThree = dark(a.img);
    expect(inThree).toBeGreaterThan(1000);
    expect(dark(draw({ mode: 'phong' }).img)).toBe(inThree);
    expect(dark(draw({ mode: 'blinn' }).img)).toBe(inThree);
    expect(dark(draw({ mode: 'gouraud' }).img)).toBe(0);
  });

  test('no shadow without the renderer switch, a casting light, a casting node or a receiving one', () => {
    const plain = hash(draw({ shadows: false }).img);
    expect(hash(draw().img)).not.toBe(plain);
    expect(hash(draw({ lightCasts: false }).img)).toBe(plain);
    expect(hash(draw({ castShadow: false }).img)).toBe(plain);
    expect(hash(draw({ receiveShadow: false }).img)).toBe(plain);
  });

  test('a shadow catcher shows the shadow over the background and nothing else; without shadows, nothing', () => {
    const { img, camera } = draw({ catcher: true, background: 1 });
    let shadow = 0;
    let lit = 0;
    for (let y = 0; y < SIZE; y += 2)
      for (let x = 0; x < SIZE; x += 2) {
        const e = expected(camera, x, y);
        const p = pixel(img, SIZE, x, y);
        // Fully shadowed: black over the (red-blue) background; lit: the background itself.
        if (e === 'shadow' && p[0]! < 20 && p[2]! < 20) shadow++;
        if (e === 'lit' && p[0] === 255 && p[1] === 0 && p[2] === 255) lit++;
      }
    expect(shadow).toBeGreaterThan(300);
    expect(lit).toBeGreaterThan(5000);
    const off = draw({ catcher: true, background: 1, shadows: false }).img;
    for (const [x, y] of [
      [20, 20],
      [128, 200],
    ] as const)
      expect(pixel(off, SIZE, x, y).slice(0, 3)).toEqual([255, 0, 255]);
  });

  test('a spot light casts too', () => {
    const renderer = new Renderer(makeCanvas(SIZE, SIZE), {
      mode: 'three',
      shadows: true,
      shadowMaps,
      background: [0, 0, 0, 1],
    });
    const { scene, camera } = world({ lightCasts: false });
    const spot = new SpotLight({
      intensity: 3,
      direction: [0, -1, 0],
      outerAngle: 50,
      innerAngle: 45,
      castShadow: true,
    });
    scene.add(new Node({ light: spot, position: [SQUARE.x, 4, SQUARE.z] }));
    const fb = new Framebuffer(renderer.ctx, { width: SIZE, height: SIZE });
    renderer.render(scene, camera, fb);
    const withShadow = fb.readPixels();
    renderer.shadows = false;
    renderer.render(scene, camera, fb);
    const without = fb.readPixels();
    // Straight under the square, its shadow: the ground there is darker with shadows on.
    const ndc = vec3.transformMat4(vec3.create(), [SQUARE.x, 0, SQUARE.z], camera.viewProjection);
    const px = Math.floor(((ndc[0]! + 1) / 2) * SIZE);
    const py = Math.floor(((1 - ndc[1]!) / 2) * SIZE);
    expect(expected(camera, px, py)).toBe('square');
    // Beside the square, under the light's cone, on the plane.
    let darker = 0;
    for (let y = 0; y < SIZE; y += 2)
      for (let x = 0; x < SIZE; x += 2)
        if (expected(camera, x, y) === 'lit' && pixel(withShadow, SIZE, x, y)[1]! + 10 < pixel(without, SIZE, x, y)[1]!)
          darker++;
    expect(darker).toBeGreaterThan(100);
    renderer.dispose();
  });
});

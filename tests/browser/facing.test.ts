import { describe, expect, test } from 'vitest';
import { vec3 } from 'gl-matrix';
import {
  Camera,
  DirectionalLight,
  Framebuffer,
  Material,
  Mesh,
  Node,
  PointLight,
  Renderer,
  Scene,
  createSphere,
} from 'valo';
import { hash, makeCanvas } from '../gl/helpers';

/**
 * Dense spheres (9,216 triangles each): plain, mirrored, transparent, far away (most of its
 * triangles cover no pixel centre), half off screen, and one the eye sits inside, so that
 * some of its corners are behind the eye.
 */
function denseScene() {
  const scene = new Scene();
  const ball = createSphere(1, 96, 48);
  const red = new Material({ name: 'red', diffuse: [0.8, 0.2, 0.1], shininess: 40 });
  const blue = new Material({ name: 'blue', diffuse: [0.1, 0.3, 0.9] });
  const glass = new Material({ name: 'glass', diffuse: [0.2, 0.9, 0.4], opacity: 0.5 });
  // Two materials on one mesh: the culled ranges follow each submesh.
  const half = ball.indices.length / 2;
  const twoTone = new Mesh(
    ball,
    [red, blue],
    [
      { start: 0, count: half, materialIndex: 0 },
      { start: half, count: half, materialIndex: 1 },
    ],
  );
  scene.add(new Node({ name: 'plain', mesh: twoTone, position: [-1.4, 0, 0] }).setEuler(10, 20, 0));
  scene.add(
    new Node({ name: 'mirrored', mesh: new Mesh(ball, [blue]), position: [1.2, 0.3, -0.5], scale: [-0.8, 0.8, 0.8] }),
  );
  scene.add(
    new Node({ name: 'glass', mesh: new Mesh(ball, [glass]), position: [0, -0.2, 1.2], scale: [0.6, 0.6, 0.6] }),
  );
  scene.add(new Node({ name: 'far', mesh: new Mesh(ball, [red]), position: [0.4, 1.5, -30], scale: [0.5, 0.5, 0.5] }));
  scene.add(new Node({ name: 'edge', mesh: new Mesh(ball, [blue]), position: [4.1, -1.2, 0] }));
  scene.add(
    new Node({ name: 'around the eye', mesh: new Mesh(ball, [red]), position: [0, 1.2, 6.8], scale: [2, 2, 2] }),
  );
  scene.add(new Node({ light: new DirectionalLight({ intensity: 0.7 }) }).setEuler(-40, 30, 0));
  scene.add(new Node({ light: new PointLight({ intensity: 0.6 }), position: [2, 3, 4] }));
  return scene;
}

const views: [number, number, number][] = [
  [0, 1.5, 6],
  [4, 2, 4],
  [-5, -1, 3],
  [0.5, 6, 0.5],
];

function frames(options: { cpuCulling: boolean; antialias?: boolean; target?: boolean; samples?: number }) {
  const renderer = new Renderer(makeCanvas(160, 96), {
    cpuCulling: options.cpuCulling,
    antialias: options.antialias ?? false,
  });
  const scene = denseScene();
  const fb = options.target
    ? new Framebuffer(renderer.ctx, { width: 160, height: 96, samples: options.samples ?? 1 })
    : undefined;
  return views.map((position) => {
    const camera = new Camera({ fov: 50, position, target: [0, 0, 0], near: 0.05, far: 100 });
    renderer.render(scene, camera, fb);
    const pixels = fb ? fb.readPixels() : renderer.readPixels();
    return { image: hash(pixels), culled: renderer.stats.cpuCulled, drawn: renderer.stats.triangles };
  });
}

describe('culling on the CPU', () => {
  test('is on by itself where the device rasterises in software, as SwiftShader does here', () => {
    const renderer = new Renderer(makeCanvas(8, 8));
    expect(renderer.ctx.caps.renderer).toMatch(/swiftshader/i);
    expect(renderer.ctx.caps.softwareRasterizer).toBe(true);
    expect(renderer.cpuCulling).toBe(true);
    expect(new Renderer(makeCanvas(8, 8), { cpuCulling: false }).cpuCulling).toBe(false);
  });

  test('leaves out back faces and empty triangles and changes no pixel, on the canvas and in a framebuffer', () => {
    for (const target of [false, true]) {
      const whole = frames({ cpuCulling: false, target });
      const culled = frames({ cpuCulling: true, target });
      culled.forEach((f, i) => {
        expect(f.image, `view ${i}${target ? ' (framebuffer)' : ''}`).toBe(whole[i]!.image);
        expect(whole[i]!.culled).toBe(0);
        // At least the back half of every sphere in view goes.
        expect(f.culled).toBeGreaterThan(9216);
        expect(f.drawn).toBe(whole[i]!.drawn - f.culled);
      });
    }
  });

  test('far from the origin, where float32 rounds coarsely, it still changes no pixel', () => {
    // Centimetre scenes put models thousands of units out, where the GPU's products round by
    // more: the margin grows with the coordinates, and fewer triangles go.
    const shade = (cpuCulling: boolean, position: [number, number, number]) => {
      const renderer = new Renderer(makeCanvas(160, 96), { cpuCulling });
      const scene = new Scene();
      const far = new Node({ position: [2000, -300, 1500] });
      far.add(
        new Node({ mesh: new Mesh(createSphere(1, 96, 48), [new Material({ diffuse: [0.6, 0.6, 0.2] })]) }).setEuler(
          10,
          20,
          0,
        ),
      );
      far.add(
        new Node({
          mesh: new Mesh(createSphere(1, 96, 48), [new Material({ diffuse: [0.2, 0.5, 0.8] })]),
          position: [1.5, 0.4, -1],
          scale: [0.7, 1.3, 0.7],
        }),
      );
      scene.add(far);
      scene.add(new Node({ light: new DirectionalLight({ intensity: 0.8 }) }).setEuler(-40, 30, 0));
      const eye: [number, number, number] = [2000 + position[0], -300 + position[1], 1500 + position[2]];
      renderer.render(
        scene,
        new Camera({ fov: 50, position: eye, target: [2000.5, -300, 1499.6], near: 0.05, far: 100 }),
      );
      return { image: hash(renderer.readPixels()), culled: renderer.stats.cpuCulled };
    };
    for (const position of [
      [0, 1, 4],
      [3, 1, 2],
      [-2, 2, -3],
    ] as [number, number, number][]) {
      const whole = shade(false, position);
      const culled = shade(true, position);
      expect(culled.image).toBe(whole.image);
      expect(culled.culled).toBeGreaterThan(0);
    }
  });

  test('antialiased, it keeps triangles between pixel centres that cover a sample, and the picture', () => {
    const whole = frames({ cpuCulling: false, antialias: true });
    const culled = frames({ cpuCulling: true, antialias: true });
    const single = frames({ cpuCulling: true });
    // Two samples a pixel have no known positions: only back faces go.
    const backFaces = frames({ cpuCulling: true, target: true, samples: 2 });
    culled.forEach((f, i) => {
      // The standard 4× positions are SwiftShader's: bit for bit the frame drawn whole.
      expect(f.image, `view ${i}`).toBe(whole[i]!.image);
      // More than the back faces, fewer than with one sample a pixel, where what covers no
      // centre goes too.
      expect(f.culled).toBeGreaterThan(backFaces[i]!.culled);
      expect(f.culled).toBeLessThan(single[i]!.culled);
    });
  });

  test('the same view again uploads nothing; a new view uploads each culled mesh once', () => {
    const renderer = new Renderer(makeCanvas(160, 96), { cpuCulling: true });
    const scene = denseScene();
    const camera = new Camera({ fov: 50, position: views[0], target: [0, 0, 0], near: 0.05, far: 100 });
    renderer.render(scene, camera);
    renderer.render(scene, camera);
    expect(renderer.stats.bufferUploads).toBe(0);
    vec3.set(camera.position, 1, 1.5, 6);
    renderer.render(scene, camera);
    // One for each of the six culled meshes, and the frame's uniform block (the camera moved).
    expect(renderer.stats.bufferUploads).toBe(7);
  });

  test('copies merged into one draw are culled too, copy by copy, and change no pixel', () => {
    const shade = (cpuCulling: boolean, position: [number, number, number]) => {
      const renderer = new Renderer(makeCanvas(160, 96), { cpuCulling, mergeInstances: true });
      const scene = new Scene();
      const ball = createSphere(0.4, 24, 12);
      const material = new Material({ diffuse: [0.7, 0.5, 0.2] });
      for (let i = 0; i < 24; i++)
        scene.add(
          new Node({
            mesh: new Mesh(ball, [material]),
            position: [(i % 6) - 2.5, Math.floor(i / 6) - 1.5, -(i % 5) * 2],
          }).setEuler(i * 15, i * 7, 0),
        );
      scene.add(new Node({ light: new DirectionalLight({ intensity: 0.8 }) }).setEuler(-40, 30, 0));
      renderer.render(scene, new Camera({ fov: 50, position, target: [0, 0, -2], near: 0.1, far: 100 }));
      return { image: hash(renderer.readPixels()), culled: renderer.stats.cpuCulled, draws: renderer.stats.drawCalls };
    };
    for (const position of views) {
      const whole = shade(false, position);
      const culled = shade(true, position);
      expect(culled.draws).toBe(1);
      expect(culled.image).toBe(whole.image);
      expect(culled.culled).toBeGreaterThan(24 * 24 * 12 * 2 * 0.3);
    }
  });
});

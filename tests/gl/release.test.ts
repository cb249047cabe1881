import { describe, expect, test } from 'vitest';
import {
  Camera,
  DirectionalLight,
  Material,
  Mesh,
  Node,
  Renderer,
  Scene,
  TextureSource,
  createBox,
  createSphere,
} from 'valo';
import { countGLObjects, type GLObjectCounts } from '../gl-objects';
import { hash, makeSurface } from './helpers';

function checker(name: string): TextureSource {
  const data = new Uint8Array(16 * 16 * 4);
  for (let i = 0; i < 256; i++) data.set(((i >> 4) + i) % 2 ? [230, 200, 120, 255] : [40, 60, 90, 255], i * 4);
  return new TextureSource({ width: 16, height: 16, data }, { name });
}

/** Every cache the renderer keeps per geometry: twelve copies (instanced or merged), a mesh big enough to cull on the CPU, a map. */
function busyScene(): Scene {
  const scene = new Scene();
  const box = createBox(0.5, 0.5, 0.5);
  const mapped = new Material({ name: 'mapped', maps: { diffuse: checker('crate') } });
  for (let i = 0; i < 12; i++)
    scene.add(
      new Node({ mesh: new Mesh(box, [mapped]), position: [(i % 4) - 1.5, Math.floor(i / 4) - 1, 0] }).setEuler(
        i * 10,
        i * 20,
        0,
      ),
    );
  scene.add(
    new Node({
      mesh: new Mesh(createSphere(0.8, 64, 32), [new Material({ diffuse: [0.7, 0.3, 0.2] })]),
      position: [0, 0, -1.5],
    }),
  );
  scene.add(new Node({ light: new DirectionalLight() }).setEuler(-30, 20, 0));
  return scene;
}

const resources = (c: GLObjectCounts) => ({ buffers: c.buffers, textures: c.textures, vertexArrays: c.vertexArrays });

describe('resources follow the scene', () => {
  for (const mergeInstances of [true, false]) {
    test(`release() gives back every buffer, texture and vertex array a scene made (${mergeInstances ? 'merged' : 'instanced'} copies)`, () => {
      const canvas = makeSurface(96, 64);
      const counts = countGLObjects(canvas.getContext('webgl2', { antialias: false })!);
      // Culled on the CPU whatever the rasteriser (headless-gl's "ANGLE" is not named as software).
      const renderer = new Renderer(canvas, { mergeInstances, cpuCulling: true, antialias: false });
      const camera = new Camera({ position: [0, 0, 6], target: [0, 0, 0] });
      renderer.render(new Scene(), camera);
      const baseline = { bytes: renderer.gpuBytes(), objects: resources(counts()) };

      const scene = busyScene();
      renderer.render(scene, camera);
      const first = hash(renderer.readPixels());
      expect(renderer.stats.cpuCulled).toBeGreaterThan(0);
      renderer.wireframe = true;
      renderer.render(scene, camera);
      renderer.wireframe = false;
      const loaded = { bytes: renderer.gpuBytes(), objects: resources(counts()) };
      expect(loaded.bytes).toBeGreaterThan(baseline.bytes + 50_000);
      expect(loaded.objects.buffers).toBeGreaterThan(baseline.objects.buffers);
      expect(loaded.objects.textures).toBeGreaterThan(baseline.objects.textures);

      const freed = renderer.release(scene);
      expect(freed).toBe(loaded.bytes - baseline.bytes);
      // The renderer's own figure and the context's live objects agree: back to where they were.
      expect(renderer.gpuBytes()).toBe(baseline.bytes);
      expect(resources(counts())).toEqual(baseline.objects);

      // Drawn again, it is uploaded again, and the picture is the same.
      renderer.render(scene, camera);
      expect(hash(renderer.readPixels())).toBe(first);
      expect(renderer.gpuBytes()).toBeGreaterThan(baseline.bytes);
      renderer.dispose();
    });
  }

  test('a mesh, a geometry or a texture can be released alone; what is still drawn comes back', () => {
    const canvas = makeSurface(64, 64);
    const counts = countGLObjects(canvas.getContext('webgl2', { antialias: false })!);
    const renderer = new Renderer(canvas, { antialias: false });
    const camera = new Camera({ position: [0, 0, 4], target: [0, 0, 0] });
    const map = checker('alone');
    const mesh = new Mesh(createBox(1, 1, 1), [new Material({ maps: { diffuse: map } })]);
    const scene = new Scene();
    scene.add(new Node({ mesh }));
    scene.add(new Node({ light: new DirectionalLight() }).setEuler(-30, 20, 0));
    renderer.render(scene, camera);
    const picture = hash(renderer.readPixels());
    const full = { bytes: renderer.gpuBytes(), objects: resources(counts()) };
    expect(renderer.release(map)).toBeGreaterThan(16 * 16 * 4);
    expect(counts().textures).toBe(full.objects.textures - 1);
    expect(renderer.release(map)).toBe(0); // twice is harmless
    expect(renderer.release(mesh.geometry)).toBeGreaterThan(0);
    expect(counts().buffers).toBe(full.objects.buffers - 2);
    renderer.render(scene, camera);
    expect(hash(renderer.readPixels())).toBe(picture);
    expect({ bytes: renderer.gpuBytes(), objects: resources(counts()) }).toEqual(full);
    expect(renderer.release(mesh)).toBe(full.bytes - renderer.gpuBytes());
    renderer.dispose();
  });
});

import {
  AmbientLight,
  DirectionalLight,
  Material,
  Mesh,
  Node,
  PointLight,
  Scene,
  SpotLight,
  TextureSource,
  createBox,
  createPlane,
  createSphere,
} from 'valo';

/** A checker made in code, so the page needs no image files. */
function checker(size = 64, cells = 8): TextureSource {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const on = (Math.floor((x * cells) / size) + Math.floor((y * cells) / size)) % 2 === 0;
      data.set(on ? [235, 214, 170, 255] : [92, 64, 44, 255], (y * size + x) * 4);
    }
  return new TextureSource({ width: size, height: size, data }, { name: 'checker' });
}

/**
 * A small lit test scene in the spirit of the original engine's low-poly scenario: several
 * objects with their own materials, one mesh with two materials, a textured object, nested
 * transforms, and every kind of light.
 */
export function createDemoScene(): Scene {
  const scene = new Scene('demo');
  const plastic = new Material({ name: 'red plastic', diffuse: [0.7, 0.08, 0.05], specular: [0.9, 0.9, 0.9], shininess: 80 });
  const steel = new Material({ name: 'steel', diffuse: [0.35, 0.38, 0.42], specular: [1, 1, 1], shininess: 120 });
  const paint = new Material({ name: 'blue paint', diffuse: [0.08, 0.22, 0.6], shininess: 20 });
  const trim = new Material({ name: 'yellow trim', diffuse: [0.85, 0.6, 0.05], shininess: 40 });
  const wood = new Material({ name: 'checker', maps: { diffuse: checker() }, specular: [0.2, 0.2, 0.2], shininess: 10 });
  const floor = new Material({ name: 'floor', diffuse: [0.16, 0.17, 0.19], specular: [0.1, 0.1, 0.1], shininess: 8 });

  scene.add(new Node({ name: 'floor', mesh: new Mesh(createPlane(7, 4.5, 4), [floor], undefined, 'floor'), position: [0, -1, 0] }).setEuler(-90, 0, 0));
  scene.add(new Node({ name: 'sphere', mesh: new Mesh(createSphere(0.9, 48, 24), [plastic], undefined, 'sphere'), position: [-1.9, -0.1, 0] }));
  // One box, two materials: the first three faces painted, the rest trimmed.
  const box = createBox(1.4, 1.4, 1.4);
  const twoTone = new Mesh(box, [paint, trim], [
    { start: 0, count: 18, materialIndex: 0 },
    { start: 18, count: 18, materialIndex: 1 },
  ], 'two-material box');
  scene.add(new Node({ name: 'box', mesh: twoTone, position: [0.2, -0.3, -0.4] }).setEuler(0, 35, 0));
  // Nested transforms: a turned arm carrying a textured cube and a small steel ball.
  const arm = new Node({ name: 'arm', position: [2, -0.5, 0.6] }).setEuler(0, -25, 0);
  arm.add(new Node({ name: 'textured cube', mesh: new Mesh(createBox(1, 1, 1), [wood], undefined, 'cube'), position: [0, 0, 0] }).setEuler(0, 20, 0));
  arm.add(new Node({ name: 'ball', mesh: new Mesh(createSphere(0.35, 32, 16), [steel], undefined, 'ball'), position: [0, 0.85, 0] }));
  scene.add(arm);

  scene.add(new Node({ name: 'ambient', light: new AmbientLight({ intensity: 0.12 }) }));
  scene.add(new Node({ name: 'sun', light: new DirectionalLight({ intensity: 0.55, color: [1, 0.96, 0.9] }) }).setEuler(-50, -30, 0));
  scene.add(new Node({ name: 'key', light: new PointLight({ intensity: 0.9, attenuation: [1, 0.02, 0.01] }), position: [-2.5, 3, 3] }));
  scene.add(new Node({ name: 'spot', light: new SpotLight({ intensity: 0.8, color: [0.7, 0.8, 1], direction: [0, -1, 0], innerAngle: 18, outerAngle: 28 }), position: [2, 4, 0.6] }));
  return scene;
}

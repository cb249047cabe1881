// A small scene that uses every shadow member of .valo, built by valo's own code: a casting
// directional light and a casting spot light, a box that casts and receives, one that casts
// but receives none, one that receives but casts none, and a shadow catcher under them. The
// readers' contract test mutates it; the unit tests read it through both readers.
import { createBox } from '../../src/scene/primitives';
import { DirectionalLight, SpotLight } from '../../src/scene/light';
import { Material } from '../../src/scene/material';
import { Mesh } from '../../src/scene/mesh';
import { Node } from '../../src/scene/node';
import { Scene } from '../../src/scene/scene';
import { createShadowCatcher } from '../../src/scene/staging';

export function shadowScene(): Scene {
  const scene = new Scene('shadows.fbx');
  const box = new Mesh(createBox(1, 1, 1), [new Material({ name: 'box' })], undefined, 'box');
  const both = new Node({ name: 'casts and receives', mesh: box, position: [0, 0.5, 0] });
  const casts = new Node({ name: 'casts only', mesh: box, position: [2, 0.5, 0] });
  casts.receiveShadow = false;
  const receives = new Node({ name: 'receives only', mesh: box, position: [-2, 0.5, 0] });
  receives.castShadow = false;
  scene.add(both).add(casts).add(receives);
  scene.add(createShadowCatcher(scene.bounds()));
  const sun = new Node({
    name: 'sun',
    light: new DirectionalLight({ intensity: 2, direction: [0.3, -1, 0.2], castShadow: true }),
  });
  const spot = new Node({
    name: 'spot',
    light: new SpotLight({ intensity: 3, direction: [0, -1, 0], outerAngle: 40, innerAngle: 30, castShadow: true }),
    position: [0, 5, 0],
  });
  scene.add(sun).add(spot);
  return scene;
}

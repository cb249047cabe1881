import {
  AmbientLight,
  Camera,
  Material,
  Mesh,
  Node,
  OrbitControls,
  PointLight,
  Renderer,
  Scene,
  createBox,
  createSphere,
} from 'valo';

/** Draws a lit sphere and box into `canvas` with orbit controls. Call `stop()` to end it. */
export function embed(canvas: HTMLCanvasElement) {
  const renderer = new Renderer(canvas, { mode: 'phong' });
  const scene = new Scene();
  const red = new Material({ name: 'red', diffuse: [0.8, 0.15, 0.1], shininess: 60 });
  const blue = new Material({ name: 'blue', diffuse: [0.15, 0.3, 0.8] });
  scene.add(new Node({ name: 'ball', mesh: new Mesh(createSphere(1, 48, 24), [red]) }));
  scene.add(new Node({ name: 'crate', mesh: new Mesh(createBox(1, 1, 1), [blue]), position: [2, 0, 0] }));
  scene.add(new Node({ light: new PointLight({ intensity: 1.2 }), position: [3, 4, 5] }));
  scene.add(new Node({ light: new AmbientLight({ intensity: 0.1 }) }));

  const camera = new Camera({ fov: 45 });
  camera.fitToBounds(scene.bounds());
  const controls = new OrbitControls(camera, canvas);

  let frame = 0;
  const loop = () => {
    controls.update();
    renderer.render(scene, camera);
    frame = requestAnimationFrame(loop);
  };
  loop();
  return { renderer, scene, camera, stop: () => (cancelAnimationFrame(frame), controls.dispose()) };
}

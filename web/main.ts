import { Camera, FlyControls, LIGHTING_MODES, OrbitControls, Renderer, ValoError, type LightingMode } from 'valo';
import { createDemoScene } from './demo-scene';

const canvas = document.querySelector<HTMLCanvasElement>('#view')!;
const modeSelect = document.querySelector<HTMLSelectElement>('#mode')!;
const wireBox = document.querySelector<HTMLInputElement>('#wireframe')!;
const flyBox = document.querySelector<HTMLInputElement>('#fly')!;
const stats = document.querySelector<HTMLElement>('#stats')!;
const errorBox = document.querySelector<HTMLElement>('#error')!;
const params = new URLSearchParams(location.search);

function fail(e: unknown): void {
  document.body.dataset.state = 'error';
  errorBox.hidden = false;
  errorBox.textContent = e instanceof ValoError ? e.message : `Unexpected error: ${String(e)}`;
  console.error(e);
}

try {
  const renderer = new Renderer(canvas, { mode: (params.get('mode') as LightingMode) ?? 'phong', preserveDrawingBuffer: true });
  const scene = createDemoScene();
  const camera = new Camera({ fov: 45 });
  const home = () => camera.fitToBounds(scene.bounds(), { direction: [0.3, 0.5, 1], padding: 0.8 });
  home();
  const orbit = new OrbitControls(camera, canvas, { keyTarget: window });
  const fly = new FlyControls(camera, canvas, { keyTarget: window });
  fly.enabled = false;

  const setFly = (on: boolean) => {
    flyBox.checked = on;
    fly.enabled = on;
    orbit.enabled = !on;
    fly.speed = Math.max(camera.distance() * 0.5, 0.5);
  };
  if (LIGHTING_MODES.includes(renderer.mode)) modeSelect.value = renderer.mode;
  modeSelect.addEventListener('change', () => (renderer.mode = modeSelect.value as LightingMode));
  wireBox.addEventListener('change', () => (renderer.wireframe = wireBox.checked));
  flyBox.addEventListener('change', () => setFly(flyBox.checked));
  document.querySelector('#reset')!.addEventListener('click', () => home());
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.key === 'f' || e.key === 'F') setFly(!fly.enabled);
    if (e.key === 'r' || e.key === 'R') home();
  });

  const resize = () => {
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    renderer.setSize(canvas.clientWidth * dpr, canvas.clientHeight * dpr);
  };
  window.addEventListener('resize', resize);
  resize();

  let last = performance.now();
  let avg = 0;
  const frame = (now: number) => {
    const dt = Math.min((now - last) / 1000, 0.1);
    last = now;
    if (fly.enabled) fly.update(dt);
    else orbit.update();
    const t0 = performance.now();
    renderer.render(scene, camera);
    avg = avg * 0.9 + (performance.now() - t0) * 0.1;
    const s = renderer.stats;
    stats.textContent = `${avg.toFixed(1)} ms · ${s.drawCalls} draws · ${s.triangles.toLocaleString()} triangles · ${(renderer.gpuBytes() / 1024).toFixed(0)} KiB GPU`;
    document.body.dataset.state = 'ready';
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
} catch (e) {
  fail(e);
}

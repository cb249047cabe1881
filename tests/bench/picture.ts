// The bench's picture figure: each library drawing what a viewer shows, 4× multisampled and
// with the key light's shadows on the model and on the ground under it. valo: `antialias`,
// `shadows` (its 1024² map fitted to the frame, 3×3 PCF) and a shadow catcher. three.js:
// `antialias: true` and `shadowMap` (PCFShadowMap, a 1024² map whose camera a careful user
// fits to the model's bounding sphere), and a ShadowMaterial ground of the same size. The
// file's own lights cast nothing in either, so each draws one shadow map. three's renderer
// appears only in the bench.
import * as THREE from 'three';
import { CATCHER_DROP, Renderer, Scene, boundsCenter, boundsRadius, createShadowCatcher, shadowMaps } from 'valo';
import { loadFBX } from 'valo/fbx';
import {
  SUN,
  alternating,
  bytesOf,
  canvas,
  firstFrame,
  loadThreeGroup,
  median,
  threeFirstFrame,
  valoLitView,
  view,
  type BenchConfig,
  type SceneSpec,
} from './bench.ts';

/** Texels a side of both libraries' shadow maps (valo's SHADOW_MAP_SIZE). */
const MAP_SIZE = 1024;

export interface PictureFigures {
  /** Median frame time, antialiased and shadowed; with the fastest and slowest frame. */
  pictureMs: number;
  pictureMin: number;
  pictureMax: number;
}

interface Drawn {
  gl: WebGL2RenderingContext;
  frame: () => void;
  close: () => void;
}

async function valoPicture(bytes: ArrayBuffer, name: string, base: string, c: BenchConfig): Promise<Drawn> {
  const el = canvas(c);
  const renderer = new Renderer(el, { mode: 'phong', antialias: true, shadows: true, shadowMaps });
  const result = await loadFBX([{ name, data: bytes.slice(0) }], { baseUrl: base });
  result.scene.traverse((n) => {
    if (n.light && 'castShadow' in n.light) n.light.castShadow = false;
  });
  const scene = new Scene();
  scene.add(result.scene);
  const b = result.scene.bounds();
  const v = view(Array.from(boundsCenter(b)), boundsRadius(b), c.width / c.height);
  const camera = valoLitView(scene, v, true);
  scene.add(createShadowCatcher(b));
  await renderer.prepare(scene, camera);
  renderer.render(scene, camera);
  const gl = renderer.ctx.gl;
  await firstFrame(gl);
  return {
    gl,
    frame: () => renderer.render(scene, camera),
    close: () => {
      renderer.dispose();
      gl.getExtension('WEBGL_lose_context')?.loseContext();
      el.remove();
    },
  };
}

async function threePicture(bytes: ArrayBuffer, base: string, c: BenchConfig): Promise<Drawn> {
  const el = canvas(c);
  const group = await loadThreeGroup(bytes, base);
  const renderer = new THREE.WebGLRenderer({ canvas: el, antialias: true });
  renderer.setPixelRatio(1);
  renderer.setSize(c.width, c.height, false);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  group.traverse((o) => {
    if ((o as THREE.Light).isLight) o.castShadow = false;
    if ((o as THREE.Mesh).isMesh) o.castShadow = o.receiveShadow = true;
  });
  const scene = new THREE.Scene();
  scene.add(group);
  const box = new THREE.Box3().setFromObject(group);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const r = sphere.radius;
  // The ground: valo's catcher's plane, four radii across, a little under the model.
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(r * 4, r * 4), new THREE.ShadowMaterial({ opacity: 0.5 }));
  ground.rotation.x = -Math.PI / 2;
  ground.position.set(sphere.center.x, box.min.y - r * CATCHER_DROP, sphere.center.z);
  ground.receiveShadow = true;
  scene.add(ground);
  const v = view(sphere.center.toArray(), r, c.width / c.height);
  const { camera, gl } = await threeFirstFrame(renderer, scene, v, c, (sun) => {
    sun.castShadow = true;
    sun.shadow.mapSize.set(MAP_SIZE, MAP_SIZE);
    // From the key light's side, at the sphere's centre, its box just around the sphere.
    sun.position.copy(sphere.center).addScaledVector(SUN.clone().normalize(), r * 2);
    sun.target.position.copy(sphere.center);
    scene.add(sun.target);
    const s = sun.shadow.camera;
    s.left = s.bottom = -r;
    s.right = s.top = r;
    s.near = r * 0.5;
    s.far = r * 3.5;
    s.updateProjectionMatrix();
    sun.shadow.bias = -0.0005;
  });
  return {
    gl,
    frame: () => renderer.render(scene, camera),
    close: () => {
      renderer.dispose();
      renderer.forceContextLoss();
      el.remove();
    },
  };
}

/** Each scene drawn both ways, frames alternating over `rounds × frames` after the warm-up. */
async function run(specs: SceneSpec[], c: BenchConfig) {
  const scenes: { name: string; valo: PictureFigures; three: PictureFigures }[] = [];
  for (const s of specs) {
    const bytes = await bytesOf(s);
    const base = s.url ? new URL('.', new URL(s.url, location.href)).href : location.href;
    const file = s.url ? decodeURIComponent(s.url.split('/').pop()!) : `${s.name}.fbx`;
    const valo = await valoPicture(bytes, file, base, c);
    const three = await threePicture(bytes, base, c);
    try {
      const [vt = [], tt = []] = await alternating({ ...c, frames: c.frames * c.rounds }, [
        [valo.gl, valo.frame],
        [three.gl, three.frame],
      ]);
      const figures = (t: number[]) => ({
        pictureMs: median(t),
        pictureMin: Math.min(...t),
        pictureMax: Math.max(...t),
      });
      scenes.push({ name: s.name, valo: figures(vt), three: figures(tt) });
    } finally {
      valo.close();
      three.close();
    }
  }
  return { scenes };
}

(window as unknown as { benchPicture: { run: typeof run } }).benchPicture = { run };

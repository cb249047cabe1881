// Runs in the comparison page: one FBX file drawn by three.js (WebGLRenderer with
// FBXLoader's own materials) and by valo, with the same lights, the same camera, the same
// textures and no antialiasing, then the foreground pixels compared. three's renderer
// appears only here and in the bench, as the reference, never in valo's bundle.
import * as THREE from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import { TGALoader } from 'three/examples/jsm/loaders/TGALoader.js';
import { Camera, Renderer, VIEWER_LIGHTS, frameHome, isEmptyBounds, viewerLights, withViewerLights } from 'valo';
import { loadFBX } from 'valo/fbx';
import { noOutcome, type CompareJob, type CompareOutcome } from './outcome.ts';

/** valo's and three.js's background: magenta, which no corpus model is, so coverage is exact. */
const BACKGROUND = [1, 0, 1] as const;

function canvas(w: number, h: number): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = w;
  c.height = h;
  document.body.append(c);
  return c;
}

function read(gl: WebGL2RenderingContext, w: number, h: number): Uint8Array {
  const px = new Uint8Array(w * h * 4);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

function b64(px: Uint8Array): string {
  let s = '';
  for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
  return btoa(s);
}

/** A texture FBXLoader asks for, by lower-case base name. */
const baseName = (u: string) => (u.split('?')[0]!.split(/[\\/]/).pop() ?? '').toLowerCase();

/** valo's missing-texture checker as a PNG data URL, so three.js draws what valo draws. */
function checkerUrl(): string {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const g = c.getContext('2d')!;
  for (let y = 0; y < 64; y += 8)
    for (let x = 0; x < 64; x += 8) {
      g.fillStyle = ((x >> 3) + (y >> 3)) % 2 ? 'rgb(255,0,220)' : 'rgb(40,40,40)';
      g.fillRect(x, y, 8, 8);
    }
  return c.toDataURL('image/png');
}

async function drawThree(
  bytes: ArrayBuffer,
  folder: string,
  textures: Map<string, string | null>,
  camera: Camera,
  key: [number, number, number],
  w: number,
  h: number,
): Promise<Uint8Array> {
  const manager = new THREE.LoadingManager();
  const checker = checkerUrl();
  // Each texture from where valo found it, and valo's checker where it found none.
  manager.setURLModifier((url) => {
    if (url.startsWith('blob:') || url.startsWith('data:')) return url;
    const found = textures.get(baseName(url));
    return found === undefined ? url : (found ?? checker);
  });
  manager.addHandler(/\.tga$/i, new TGALoader(manager));
  const done = new Promise<void>((r) => {
    manager.onLoad = () => r();
    manager.onError = () => undefined;
  });
  manager.itemStart('fbx');
  const group = new FBXLoader(manager).parse(bytes, folder);
  manager.itemEnd('fbx');
  await done;
  const scene = new THREE.Scene();
  scene.add(group);
  // The viewer's two lights, in three.js's units: valo's are π times those (src/fbx/convert-lights.ts).
  scene.add(new THREE.AmbientLight(0xffffff, VIEWER_LIGHTS.ambient * Math.PI));
  const sun = new THREE.DirectionalLight(0xffffff, VIEWER_LIGHTS.key * Math.PI);
  sun.position.set(-key[0] * 10, -key[1] * 10, -key[2] * 10);
  scene.add(sun);
  const renderer = new THREE.WebGLRenderer({ canvas: canvas(w, h), antialias: false });
  renderer.setPixelRatio(1);
  renderer.setSize(w, h, false);
  renderer.setClearColor(new THREE.Color().setRGB(...BACKGROUND, THREE.SRGBColorSpace), 1);
  const cam = new THREE.PerspectiveCamera();
  cam.matrixAutoUpdate = false;
  cam.matrixWorldAutoUpdate = false;
  cam.matrixWorldInverse.fromArray(camera.viewMatrix);
  cam.matrixWorld.copy(cam.matrixWorldInverse).invert();
  cam.projectionMatrix.fromArray(camera.projectionMatrix);
  cam.projectionMatrixInverse.copy(cam.projectionMatrix).invert();
  renderer.render(scene, cam);
  const px = read(renderer.getContext() as WebGL2RenderingContext, w, h);
  renderer.dispose();
  renderer.forceContextLoss();
  return px;
}

export async function compare(job: CompareJob): Promise<CompareOutcome> {
  const { width: w, height: h } = job;
  const none = noOutcome();
  const bytes = await (await fetch(job.url)).arrayBuffer();
  const folder = job.url.slice(0, job.url.lastIndexOf('/') + 1);
  let result;
  try {
    result = await loadFBX({ name: baseName(job.url), data: bytes.slice(0) }, { baseUrl: folder, worker: false });
  } catch (e) {
    return { skipped: `valo: ${(e as Error).message}`, ...none };
  }
  const file = result.files[0]!;
  none.diagnostics = result.diagnostics.entries.map((d) => ({ code: d.code, message: d.message }));
  if (!file.triangles) return { skipped: 'no triangles', ...none, triangles: 0 };
  if (file.clips.some((c) => c.duration > 0)) return { skipped: 'animated', ...none, triangles: file.triangles };
  const textures = new Map<string, string | null>();
  for (const t of file.textures)
    if (t.status !== 'embedded') textures.set(baseName(t.name), t.status === 'resolved' ? (t.from ?? null) : null);

  const world = withViewerLights(result.scene);
  world.updateWorldMatrix();
  const bounds = result.scene.bounds();
  if (isEmptyBounds(bounds)) return { skipped: 'empty bounds', ...none, triangles: file.triangles };
  const camera = new Camera({});
  frameHome(camera, bounds, w / h);
  camera.update();
  const keyNode = viewerLights().key;
  keyNode.updateWorldMatrix();
  const k = keyNode.worldMatrix;
  // The key light's direction of travel: its node's -Z.
  const key: [number, number, number] = [-k[8]!, -k[9]!, -k[10]!];

  const el = canvas(w, h);
  const renderer = new Renderer(el, { mode: 'three', background: [...BACKGROUND, 1] });
  renderer.render(world, camera);
  const valo = read(renderer.ctx.gl, w, h);
  renderer.release(world);
  renderer.ctx.gl.getExtension('WEBGL_lose_context')?.loseContext();
  el.remove();

  let three: Uint8Array;
  try {
    three = await drawThree(bytes, folder, textures, camera, key, w, h);
  } catch (e) {
    for (const c of document.querySelectorAll('canvas')) c.remove();
    return { skipped: `three.js: ${(e as Error).message}`, ...none, triangles: file.triangles };
  }
  let foreground = 0;
  let within = 0;
  let coverageOnly = 0;
  let diff = 0;
  const bg = (p: Uint8Array, i: number) => p[i] === 255 && p[i + 1] === 0 && p[i + 2] === 255;
  for (let i = 0; i < valo.length; i += 4) {
    const a = bg(valo, i);
    const b = bg(three, i);
    if (a && b) continue;
    foreground++;
    if (a !== b) {
      coverageOnly++;
      continue;
    }
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(valo[i + c]! - three[i + c]!);
      diff += d / 3;
      worst = Math.max(worst, d);
    }
    if (worst <= job.tolerance) within++;
  }
  for (const c of document.querySelectorAll('canvas')) c.remove();
  return {
    skipped: null,
    foreground,
    within,
    coverageOnly,
    meanDiff: foreground ? diff / foreground : 0,
    missingTextures: file.textures.filter((t) => t.status === 'missing').length,
    triangles: file.triangles,
    diagnostics: none.diagnostics,
    ...(job.images ? { images: { three: b64(three), valo: b64(valo) } } : {}),
  };
}

(window as unknown as { compare: typeof compare }).compare = compare;
document.title = 'ready';

// Runs in the bench page: a clip playing, valo's AnimationPlayer against three.js's
// SkinnedMesh with an AnimationMixer, on the same FBX bytes and view, frames alternating.
// Each frame advances every copy by 1/30 s and draws; N copies each play at their own time.
import * as THREE from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import { clone as cloneSkinned } from 'three/examples/jsm/utils/SkeletonUtils.js';
import { AnimationPlayer, Node, Renderer, Scene, boundsCenter, boundsRadius } from 'valo';
import { loadFBX } from 'valo/fbx';
import {
  alternating,
  canvas,
  firstFrame,
  median,
  sync,
  threeFirstFrame,
  valoLitView,
  view,
  type BenchConfig,
} from './bench.ts';

export interface AnimationFigures {
  /** valo only: where the skins were deformed. */
  skinning?: 'gpu' | 'cpu';
  /** Median frame: every copy advanced, the scene drawn, the GPU finished. */
  frameMs: number;
  frameMin: number;
  frameMax: number;
  /** The longest main-thread task while the clip plays on requestAnimationFrame, as a page plays it. */
  longestTaskMs: number;
}

interface Playing {
  gl: WebGL2RenderingContext;
  /** Advances every copy by dt and draws (no wait for the GPU). */
  step: (dt: number) => void;
  close: () => void;
}

/** Copies in a row along X, `spacing` apart, centred. */
const offset = (i: number, n: number, spacing: number) => (i - (n - 1) / 2) * spacing;

async function playValo(
  bytes: ArrayBuffer,
  name: string,
  base: string,
  clip: string,
  copies: number,
  c: BenchConfig,
  skinning: 'gpu' | 'cpu',
): Promise<Playing> {
  const el = canvas(c);
  const renderer = new Renderer(el, { mode: 'phong', antialias: false, skinning });
  const loads = await Promise.all(
    Array.from({ length: copies }, () => loadFBX([{ name, data: bytes.slice(0) }], { baseUrl: base })),
  );
  const scene = new Scene();
  const b = loads[0]!.scene.bounds();
  const spacing = boundsRadius(b) * 1.2;
  const players = loads.map((r, i) => {
    const holder = new Node({ position: [offset(i, copies, spacing), 0, 0] });
    holder.add(r.scene);
    scene.add(holder);
    const p = new AnimationPlayer(r.scene, r.scene.clips).play(clip);
    p.time = i * 0.37;
    return p;
  });
  const v = view(Array.from(boundsCenter(b)), boundsRadius(b) * Math.max(1, copies * 0.6), c.width / c.height);
  const camera = valoLitView(scene, v);
  for (const p of players) p.apply();
  await renderer.prepare(scene, camera);
  renderer.render(scene, camera);
  await firstFrame(renderer.ctx.gl);
  return {
    gl: renderer.ctx.gl,
    step: (dt) => {
      for (const p of players) p.update(dt);
      renderer.render(scene, camera);
    },
    close: () => {
      renderer.ctx.gl.getExtension('WEBGL_lose_context')?.loseContext();
      el.remove();
    },
  };
}

async function playThree(
  bytes: ArrayBuffer,
  base: string,
  clip: string,
  copies: number,
  c: BenchConfig,
): Promise<Playing> {
  const el = canvas(c);
  const group = new FBXLoader().parse(bytes.slice(0), base);
  const renderer = new THREE.WebGLRenderer({ canvas: el, antialias: false });
  renderer.setPixelRatio(1);
  renderer.setSize(c.width, c.height, false);
  const scene = new THREE.Scene();
  const box = new THREE.Box3().setFromObject(group);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const spacing = sphere.radius * 1.2;
  const animation = group.animations.find((a) => a.name === clip) ?? group.animations[0]!;
  const mixers = Array.from({ length: copies }, (_, i) => {
    const o = i === 0 ? group : cloneSkinned(group);
    o.position.x += offset(i, copies, spacing);
    scene.add(o);
    const mixer = new THREE.AnimationMixer(o);
    mixer.clipAction(animation).play();
    mixer.setTime(i * 0.37);
    return mixer;
  });
  const v = view(sphere.center.toArray(), sphere.radius * Math.max(1, copies * 0.6), c.width / c.height);
  const { camera, gl } = await threeFirstFrame(renderer, scene, v, c);
  return {
    gl,
    step: (dt) => {
      for (const m of mixers) m.update(dt);
      renderer.render(scene, camera);
    },
    close: () => {
      renderer.dispose();
      renderer.forceContextLoss();
      el.remove();
    },
  };
}

/** The longest gap between heartbeats while `frames` frames play on requestAnimationFrame. */
async function longestTaskWhilePlaying(p: Playing, frames: number): Promise<number> {
  let last = performance.now();
  let longest = 0;
  const beat = setInterval(() => {
    const now = performance.now();
    longest = Math.max(longest, now - last);
    last = now;
  }, 1);
  await new Promise<void>((done) => {
    let n = 0;
    const tick = () => {
      p.step(1 / 30);
      if (++n >= frames) done();
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  clearInterval(beat);
  sync(p.gl);
  return longest;
}

/** valo and three.js playing `copies` of the file's clip: frame times alternating, then each one's longest task. */
async function playing(
  url: string,
  clip: string,
  copies: number,
  c: BenchConfig,
): Promise<{ valo: AnimationFigures; valoCpu: AnimationFigures; three: AnimationFigures }> {
  const res = await fetch(url);
  const bytes = await res.arrayBuffer();
  const base = new URL('.', new URL(url, location.href)).href;
  const name = decodeURIComponent(url.split('/').pop()!);
  // Both of valo's skinning paths, the vertex shader's and the CPU's, against three.js.
  const valo = await playValo(bytes, name, base, clip, copies, c, 'gpu');
  const valoCpu = await playValo(bytes, name, base, clip, copies, c, 'cpu');
  const three = await playThree(bytes, base, clip, copies, c);
  try {
    const [vt = [], ct = [], tt = []] = await alternating(c, [
      [valo.gl, () => valo.step(1 / 30)],
      [valoCpu.gl, () => valoCpu.step(1 / 30)],
      [three.gl, () => three.step(1 / 30)],
    ]);
    const fig = (t: number[]) => ({ frameMs: median(t), frameMin: Math.min(...t), frameMax: Math.max(...t) });
    const longV = await longestTaskWhilePlaying(valo, 30);
    const longC = await longestTaskWhilePlaying(valoCpu, 30);
    const longT = await longestTaskWhilePlaying(three, 30);
    return {
      valo: { ...fig(vt), longestTaskMs: longV, skinning: 'gpu' },
      valoCpu: { ...fig(ct), longestTaskMs: longC, skinning: 'cpu' },
      three: { ...fig(tt), longestTaskMs: longT },
    };
  } finally {
    valo.close();
    valoCpu.close();
    three.close();
  }
}

(window as unknown as { benchAnimation: { playing: typeof playing } }).benchAnimation = { playing };

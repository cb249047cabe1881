// Runs in the bench page: valo and three.js on the same FBX bytes, alternating, in one
// Chromium. three's full renderer appears only here, never in valo's bundle.
import { vec3 } from 'gl-matrix';
import * as THREE from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
import { TGALoader } from 'three/examples/jsm/loaders/TGALoader.js';
import {
  Buffer,
  Camera,
  DirectionalLight,
  GLContext,
  Node,
  PointLight,
  Program,
  Renderer,
  Scene,
  VertexArray,
  boundsCenter,
  boundsRadius,
} from 'valo';
import { loadFBX } from 'valo/fbx';
import { StagePipeline, generateDomain, linkProgram } from 'valo/stages';

export interface Figures {
  frameMs: number;
  frameMin: number;
  frameMax: number;
  /** Frame time while the camera turns 2° about the target each frame, so nothing carries over from the last view. */
  orbitMs: number;
  loadMs: number;
  gpuBytes: number;
  /** valo's GPU bytes with `compressTextures` (colour maps as S3TC, lossy), the rest as above (valo only). */
  gpuBytesCompressed?: number;
  drawCalls: number;
  stateChanges: number;
  longestTaskMs: number;
  floorMs?: number;
}

export interface BenchConfig {
  frames: number;
  warmup: number;
  rounds: number;
  width: number;
  height: number;
}

export const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/** GL calls that change state, counted the same way for both renderers during one frame. */
const STATE_CALLS = [
  'useProgram',
  'bindVertexArray',
  'bindBuffer',
  'bindBufferBase',
  'bindBufferRange',
  'bindTexture',
  'activeTexture',
  'bindFramebuffer',
  'bindRenderbuffer',
  'enable',
  'disable',
  'blendFunc',
  'blendFuncSeparate',
  'blendEquation',
  'blendEquationSeparate',
  'depthFunc',
  'depthMask',
  'colorMask',
  'cullFace',
  'frontFace',
  'viewport',
  'scissor',
  'stencilFunc',
  'stencilOp',
  'stencilMask',
  'polygonOffset',
  'pixelStorei',
  'uniform1f',
  'uniform2f',
  'uniform3f',
  'uniform4f',
  'uniform1i',
  'uniform1fv',
  'uniform2fv',
  'uniform3fv',
  'uniform4fv',
  'uniform1iv',
  'uniform1ui',
  'uniformMatrix3fv',
  'uniformMatrix4fv',
  'vertexAttribPointer',
  'enableVertexAttribArray',
  'disableVertexAttribArray',
  'bufferSubData',
];

function countCalls(gl: WebGL2RenderingContext, run: () => void): { draws: number; state: number } {
  const g = gl as unknown as Record<string, (...a: unknown[]) => unknown>;
  let state = 0;
  let draws = 0;
  const saved = new Map<string, (...a: unknown[]) => unknown>();
  for (const name of [...STATE_CALLS, 'drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
    const orig = g[name];
    if (typeof orig !== 'function') continue;
    saved.set(name, orig);
    const isDraw = name.startsWith('draw');
    g[name] = function (this: unknown, ...args: unknown[]) {
      if (isDraw) draws++;
      else state++;
      return orig.apply(gl, args);
    };
  }
  try {
    run();
  } finally {
    for (const [name, orig] of saved) g[name] = orig;
  }
  return { draws, state };
}

/**
 * The longest stretch the main thread was busy: the largest gap between heartbeat ticks,
 * including the stretch still running when measuring stops (a synchronous parse never
 * yields, so the Long Tasks API would report it only later).
 */
export function longTasks(): { stop: () => number } {
  let last = performance.now();
  let longest = 0;
  const timer = setInterval(() => {
    const now = performance.now();
    longest = Math.max(longest, now - last);
    last = now;
  }, 1);
  return {
    stop: () => {
      clearInterval(timer);
      return Math.max(longest, performance.now() - last);
    },
  };
}

export function canvas(c: BenchConfig): HTMLCanvasElement {
  const el = document.createElement('canvas');
  el.width = c.width;
  el.height = c.height;
  // Both libraries' canvases stay while their frames alternate.
  document.body.appendChild(el);
  return el;
}

/** The same view for both: along (0.6, 0.45, 1) at the scene's bounding sphere, 45° vertical. */
export function view(center: number[], radius: number, aspect: number) {
  const dir = [0.6, 0.45, 1];
  const len = Math.hypot(...dir);
  const dist =
    (radius * 1.05) / Math.sin(Math.min((45 * Math.PI) / 360, Math.atan(Math.tan((45 * Math.PI) / 360) * aspect)));
  const eye = center.map((c, i) => c + (dir[i]! / len) * dist);
  return { eye, target: center, near: Math.max(dist - radius * 2, radius * 0.01), far: dist + radius * 4 };
}

export function sync(gl: WebGL2RenderingContext): void {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

/**
 * Waits for the first frame to complete without blocking the page: a fence, polled between
 * tasks. A readPixels here would hold the main thread while the GPU process compiles each
 * program on its first draw, which no page that only shows the frame has to wait for.
 */
export async function firstFrame(gl: WebGL2RenderingContext): Promise<void> {
  const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.flush();
  while (fence && gl.getSyncParameter(fence, gl.SYNC_STATUS) !== gl.SIGNALED && !gl.isContextLost())
    await new Promise((r) => setTimeout(r, 1));
  if (fence) gl.deleteSync(fence);
  sync(gl);
}

/** Frames of several draws in turn, one of each per round, each synchronised on its own context: each gets its own times. */
export async function alternating(
  c: BenchConfig,
  draws: [WebGL2RenderingContext, (frame: number) => void][],
): Promise<number[][]> {
  for (let i = 0; i < c.warmup; i++) {
    for (const [gl, draw] of draws) {
      draw(i);
      sync(gl);
    }
  }
  const out = draws.map((): number[] => []);
  // Each round takes the next of all the orders, so each draw follows each other one as
  // often: a switch of context costs the draw after it. Turning one order instead put
  // valo after three.js twice as often as the bare loop.
  const orders = permutations(draws.map((_, k) => k));
  for (let i = 0; i < c.frames; i++) {
    for (const k of orders[i % orders.length]!) {
      const [gl, draw] = draws[k]!;
      const t = performance.now();
      draw(c.warmup + i);
      sync(gl);
      out[k]!.push(performance.now() - t);
    }
    // The page's turn comes after every round: the draw after it pays for compositing, and
    // over the orders each draw is first as often.
    await new Promise((r) => setTimeout(r, 0));
  }
  return out;
}

function permutations(xs: number[]): number[][] {
  if (xs.length <= 1) return [xs];
  return xs.flatMap((x, i) => permutations([...xs.slice(0, i), ...xs.slice(i + 1)]).map((rest) => [x, ...rest]));
}

/** The eye turned about the vertical through the target by 2° a frame. */
function orbitEye(eye: number[], target: number[], frame: number): [number, number, number] {
  const a = (frame * 2 * Math.PI) / 180;
  const dx = eye[0]! - target[0]!,
    dz = eye[2]! - target[2]!;
  return [target[0]! + dx * Math.cos(a) - dz * Math.sin(a), eye[1]!, target[2]! + dx * Math.sin(a) + dz * Math.cos(a)];
}

/** One library with a scene loaded and drawn once: what the rounds measure. */
interface Opened {
  gl: WebGL2RenderingContext;
  loadMs: number;
  longestTaskMs: number;
  /** The bench's view. */
  frame: () => void;
  /** The view turned by 2° a frame. */
  orbit: (frame: number) => void;
  /** A bare loop over valo's own draws (valo only). */
  floor?: () => void;
  counted: () => { draws: number; state: number };
  gpuBytes: () => number;
  gpuBytesCompressed?: () => number;
  close: () => void;
}

/** The bench's lights in a valo scene, and its camera for the view; `castShadow`: the key light casts. */
export function valoLitView(scene: Scene, v: ReturnType<typeof view>, castShadow = false): Camera {
  scene.add(new Node({ light: new DirectionalLight({ intensity: 0.8, castShadow }) }).setEuler(-45, 35, 0));
  scene.add(new Node({ light: new PointLight({ intensity: 0.6 }), position: v.eye as [number, number, number] }));
  return new Camera({
    fov: 45,
    position: v.eye as [number, number, number],
    target: v.target as [number, number, number],
    near: v.near,
    far: v.far,
  });
}

async function openValo(bytes: ArrayBuffer, name: string, base: string, c: BenchConfig): Promise<Opened> {
  const el = canvas(c);
  const tasks = longTasks();
  const t0 = performance.now();
  // The parse runs in a worker, so the page makes its context meanwhile: the Renderer is
  // created once the worker reports that it has the bytes.
  let early: Renderer | undefined;
  const make = () => (early ??= new Renderer(el, { mode: 'phong', antialias: false }));
  const result = await loadFBX([{ name, data: bytes.slice(0) }], { baseUrl: base, onProgress: () => void make() });
  const renderer = make();
  const scene = new Scene();
  scene.add(result.scene);
  const b = result.scene.bounds();
  const v = view(Array.from(boundsCenter(b)), boundsRadius(b), c.width / c.height);
  const camera = valoLitView(scene, v);
  const gl = renderer.ctx.gl;
  // Each library's own way of compiling a scene's programs without holding the page.
  await renderer.prepare(scene, camera);
  renderer.render(scene, camera);
  await firstFrame(gl);
  const loadMs = performance.now() - t0;
  const longestTaskMs = tasks.stop();
  // The floor: the same programs, vertex arrays and uniforms, drawn by a bare loop, for the
  // bench's view (the records of the first frame).
  const draws = renderer.drawList();
  const floorFrame = () => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, el.width, el.height);
    // The buffers valo clears (the stencil bit is a no-op on canvases without one).
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    let program: WebGLProgram | null = null;
    for (const d of draws) {
      // The bench scene draws with the mode shaders: plain programs.
      const p = d.program as Program;
      if (p.handle !== program) gl.useProgram((program = p.handle));
      gl.bindVertexArray(d.vertexArray);
      gl.uniform3fv(p.uniforms.get('uDiffuseColor')!.location, d.material.diffuse);
      const offset = d.start * (d.indexType === gl.UNSIGNED_INT ? 4 : 2);
      if (d.merged) {
        // Merged copies: vertices and matrices from the two float textures, every copy in one index buffer.
        const bind = (name: string, t: WebGLTexture | null) => {
          gl.activeTexture(gl.TEXTURE0 + p.samplers.get(name)!.unit);
          gl.bindTexture(gl.TEXTURE_2D, t);
        };
        bind('uMergedVertices', d.merged.vertices);
        bind('uMergedInstances', d.merged.instances);
        gl.uniform1i(p.uniforms.get('uMergedVertexCount')!.location, d.merged.vertexCount);
        gl.drawElements(gl.TRIANGLES, d.count, d.indexType, offset);
      }
      // Instanced draws bring their matrices in the vertex array's instance buffer.
      else if (d.instances) gl.drawElementsInstanced(gl.TRIANGLES, d.count, d.indexType, offset, d.instances.length);
      else {
        gl.uniformMatrix4fv(p.uniforms.get('uModel')!.location, false, d.node.worldMatrix);
        gl.uniformMatrix3fv(p.uniforms.get('uNormalMatrix')!.location, false, d.node.normalMatrix);
        gl.drawElements(gl.TRIANGLES, d.count, d.indexType, offset);
      }
    }
    renderer.ctx.state.reset(); // the bare loop went around the cache
  };
  return {
    gl,
    loadMs,
    longestTaskMs,
    frame: () => {
      vec3.copy(camera.position, v.eye as [number, number, number]);
      renderer.render(scene, camera);
    },
    orbit: (k) => {
      vec3.copy(camera.position, orbitEye(v.eye, v.target, k + 1));
      renderer.render(scene, camera);
    },
    floor: floorFrame,
    counted: () => {
      vec3.copy(camera.position, v.eye as [number, number, number]);
      return countCalls(gl, () => renderer.render(scene, camera));
    },
    gpuBytes: () => renderer.gpuBytes(),
    // A second renderer of the same scene and view with compressTextures, made after the
    // frames are timed: the memory figure of valo's lossy texture option.
    gpuBytesCompressed: () => {
      const other = canvas(c);
      const lean = new Renderer(other, { mode: 'phong', antialias: false, compressTextures: true });
      vec3.copy(camera.position, v.eye as [number, number, number]);
      lean.render(scene, camera);
      const n = lean.gpuBytes();
      lean.ctx.gl.getExtension('WEBGL_lose_context')?.loseContext();
      other.remove();
      return n;
    },
    close: () => {
      gl.getExtension('WEBGL_lose_context')?.loseContext();
      el.remove();
    },
  };
}

function threeBytes(scene: THREE.Object3D): number {
  const seen = new Set<unknown>();
  let n = 0;
  scene.traverse((o) => {
    const m = o as THREE.Mesh;
    if (!m.isMesh) return;
    const g = m.geometry;
    if (!seen.has(g)) {
      seen.add(g);
      for (const a of Object.values(g.attributes)) n += (a as THREE.BufferAttribute).array.byteLength;
      if (g.index) n += g.index.array.byteLength;
    }
    for (const mat of Array.isArray(m.material) ? m.material : [m.material]) {
      for (const t of Object.values(mat).filter((x): x is THREE.Texture => x instanceof THREE.Texture)) {
        if (seen.has(t)) continue;
        seen.add(t);
        const img = t.image as { width?: number; height?: number } | undefined;
        if (img?.width && img.height) n += Math.round((img.width * img.height * 4 * 4) / 3);
      }
    }
  });
  return n;
}

/** The bench's key light's direction towards the light, for three.js (valo's is its node's rotation). */
export const SUN = new THREE.Vector3(Math.sin((35 * Math.PI) / 180), 1, Math.cos((35 * Math.PI) / 180));

/**
 * The bench's lights and camera in a three.js scene, its programs compiled and its first
 * frame drawn; `shadow(sun)` sets up the key light's shadow first.
 */
export async function threeFirstFrame(
  renderer: THREE.WebGLRenderer,
  scene: THREE.Scene,
  v: ReturnType<typeof view>,
  c: BenchConfig,
  shadow?: (sun: THREE.DirectionalLight) => void,
): Promise<{ camera: THREE.PerspectiveCamera; gl: WebGL2RenderingContext }> {
  const sun = new THREE.DirectionalLight(0xffffff, 0.8);
  sun.position.copy(SUN);
  shadow?.(sun);
  scene.add(sun, new THREE.PointLight(0xffffff, 0.6, 0, 0));
  scene.children.at(-1)!.position.fromArray(v.eye);
  const camera = new THREE.PerspectiveCamera(45, c.width / c.height, v.near, v.far);
  camera.position.fromArray(v.eye);
  camera.lookAt(new THREE.Vector3().fromArray(v.target));
  const gl = renderer.getContext() as WebGL2RenderingContext;
  await renderer.compileAsync(scene, camera);
  renderer.render(scene, camera);
  await firstFrame(gl);
  return { camera, gl };
}

/** FBXLoader's scene of the bytes, with its textures loaded (TGA through three's own loader, as valo reads them). */
export async function loadThreeGroup(bytes: ArrayBuffer, base: string): Promise<THREE.Group> {
  const manager = new THREE.LoadingManager();
  // three.js draws TGA textures too (its own loader), as valo does: the same pixels to shade.
  manager.addHandler(/\.tga$/i, new TGALoader(manager));
  const done = new Promise<void>((r) => {
    manager.onLoad = () => r();
    manager.onError = () => undefined;
  });
  manager.itemStart('fbx');
  const group = new FBXLoader(manager).parse(bytes.slice(0), base);
  manager.itemEnd('fbx');
  await done; // textures too: the first complete frame
  return group;
}

async function openThree(bytes: ArrayBuffer, base: string, c: BenchConfig): Promise<Opened> {
  const el = canvas(c);
  const tasks = longTasks();
  const t0 = performance.now();
  const group = await loadThreeGroup(bytes, base);
  const renderer = new THREE.WebGLRenderer({ canvas: el, antialias: false });
  renderer.setPixelRatio(1);
  renderer.setSize(c.width, c.height, false);
  const scene = new THREE.Scene();
  scene.add(group);
  // valo turns Z-up files itself; give three the same orientation as valo's loader.
  const box = new THREE.Box3().setFromObject(group);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const v = view(sphere.center.toArray(), sphere.radius, c.width / c.height);
  const { camera, gl } = await threeFirstFrame(renderer, scene, v, c);
  const loadMs = performance.now() - t0;
  const longestTaskMs = tasks.stop();
  const target = new THREE.Vector3().fromArray(v.target);
  const at = (eye: number[]) => {
    camera.position.fromArray(eye);
    camera.lookAt(target);
  };
  return {
    gl,
    loadMs,
    longestTaskMs,
    frame: () => {
      at(v.eye);
      renderer.render(scene, camera);
    },
    orbit: (k) => {
      at(orbitEye(v.eye, v.target, k + 1));
      renderer.render(scene, camera);
    },
    counted: () => {
      at(v.eye);
      renderer.info.autoReset = true;
      return countCalls(gl, () => renderer.render(scene, camera));
    },
    gpuBytes: () => threeBytes(scene),
    close: () => {
      renderer.dispose();
      renderer.forceContextLoss();
      el.remove();
    },
  };
}

/**
 * One round: valo loads, then three.js; then their frames alternate (valo, the bare loop,
 * three.js, and again), both contexts live, so a busier moment of the machine lands on
 * both alike; then the orbit, alternating the same way.
 */
async function round(
  bytes: ArrayBuffer,
  file: string,
  base: string,
  c: BenchConfig,
  lastRound = true,
): Promise<{
  valo: Figures & { frames: number[]; orbitFrames: number[] };
  three: Figures & { frames: number[]; orbitFrames: number[] };
}> {
  const valo = await openValo(bytes, file, base, c);
  const three = await openThree(bytes, base, c);
  try {
    const [vt = [], ft = [], tt = []] = await alternating(c, [
      [valo.gl, valo.frame],
      [valo.gl, valo.floor!],
      [three.gl, three.frame],
    ]);
    const [vo = [], to = []] = await alternating(c, [
      [valo.gl, valo.orbit],
      [three.gl, three.orbit],
    ]);
    const figures = (o: Opened, times: number[], orbit: number[]) => {
      const counted = o.counted();
      return {
        frameMs: median(times),
        frameMin: Math.min(...times),
        frameMax: Math.max(...times),
        frames: times,
        orbitMs: median(orbit),
        orbitFrames: orbit,
        loadMs: o.loadMs,
        gpuBytes: o.gpuBytes(),
        drawCalls: counted.draws,
        stateChanges: counted.state,
        longestTaskMs: o.longestTaskMs,
      };
    };
    // The compressed figure is the same every round: the last one (what merge() reports) measures it.
    const compressed = lastRound ? { gpuBytesCompressed: valo.gpuBytesCompressed!() } : {};
    return { valo: { ...figures(valo, vt, vo), floorMs: median(ft), ...compressed }, three: figures(three, tt, to) };
  } finally {
    valo.close();
    three.close();
  }
}

export interface SceneSpec {
  name: string;
  url?: string;
  /** Bytes handed in by the runner (generated scenes). */
  base64?: string;
}

export async function bytesOf(s: SceneSpec): Promise<ArrayBuffer> {
  if (s.base64) return Uint8Array.from(atob(s.base64), (ch) => ch.charCodeAt(0)).buffer;
  const res = await fetch(s.url!);
  if (!res.ok) throw new Error(`${s.url}: ${res.status}`);
  return res.arrayBuffer();
}

/** Alternates valo and three.js per round; frame figures are medians over all rounds. */
async function run(specs: SceneSpec[], c: BenchConfig) {
  const scenes = [];
  // Each library loads once before anything is counted, so the page's one-time costs (its
  // code compiled on first use, the first worker and context) land on neither the first
  // scene nor one library alone. The smoke pass skips it.
  if (specs[0] && c.frames > 1) {
    const s = specs[0];
    const once = { ...c, frames: 1, warmup: 0 };
    const base = s.url ? new URL('.', new URL(s.url, location.href)).href : location.href;
    const bytes = await bytesOf(s);
    await round(bytes, s.url ? decodeURIComponent(s.url.split('/').pop()!) : `${s.name}.fbx`, base, once, false);
  }
  for (const s of specs) {
    const bytes = await bytesOf(s);
    const base = s.url ? new URL('.', new URL(s.url, location.href)).href : location.href;
    const file = s.url ? decodeURIComponent(s.url.split('/').pop()!) : `${s.name}.fbx`;
    const valo: (Figures & { frames: number[]; orbitFrames: number[] })[] = [];
    const three: (Figures & { frames: number[]; orbitFrames: number[] })[] = [];
    for (let r = 0; r < c.rounds; r++) {
      const out = await round(bytes, file, base, c, r === c.rounds - 1);
      valo.push(out.valo);
      three.push(out.three);
    }
    const merge = (runs: (Figures & { frames: number[]; orbitFrames: number[] })[]): Figures => {
      const all = runs.flatMap((x) => x.frames);
      const last = runs.at(-1)!;
      return {
        frameMs: median(all),
        frameMin: Math.min(...all),
        frameMax: Math.max(...all),
        orbitMs: median(runs.flatMap((x) => x.orbitFrames)),
        loadMs: median(runs.map((x) => x.loadMs)),
        gpuBytes: last.gpuBytes,
        drawCalls: last.drawCalls,
        stateChanges: last.stateChanges,
        longestTaskMs: Math.max(...runs.map((x) => x.longestTaskMs)),
        ...(last.floorMs !== undefined ? { floorMs: median(runs.map((x) => x.floorMs!)) } : {}),
        ...(last.gpuBytesCompressed !== undefined ? { gpuBytesCompressed: last.gpuBytesCompressed } : {}),
      };
    };
    scenes.push({ name: s.name, figures: merge(valo), three: merge(three) });
  }
  return { scenes };
}

export interface TessBenchConfig {
  patches: number;
  level: number;
  frames: number;
  warmup: number;
}

export interface TessFigure {
  trianglesPerFrame: number;
  ms: { median: number; min: number; max: number };
  trianglesPerSecond: number;
}

// The same work as valo-tess-bench on the desktop twin: N triangle patches, every level L,
// equal spacing; the evaluation shader interpolates the corners. Its points are moved out
// of the view, so no path pays for rasterising what it generated.
const TESS_FILES = (level: number) => [
  { name: 'bench.vert', source: 'in vec3 aPosition;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }\n' },
  {
    name: 'bench.tesc',
    source: `layout(vertices = 3) out;\nvoid main() {\n  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n  gl_TessLevelOuter[0] = ${level.toFixed(1)}; gl_TessLevelOuter[1] = ${level.toFixed(1)}; gl_TessLevelOuter[2] = ${level.toFixed(1)};\n  gl_TessLevelInner[0] = ${level.toFixed(1)};\n}\n`,
  },
  {
    name: 'bench.tese',
    source:
      'layout(triangles, equal_spacing, ccw) in;\nvoid main() {\n  vec4 p = gl_in[0].gl_Position * gl_TessCoord.x + gl_in[1].gl_Position * gl_TessCoord.y + gl_in[2].gl_Position * gl_TessCoord.z;\n  gl_Position = vec4(p.xy + 4.0, 0.0, 1.0);\n}\n',
  },
  { name: 'bench.frag', source: 'out vec4 o;\nvoid main() { o = vec4(1.0); }\n' },
];

function figure(triangles: number, ms: number[]): TessFigure {
  const m = median(ms);
  return {
    trianglesPerFrame: triangles,
    ms: { median: m, min: Math.min(...ms), max: Math.max(...ms) },
    trianglesPerSecond: triangles / (m / 1000),
  };
}

/**
 * Emulated tessellation throughput: the CPU generator alone (each patch's domain made
 * afresh, as for levels never seen before), and the whole transform-feedback path (control
 * pass, level read-back, domains, evaluation as a vertex shader), one frame at a time.
 */
async function tessellation(
  c: TessBenchConfig,
): Promise<{ cpu: TessFigure; transformFeedback: TessFigure; device: string }> {
  const L = c.level;
  const cpuMs: number[] = [];
  let cpuTriangles = 0;
  for (let f = 0; f < c.warmup + c.frames; f++) {
    const t0 = performance.now();
    let n = 0;
    for (let p = 0; p < c.patches; p++)
      n += generateDomain('triangles', 'equal_spacing', { outer: [L, L, L], inner: [L] }).primitives;
    if (f >= c.warmup) cpuMs.push(performance.now() - t0);
    cpuTriangles = n;
    await new Promise((r) => setTimeout(r, 0));
  }

  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const ctx = new GLContext(canvas);
  const gl = ctx.gl;
  const program = linkProgram(ctx, TESS_FILES(L));
  if (!(program instanceof StagePipeline)) throw new Error('tessellation is emulated on WebGL2');
  // Patches spread over the unit square, as the desktop bench lays them out.
  const side = Math.ceil(Math.sqrt(c.patches));
  const positions = new Float32Array(c.patches * 9);
  for (let p = 0; p < c.patches; p++) {
    const x = (p % side) / side,
      y = Math.floor(p / side) / side,
      s = 1 / side;
    positions.set([x, y, 0, x + s, y, 0, x, y + s, 0], p * 9);
  }
  const indices = Uint32Array.from({ length: c.patches * 3 }, (_, i) => i);
  const vertices = new Buffer(ctx, { kind: 'vertex', data: positions });
  const vao = new VertexArray(ctx, {
    layout: { stride: 12, attributes: [{ name: 'aPosition', size: 3, type: 'float', offset: 0 }] },
    vertices,
    locations: program.programs[0]!,
  });
  const pixel = new Uint8Array(4);
  const tfMs: number[] = [];
  for (let f = 0; f < c.warmup + c.frames; f++) {
    const t0 = performance.now();
    program.draw({ vertexArray: vao, vertexCount: c.patches * 3, indices, start: 0, count: indices.length });
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    if (f >= c.warmup) tfMs.push(performance.now() - t0);
    await new Promise((r) => setTimeout(r, 0));
  }
  const generated = program.lastDraw.generated;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const device = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
  ctx.dispose();
  return { cpu: figure(cpuTriangles, cpuMs), transformFeedback: figure(generated, tfMs), device };
}

(window as unknown as { bench: { run: typeof run; tessellation: typeof tessellation } }).bench = { run, tessellation };
document.title = 'valo bench ready';

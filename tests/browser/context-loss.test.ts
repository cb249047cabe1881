import { expect, test } from 'vitest';
import {
  AmbientLight,
  Camera,
  DirectionalLight,
  Framebuffer,
  Material,
  Mesh,
  Node,
  PointLight,
  Renderer,
  SpotLight,
  Scene,
  TextureSource,
  createSphere,
  createBox,
  encodeTexture,
} from 'valo';
import { STAGE_EXAMPLES, createProgram, stageFile } from 'valo/stages';
import { hash, makeCanvas } from '../gl/helpers';

/** Resolves in a task after the event, once its dispatch is over: Chrome ignores restoreContext() during it. */
function waitFor(target: EventTarget, type: string): Promise<void> {
  return new Promise((resolve) => target.addEventListener(type, () => setTimeout(resolve, 0), { once: true }));
}

/** Loses the context and has it back, each event's dispatch over. */
async function loseAndRestore(canvas: HTMLCanvasElement, gl: WebGL2RenderingContext): Promise<void> {
  const ext = gl.getExtension('WEBGL_lose_context')!;
  const lost = waitFor(canvas, 'webglcontextlost');
  ext.loseContext();
  await lost;
  const restored = waitFor(canvas, 'webglcontextrestored');
  ext.restoreContext();
  await restored;
}

test('after losing and restoring the context the next frame is byte-identical', async () => {
  const canvas = makeCanvas(80, 60);
  const renderer = new Renderer(canvas, { mode: 'phong' });
  const data = new Uint8Array(4 * 4 * 4).map((_, i) => (i % 4 === 3 ? 255 : (i * 37) % 256));
  const scene = new Scene();
  scene.add(
    new Node({
      mesh: new Mesh(createSphere(1, 24, 12), [
        new Material({ maps: { diffuse: new TextureSource({ width: 4, height: 4, data }) } }),
      ]),
    }),
  );
  scene.add(
    new Node({ mesh: new Mesh(createBox(), [new Material({ diffuse: [0.2, 0.6, 0.3] })]), position: [1.6, 0, 0] }),
  );
  // Copies merged into one draw, and a mesh culled on the CPU: their buffers and float textures come back too.
  const small = new Mesh(createBox(0.2, 0.2, 0.2), [new Material({ diffuse: [0.8, 0.7, 0.1] })]);
  for (let i = 0; i < 10; i++)
    scene.add(new Node({ mesh: small, position: [-1.8 + i * 0.4, -1, 0.5] }).setEuler(i * 9, i * 17, 0));
  scene.add(
    new Node({
      mesh: new Mesh(createSphere(0.5, 96, 48), [new Material({ diffuse: [0.3, 0.3, 0.9] })]),
      position: [-1.5, 0.8, 0],
    }),
  );
  scene.add(new Node({ light: new PointLight(), position: [2, 2, 3] }));
  scene.add(new Node({ light: new AmbientLight() }));
  const camera = new Camera({ position: [0, 0.5, 4.5], target: [0.5, 0, 0] });
  const offscreen = new Framebuffer(renderer.ctx, { width: 80, height: 60 });

  renderer.render(scene, camera);
  const before = renderer.readPixels();
  expect(renderer.stats.cpuCulled).toBeGreaterThan(4608);
  renderer.render(scene, camera, offscreen);
  const beforeOffscreen = offscreen.readPixels();

  const ext = renderer.ctx.gl.getExtension('WEBGL_lose_context')!;
  expect(ext).not.toBeNull();
  const lost = waitFor(canvas, 'webglcontextlost');
  ext.loseContext();
  await lost;
  expect(renderer.ctx.isLost).toBe(true);
  renderer.render(scene, camera); // ignored while lost, must not throw

  const restored = waitFor(canvas, 'webglcontextrestored');
  ext.restoreContext();
  await restored;
  expect(renderer.ctx.isLost).toBe(false);

  renderer.render(scene, camera);
  const after = renderer.readPixels();
  expect(after.length).toBe(before.length);
  expect(hash(after)).toBe(hash(before));
  renderer.render(scene, camera, offscreen);
  expect(hash(offscreen.readPixels())).toBe(hash(beforeOffscreen));
  expect(renderer.ctx.gl.getError()).toBe(renderer.ctx.gl.NO_ERROR);
});

test('emulated tessellation and geometry stages come back after a context loss, frame for frame', async () => {
  const canvas = makeCanvas(80, 60);
  const renderer = new Renderer(canvas, { mode: 'phong', createProgram });
  const scene = new Scene();
  scene.add(new Node({ mesh: new Mesh(createSphere(1, 12, 6), [new Material({ diffuse: [0.7, 0.3, 0.2] })]) }));
  scene.add(new Node({ light: new PointLight(), position: [2, 2, 3] }));
  const camera = new Camera({ position: [0, 0.5, 4.5], target: [0, 0, 0] });
  const shots: string[] = [];
  for (const example of STAGE_EXAMPLES.filter((e) => e.id === 'quad-patch' || e.id === 'explode')) {
    renderer.setStages(
      example.files.map((f) => ({ name: f.slice(f.lastIndexOf('/') + 1), source: stageFile(f).source })),
    );
    renderer.render(scene, camera);
    const before = hash(renderer.readPixels());
    await loseAndRestore(canvas, renderer.ctx.gl);
    renderer.render(scene, camera);
    expect(hash(renderer.readPixels()), example.id).toBe(before);
    expect(renderer.ctx.gl.getError()).toBe(renderer.ctx.gl.NO_ERROR);
    shots.push(before);
  }
  expect(shots[0]).not.toBe(shots[1]);
});

test('a context that comes back with fewer varyings gets programs made for it, and the same frame', async () => {
  const canvas = makeCanvas(80, 60);
  const renderer = new Renderer(canvas, { mode: 'phong' });
  const scene = new Scene();
  scene.add(
    new Node({
      mesh: new Mesh(createSphere(1, 24, 12), [
        new Material({ diffuse: [0.7, 0.3, 0.2], specular: [0.5, 0.5, 0.5], shininess: 30 }),
      ]),
    }),
  );
  // Two directional and two point lights: flat to the fragments in 18 rows of varyings.
  scene.add(new Node({ light: new DirectionalLight({ intensity: 0.6 }) }).setEuler(-40, 30, 0));
  scene.add(new Node({ light: new DirectionalLight({ intensity: 0.3, color: [0.6, 0.7, 1] }) }).setEuler(-10, -120, 0));
  scene.add(new Node({ light: new PointLight({ intensity: 0.8 }), position: [2, 2, 3] }));
  scene.add(new Node({ light: new PointLight({ intensity: 0.4, attenuation: [1, 0.2, 0.05] }), position: [-2, 1, 2] }));
  const camera = new Camera({ position: [0, 0.5, 4.5], target: [0, 0, 0] });
  const flat = () => renderer.drawList()[0]!.program.options.defines?.LIGHT_VARYINGS;
  renderer.render(scene, camera);
  const before = renderer.readPixels();
  expect(renderer.ctx.caps.maxVaryingVectors).toBeGreaterThanOrEqual(18);
  expect(flat()).toBe(true);

  const gl = renderer.ctx.gl;
  const getParameter = gl.getParameter.bind(gl);
  // The device that comes back offers WebGL2's least: 15 rows.
  gl.getParameter = ((p: number) => (p === gl.MAX_VARYING_VECTORS ? 15 : getParameter(p))) as typeof gl.getParameter;
  try {
    await loseAndRestore(canvas, gl);
    expect(renderer.ctx.caps.maxVaryingVectors).toBe(15);
    renderer.render(scene, camera);
    expect(flat()).toBe(false);
    expect(hash(renderer.readPixels())).toBe(hash(before));
    expect(gl.getError()).toBe(gl.NO_ERROR);
  } finally {
    gl.getParameter = getParameter;
  }
});

test('compressed colour maps come back from a lost context, and take less memory', async () => {
  const data = new Uint8Array(64 * 64 * 4).map((_, i) => (i % 4 === 3 ? 255 : (i * 13 + (i >> 8) * 7) % 256));
  const map = new TextureSource({ width: 64, height: 64, data });
  const scene = new Scene();
  scene.add(new Node({ mesh: new Mesh(createSphere(1, 24, 12), [new Material({ maps: { diffuse: map } })]) }));
  scene.add(new Node({ light: new PointLight(), position: [2, 2, 3] }));
  const camera = new Camera({ position: [0, 0.5, 3.5], target: [0, 0, 0] });
  const plain = new Renderer(makeCanvas(80, 60), { mode: 'phong' });
  plain.render(scene, camera);
  const canvas = makeCanvas(80, 60);
  const renderer = new Renderer(canvas, { mode: 'phong', compressTextures: true });
  renderer.render(scene, camera);
  // RGBA8 with mips is 21,845 bytes; BC1 with mips 2,744.
  expect(plain.gpuBytes() - renderer.gpuBytes()).toBe(21845 - 2744);
  const before = hash(renderer.readPixels());
  expect(before).not.toBe(hash(plain.readPixels()));
  await loseAndRestore(canvas, renderer.ctx.gl);
  renderer.render(scene, camera);
  expect(hash(renderer.readPixels())).toBe(before);
  expect(renderer.ctx.gl.getError()).toBe(renderer.ctx.gl.NO_ERROR);
});

test('prepare() encodes the colour maps a slice at a time; the first render then uploads those blocks', async () => {
  const n = 256;
  const data = new Uint8Array(n * n * 4).map((_, i) => (i % 4 === 3 ? 255 : (i * 29 + (i >> 10) * 3) % 256));
  const map = new TextureSource({ width: n, height: n, data });
  const scene = new Scene();
  scene.add(new Node({ mesh: new Mesh(createSphere(1, 24, 12), [new Material({ maps: { diffuse: map } })]) }));
  scene.add(new Node({ light: new PointLight(), position: [2, 2, 3] }));
  const camera = new Camera({ position: [0, 0.5, 3.5], target: [0, 0, 0] });
  const direct = new Renderer(makeCanvas(80, 60), { mode: 'phong', compressTextures: true });
  direct.render(scene, camera);
  // Read before any await: the canvas is cleared once the page composites it.
  const directFrame = hash(direct.readPixels());
  const prepared = new Renderer(makeCanvas(80, 60), { mode: 'phong', compressTextures: true });
  const encoded = (prepared as unknown as { resources: { encoded: WeakMap<TextureSource, unknown> } }).resources
    .encoded;
  await prepared.prepare(scene, camera);
  expect(encoded.has(map)).toBe(true);
  prepared.render(scene, camera);
  expect(encoded.has(map)).toBe(false); // handed to the texture
  expect(hash(prepared.readPixels())).toBe(directFrame);
  expect(prepared.gpuBytes()).toBe(direct.gpuBytes());
  // The render takes what prepare() left: other blocks put in their place show up.
  const marked = new Renderer(makeCanvas(80, 60), { mode: 'phong', compressTextures: true });
  await marked.prepare(scene, camera);
  const grey = new TextureSource({ width: n, height: n, data: new Uint8Array(n * n * 4).fill(128) });
  const markerBlocks = (await encodeTexture(marked.ctx.caps, grey.image, { colorSpace: 'srgb' }))!;
  (marked as unknown as { resources: { encoded: WeakMap<TextureSource, unknown> } }).resources.encoded.set(
    map,
    markerBlocks,
  );
  marked.render(scene, camera);
  expect(hash(marked.readPixels())).not.toBe(directFrame);
});

test('a context lost in the middle of prepare() ends, once it is back, in the scene prepare() was making', async () => {
  const build = () => {
    const scene = new Scene();
    const data = new Uint8Array(8 * 8 * 4).map((_, i) => (i % 4 === 3 ? 255 : (i * 53) % 256));
    scene.add(
      new Node({
        mesh: new Mesh(createSphere(1, 48, 24), [
          new Material({ maps: { diffuse: new TextureSource({ width: 8, height: 8, data }) } }),
        ]),
      }),
    );
    for (let i = 0; i < 9; i++)
      scene.add(
        new Node({
          mesh: new Mesh(createBox(0.3, 0.3, 0.3), [new Material({ diffuse: [0.3, 0.5, 0.8] })]),
          position: [-1.6 + i * 0.4, -1.1, 0.4],
        }),
      );
    scene.add(new Node({ light: new PointLight({ intensity: 1.1 }), position: [2, 3, 4] }));
    scene.add(new Node({ light: new SpotLight({ intensity: 0.8 }), position: [-2, 2, 3] }).setEuler(-20, -30, 0));
    return { scene, camera: new Camera({ position: [0, 0.5, 4], target: [0, 0, 0] }) };
  };
  const reference = (() => {
    const renderer = new Renderer(makeCanvas(80, 60), { compressTextures: true });
    const { scene, camera } = build();
    renderer.render(scene, camera);
    const img = hash(renderer.readPixels());
    renderer.dispose();
    return img;
  })();
  // Lost at once (programs compiling), after one turn (culling) and after two (maps encoding, programs checked).
  for (const turns of [0, 1, 2, 3]) {
    const canvas = makeCanvas(80, 60);
    const renderer = new Renderer(canvas, { compressTextures: true });
    const gl = canvas.getContext('webgl2')!;
    const { scene, camera } = build();
    const prepared = renderer.prepare(scene, camera);
    for (let t = 0; t < turns; t++) await new Promise((r) => setTimeout(r, 0));
    await loseAndRestore(canvas, gl);
    await prepared;
    renderer.render(scene, camera);
    expect(hash(renderer.readPixels()), `lost after ${turns} turns`).toBe(reference);
    renderer.dispose();
  }
});

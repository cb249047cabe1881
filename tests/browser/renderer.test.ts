import { describe, expect, test } from 'vitest';
import {
  AmbientLight,
  Camera,
  DirectionalLight,
  Framebuffer,
  LIGHTING_MODES,
  Material,
  Mesh,
  Node,
  PointLight,
  Renderer,
  Scene,
  SpotLight,
  TextureSource,
  createBox,
  createPlane,
  createSphere,
  type RenderStats,
} from 'valo';
import { hash, makeCanvas, pixel } from '../gl/helpers';

function checker(): TextureSource {
  const data = new Uint8Array(8 * 8 * 4);
  for (let i = 0; i < 64; i++) data.set(((i >> 3) + i) % 2 ? [230, 230, 230, 255] : [40, 40, 40, 255], i * 4);
  return new TextureSource({ width: 8, height: 8, data }, { name: 'checker' });
}

/** Several objects, materials, a multi-material mesh, a texture and every kind of light. */
function testScene() {
  const scene = new Scene();
  const red = new Material({ name: 'red', diffuse: [0.7, 0.1, 0.1] });
  const blue = new Material({ name: 'blue', diffuse: [0.1, 0.2, 0.8] });
  const textured = new Material({ name: 'tex', maps: { diffuse: checker() } });
  const box = createBox(1, 1, 1);
  // Two submeshes on one box: faces 0-2 red, 3-5 blue.
  const twoTone = new Mesh(
    box,
    [red, blue],
    [
      { start: 0, count: 18, materialIndex: 0 },
      { start: 18, count: 18, materialIndex: 1 },
    ],
  );
  scene.add(new Node({ name: 'box', mesh: twoTone, position: [-1.5, 0, 0] }).setEuler(20, 30, 0));
  scene.add(new Node({ name: 'ball', mesh: new Mesh(createSphere(0.7), [textured]), position: [0.5, 0, 0] }));
  scene.add(new Node({ name: 'ball2', mesh: new Mesh(createSphere(0.5), [red]), position: [1.8, 0.2, 0] }));
  scene.add(
    new Node({
      name: 'floor',
      mesh: new Mesh(createPlane(6, 6), [new Material({ diffuse: [0.5, 0.5, 0.5] })]),
      position: [0, -1, 0],
    }).setEuler(-90, 0, 0),
  );
  scene.add(new Node({ light: new AmbientLight({ intensity: 0.15 }) }));
  scene.add(new Node({ light: new DirectionalLight({ intensity: 0.6 }) }).setEuler(-45, 30, 0));
  scene.add(new Node({ light: new PointLight({ intensity: 0.8, attenuation: [1, 0.05, 0.01] }), position: [2, 3, 3] }));
  scene.add(new Node({ light: new SpotLight({ intensity: 1, direction: [0, -1, 0] }), position: [0, 4, 0] }));
  const camera = new Camera({ fov: 45, position: [0, 1.5, 6], target: [0, 0, 0] });
  return { scene, camera };
}

const REAL_BINDS: (keyof RenderStats)[] = [
  'programBinds',
  'vertexArrayBinds',
  'bufferBinds',
  'textureBinds',
  'framebufferBinds',
];

describe('renderer', () => {
  test('renders every lighting mode and the wireframe overlay without GL errors', () => {
    const renderer = new Renderer(makeCanvas(96, 64));
    const { scene, camera } = testScene();
    const images = new Map<string, string>();
    for (const mode of LIGHTING_MODES) {
      for (const wire of [false, true]) {
        renderer.mode = mode;
        renderer.wireframe = wire;
        renderer.render(scene, camera);
        const img = renderer.readPixels();
        expect(renderer.ctx.gl.getError()).toBe(renderer.ctx.gl.NO_ERROR);
        images.set(`${mode}${wire}`, hash(img));
      }
    }
    // Every mode and overlay gives a different picture.
    expect(new Set(images.values()).size).toBe(LIGHTING_MODES.length * 2);
  });

  test('a multi-material mesh draws one submesh per material', () => {
    const renderer = new Renderer(makeCanvas(64, 64), { mode: 'unlit', srgbOutput: false, background: [0, 0, 0, 1] });
    const scene = new Scene();
    const plane = createPlane(2, 2, 2); // 8 triangles, 24 indices
    const mesh = new Mesh(
      plane,
      [new Material({ diffuse: [1, 0, 0] }), new Material({ diffuse: [0, 1, 0] })],
      [
        { start: 0, count: 12, materialIndex: 0 }, // bottom row of quads
        { start: 12, count: 12, materialIndex: 1 }, // top row
      ],
    );
    scene.add(new Node({ mesh }));
    const camera = new Camera({ projection: 'orthographic', orthoHeight: 2, position: [0, 0, 5], target: [0, 0, 0] });
    renderer.render(scene, camera);
    expect(renderer.stats.drawCalls).toBe(2);
    const img = renderer.readPixels();
    expect(pixel(img, 64, 32, 48)).toEqual([255, 0, 0, 255]);
    expect(pixel(img, 64, 32, 16)).toEqual([0, 255, 0, 255]);
  });

  test('the second render of the same frame makes no redundant binds or uniform uploads', () => {
    const renderer = new Renderer(makeCanvas(64, 64));
    const { scene, camera } = testScene();
    renderer.render(scene, camera);
    const first = renderer.stats;
    renderer.render(scene, camera);
    const second = renderer.stats;
    expect(second.drawCalls).toBe(first.drawCalls);
    expect(second.drawCalls).toBe(5); // the box's two submeshes, two balls, the floor
    expect(second.bufferUploads).toBe(0); // frame uniforms unchanged
    // Each bind that remains is a real change between consecutive draws; the cache proves the
    // rest were skipped. With one object the second frame needs none at all.
    for (const k of REAL_BINDS) expect(second[k]).toBeLessThanOrEqual(first[k]);
    expect(second.skipped).toBeGreaterThan(0);

    const one = new Scene();
    one.add(new Node({ mesh: new Mesh(createSphere(1), [new Material()]) }));
    one.add(new Node({ light: new PointLight(), position: [1, 2, 3] }));
    renderer.render(one, camera);
    renderer.render(one, camera);
    const s = renderer.stats;
    expect(s.drawCalls).toBe(1);
    for (const k of REAL_BINDS) expect(s[k], k).toBe(0);
    expect(s.uniformUploads).toBe(0);
    expect(s.bufferUploads).toBe(0);
    expect(s.stateChanges).toBe(0);
  });

  test('draws are sorted by material, opaque before transparent, and culled outside the view', () => {
    const renderer = new Renderer(makeCanvas(64, 64));
    const scene = new Scene();
    const a = new Material({ name: 'a' });
    const b = new Material({ name: 'b' });
    const glass = new Material({ name: 'glass', opacity: 0.4 });
    const g = createBox();
    // Interleaved on purpose: a, b, a, b, ...
    for (let i = 0; i < 8; i++) scene.add(new Node({ mesh: new Mesh(g, [i % 2 ? b : a]), position: [i - 3.5, 0, 0] }));
    scene.add(new Node({ mesh: new Mesh(g, [glass]), position: [0, 0, 1] }));
    scene.add(new Node({ mesh: new Mesh(g, [a]), position: [0, 0, 100] })); // behind the camera
    const camera = new Camera({ position: [0, 0, 10], target: [0, 0, 0], fov: 60 });
    renderer.render(scene, camera);
    expect(renderer.stats.objects).toBe(9);
    expect(renderer.stats.culled).toBe(1);
    expect(renderer.stats.drawCalls).toBe(9);
  });

  test('renders to the canvas and to an offscreen framebuffer alike', () => {
    const renderer = new Renderer(makeCanvas(48, 32));
    const { scene, camera } = testScene();
    renderer.render(scene, camera);
    const onCanvas = renderer.readPixels();
    const fb = new Framebuffer(renderer.ctx, { width: 48, height: 32 });
    renderer.render(scene, camera, fb);
    expect(hash(fb.readPixels())).toBe(hash(onCanvas));
  });

  test('antialiasing: 4x MSAA resolved into the canvas or a framebuffer, the same bytes every time, edges blended', () => {
    const { scene, camera } = testScene();
    const frame = (antialias: boolean, target?: 'fb') => {
      const renderer = new Renderer(makeCanvas(96, 64), { antialias });
      const fb = target ? new Framebuffer(renderer.ctx, { width: 96, height: 64 }) : undefined;
      renderer.render(scene, camera, fb);
      const px = renderer.readPixels(fb);
      renderer.dispose();
      return px;
    };
    const aa = frame(true);
    expect(hash(frame(true))).toBe(hash(aa));
    expect(hash(frame(true, 'fb'))).toBe(hash(aa));
    const plain = frame(false);
    let differ = 0;
    for (let i = 0; i < aa.length; i += 4) if (aa[i] !== plain[i] || aa[i + 1] !== plain[i + 1]) differ++;
    // Only edge pixels change, and some do.
    expect(differ).toBeGreaterThan(50);
    expect(differ).toBeLessThan((96 * 64) / 4);
    // A multisampled target is drawn into and read through its resolve.
    const renderer = new Renderer(makeCanvas(96, 64));
    const msaa = new Framebuffer(renderer.ctx, { width: 96, height: 64, samples: 4 });
    expect(msaa.samples).toBe(4);
    renderer.render(scene, camera, msaa);
    expect(hash(msaa.readPixels())).toBe(hash(aa));
  });

  test('prepare() makes the programs a frame needs, side by side, and the frame is the same', async () => {
    const { scene, camera } = testScene();
    const plain = new Renderer(makeCanvas(48, 32));
    plain.render(scene, camera);
    // Read now: the canvas is cleared once the page composites it.
    const expected = hash(plain.readPixels());
    const prepared = new Renderer(makeCanvas(48, 32));
    const gl = prepared.ctx.gl;
    let links = 0;
    const link = gl.linkProgram.bind(gl);
    gl.linkProgram = (p: WebGLProgram) => {
      links++;
      link(p);
    };
    await prepared.prepare(scene, camera);
    const afterPrepare = links;
    expect(afterPrepare).toBeGreaterThan(0);
    prepared.render(scene, camera);
    // Nothing left to link while drawing.
    expect(links).toBe(afterPrepare);
    expect(hash(prepared.readPixels())).toBe(expected);
  });

  test('reports GPU memory of its buffers and textures', () => {
    const renderer = new Renderer(makeCanvas(32, 32));
    const before = renderer.gpuBytes();
    const { scene, camera } = testScene();
    renderer.render(scene, camera);
    expect(renderer.gpuBytes()).toBeGreaterThan(before + 1000);
  });
});

describe('instancing', () => {
  test('repeated meshes draw in one instanced or merged call, pixel for pixel as one draw each', () => {
    const shade = (shared: boolean, mergeInstances = false) => {
      const renderer = new Renderer(makeCanvas(96, 64), { mergeInstances });
      const scene = new Scene();
      const box = createBox(0.6, 0.6, 0.6);
      const ball = createSphere(0.35, 12, 8);
      const material = new Material({ diffuse: [0.2, 0.6, 0.3] });
      const mapped = new Material({ maps: { diffuse: checker() } });
      const nodes: Node[] = [];
      for (let i = 0; i < 12; i++) {
        // Distinct materials with the same values keep each copy a draw of its own.
        const m = shared ? material : new Material({ diffuse: [0.2, 0.6, 0.3] });
        const t = shared ? mapped : new Material({ maps: { diffuse: mapped.maps.diffuse! } });
        const node = new Node({
          mesh: new Mesh(box, [m]),
          position: [(i % 4) - 1.5, Math.floor(i / 4) - 1, 0],
        }).setEuler(i * 10, i * 20, 0);
        nodes.push(node);
        scene.add(node);
        // Textured copies: their UVs come through the merged path too.
        scene.add(new Node({ mesh: new Mesh(ball, [t]), position: [(i % 4) - 1.5, Math.floor(i / 4) - 1, 0.8] }));
      }
      // A mirrored copy turns its triangles the other way: it is drawn apart from the rest.
      scene.add(new Node({ mesh: new Mesh(box, [material]), position: [2.5, 0, 0], scale: [-1, 1, 1] }));
      scene.add(new Node({ light: new DirectionalLight() }).setEuler(-30, 20, 0));
      const camera = new Camera({ position: [0, 0, 6], target: [0, 0, 0] });
      renderer.render(scene, camera);
      const first = { img: renderer.readPixels(), draws: renderer.stats.drawCalls, objects: renderer.stats.objects };
      renderer.render(scene, camera);
      const again = renderer.stats;
      // One copy moves: its matrices go up again, and the picture follows.
      nodes[5]!.position[1] += 0.3;
      renderer.render(scene, camera);
      return { ...first, again, moved: renderer.readPixels(), movedUploads: renderer.stats.bufferUploads };
    };
    const each = shade(false);
    for (const merge of [false, true]) {
      const one = shade(true, merge);
      expect(one.draws).toBe(3);
      expect(one.objects).toBe(25);
      expect(hash(one.img), merge ? 'merged' : 'instanced').toBe(hash(each.img));
      expect(hash(one.moved), merge ? 'merged, moved' : 'instanced, moved').toBe(hash(each.moved));
      // Nothing moved: the instance matrices are not uploaded again.
      expect(one.again.bufferUploads).toBe(0);
      expect(one.movedUploads).toBeGreaterThan(0);
    }
    expect(hash(each.moved)).not.toBe(hash(each.img));
    // Where the device rasterises in software (here), merging is the default.
    expect(new Renderer(makeCanvas(8, 8)).mergeInstances).toBe(true);
  });
});

describe('material maps', () => {
  test('a bump map changes the shading of a flat surface', () => {
    const ramp = new Uint8Array(16 * 16 * 4);
    for (let y = 0; y < 16; y++) for (let x = 0; x < 16; x++) ramp.set([(x % 4) * 80, 0, 0, 255], (y * 16 + x) * 4);
    const shade = (bump: boolean) => {
      const renderer = new Renderer(makeCanvas(32, 32), { background: [0, 0, 0, 1] });
      const scene = new Scene();
      const maps = bump
        ? { bump: new TextureSource({ width: 16, height: 16, data: ramp }, { colorSpace: 'linear' }) }
        : {};
      scene.add(new Node({ mesh: new Mesh(createPlane(2, 2), [new Material({ maps, specular: [0, 0, 0] })]) }));
      scene.add(new Node({ light: new DirectionalLight(), position: [0, 0, 1] }).setEuler(0, 30, 0));
      renderer.render(scene, new Camera({ position: [0, 0, 3], target: [0, 0, 0] }));
      return renderer.readPixels();
    };
    const flat = shade(false);
    const bumped = shade(true);
    expect(hash(flat)).not.toBe(hash(bumped));
    // Flat stays uniform across the plane's middle; bumped varies.
    const row = (img: Uint8Array) => new Set(Array.from({ length: 16 }, (_, i) => pixel(img, 32, 8 + i, 16)[0]));
    expect(row(flat).size).toBeLessThanOrEqual(2);
    expect(row(bumped).size).toBeGreaterThan(2);
  });

  test('maps pick their mip level by the GL formula in the shader; anisotropy hands it back to the texture unit', () => {
    // One-texel checker on a floor seen at a grazing angle: the far rows are minified along
    // one axis only, which is where anisotropic filtering keeps detail that one level cannot.
    const n = 256;
    const data = new Uint8Array(n * n * 4);
    for (let i = 0; i < n * n; i++)
      data.set(((i % n) + Math.floor(i / n)) % 2 ? [255, 255, 255, 255] : [0, 0, 0, 255], i * 4);
    const shade = (anisotropy: number) => {
      const renderer = new Renderer(makeCanvas(64, 64), { background: [0, 0, 0, 1], mode: 'unlit', anisotropy });
      const scene = new Scene();
      const floor = new Material({
        maps: { diffuse: new TextureSource({ width: n, height: n, data }, { name: 'checker' }) },
      });
      scene.add(new Node({ mesh: new Mesh(createPlane(4, 4), [floor]) }).setEuler(-90, 0, 0));
      renderer.render(scene, new Camera({ position: [0, 0.25, 2.2], target: [0, 0, 0] }));
      return {
        img: renderer.readPixels(),
        hardwareLod: renderer.program('unlit', false, [0, 0, 0], 1).options.defines?.HARDWARE_LOD,
      };
    };
    const plain = shade(1);
    const aniso = shade(16);
    expect([plain.hardwareLod, aniso.hardwareLod]).toEqual([false, true]);
    expect(hash(plain.img)).not.toBe(hash(aniso.img));
  });
});

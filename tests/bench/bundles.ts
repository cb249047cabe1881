// Bundle sizes: small apps built by vite against the package's entry points (dist/, as an app
// that installed valo resolves them), each beside three.js's app for the same job.
import { mkdirSync, readdirSync, readFileSync, rmSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

export interface BundleFigure {
  app: string;
  files: number;
  bytes: number;
  gzip: number;
  /** Output files that hold FBXLoader's code. */
  fbxLoaderCopies: number;
}

const APPS: Record<string, string> = {
  'valo-box': `import { AmbientLight, Camera, DirectionalLight, Material, Mesh, Node, Renderer, Scene, createBox } from 'valo';
const canvas = document.querySelector('canvas');
const renderer = new Renderer(canvas);
const scene = new Scene();
scene.add(new Node({ mesh: new Mesh(createBox(1, 1, 1), [new Material({ diffuse: [0.8, 0.3, 0.2] })]) }));
scene.add(new Node({ light: new DirectionalLight({ intensity: 1 }) }));
scene.add(new Node({ light: new AmbientLight({ intensity: 0.1 }) }));
const camera = new Camera({ fov: 45 });
camera.fitToBounds(scene.bounds());
renderer.render(scene, camera);`,
  'three-box': `import { AmbientLight, BoxGeometry, DirectionalLight, Mesh, MeshPhongMaterial, PerspectiveCamera, Scene, WebGLRenderer } from 'three';
const canvas = document.querySelector('canvas');
const renderer = new WebGLRenderer({ canvas });
const scene = new Scene();
scene.add(new Mesh(new BoxGeometry(1, 1, 1), new MeshPhongMaterial({ color: 0xcc4c33 })));
scene.add(new DirectionalLight(0xffffff, 1));
scene.add(new AmbientLight(0xffffff, 0.1));
const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 100);
camera.position.set(2, 2, 3);
camera.lookAt(0, 0, 0);
renderer.render(scene, camera);`,
  'valo-fbx': `import { AmbientLight, Camera, DirectionalLight, Node, Renderer, Scene } from 'valo';
import { loadFBX } from 'valo/fbx';
const canvas = document.querySelector('canvas');
const renderer = new Renderer(canvas);
const { scene: model } = await loadFBX(await (await fetch('./model.fbx')).arrayBuffer());
const scene = new Scene();
scene.add(model);
scene.add(new Node({ light: new DirectionalLight({ intensity: 1 }) }));
scene.add(new Node({ light: new AmbientLight({ intensity: 0.1 }) }));
const camera = new Camera({ fov: 45 });
camera.fitToBounds(scene.bounds());
renderer.render(scene, camera);`,
  'three-fbx': `import { AmbientLight, Box3, DirectionalLight, PerspectiveCamera, Scene, Vector3, WebGLRenderer } from 'three';
import { FBXLoader } from 'three/examples/jsm/loaders/FBXLoader.js';
const canvas = document.querySelector('canvas');
const renderer = new WebGLRenderer({ canvas });
const model = new FBXLoader().parse(await (await fetch('./model.fbx')).arrayBuffer(), './');
const scene = new Scene();
scene.add(model);
scene.add(new DirectionalLight(0xffffff, 1));
scene.add(new AmbientLight(0xffffff, 0.1));
const box = new Box3().setFromObject(model);
const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 1000);
camera.position.copy(box.getCenter(new Vector3()).add(new Vector3(0, 0, box.getSize(new Vector3()).length())));
renderer.render(scene, camera);`,
};

const walk = (d: string): string[] =>
  readdirSync(d).flatMap((f) => (statSync(join(d, f)).isDirectory() ? walk(join(d, f)) : [join(d, f)]));

/** Builds each app for production and measures all the JavaScript it ships, lazy chunks and workers included. */
export async function measureBundles(root: string): Promise<BundleFigure[]> {
  const dir = join(root, 'build/bundle-apps');
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(join(dir, 'node_modules'), { recursive: true });
  // An installed valo: its package.json's exports lead to dist/.
  symlinkSync(root, join(dir, 'node_modules/valo'), 'dir');
  const out: BundleFigure[] = [];
  for (const [app, code] of Object.entries(APPS)) {
    const src = join(dir, app);
    mkdirSync(src, { recursive: true });
    writeFileSync(join(src, 'main.js'), code);
    writeFileSync(join(src, 'index.html'), '<canvas></canvas><script type="module" src="./main.js"></script>');
    const outDir = join(dir, `${app}-dist`);
    await build({ root: src, configFile: false, logLevel: 'silent', build: { outDir, emptyOutDir: true } });
    const js = walk(outDir).filter((f) => f.endsWith('.js'));
    let bytes = 0;
    let gzip = 0;
    let fbxLoaderCopies = 0;
    for (const f of js) {
      const b = readFileSync(f);
      bytes += b.length;
      gzip += gzipSync(b, { level: 9 }).length;
      if (b.includes('Kaydara FBX Binary')) fbxLoaderCopies++;
    }
    out.push({ app, files: js.length, bytes, gzip, fbxLoaderCopies });
  }
  return out;
}

/** The budgets (gzipped bytes, all files) for valo's apps. */
export const BUNDLE_BUDGETS: Record<string, number> = { 'valo-box': 40 * 1024, 'valo-fbx': 200 * 1024 };

export function bundleTable(figures: BundleFigure[]): string {
  const by = Object.fromEntries(figures.map((f) => [f.app, f]));
  const kb = (n: number) => `${(n / 1024).toFixed(1)} KB`;
  const rows = [
    ['a lit box', 'valo-box', 'three-box'],
    ['an FBX, loaded and drawn', 'valo-fbx', 'three-fbx'],
  ].map(([job, v, t]) => {
    const a = by[v!]!;
    const b = by[t!]!;
    const budget = BUNDLE_BUDGETS[v!]!;
    return `| ${job} | ${kb(a.bytes)} (${kb(a.gzip)}) in ${a.files} file${a.files > 1 ? 's' : ''} | ${kb(b.bytes)} (${kb(b.gzip)}) | ${(a.gzip / b.gzip).toFixed(2)} | ${a.fbxLoaderCopies} / ${b.fbxLoaderCopies} | ≤ ${kb(budget)}: ${a.gzip <= budget ? 'met' : 'MISSED'} |`;
  });
  return [
    '| app | valo, minified (gzipped) | three.js, minified (gzipped) | ratio (gzipped) | FBXLoader copies (valo / three) | budget (gzipped) |',
    '|---|---|---|---|---|---|',
    ...rows,
  ].join('\n');
}

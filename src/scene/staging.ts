// What the viewer shows around a scene, shared by the page (web/viewer.ts) and the gl
// engine of valo/testing, so both draw the same frame of a file: the viewer's ambient and key
// lights, the camera's framing of the content or a fixed view, and the grid with its axes.
// The C++ twin has the same in native/src/app/viewer.cpp.
import { vec3 } from 'gl-matrix';
import { boundsRadius, isEmptyBounds, type Bounds } from './bounds.js';
import type { Camera } from './camera.js';
import { Geometry } from './geometry.js';
import { AmbientLight, DirectionalLight } from './light.js';
import { Material } from './material.js';
import { Mesh } from './mesh.js';
import { Node } from './node.js';
import { Scene } from './scene.js';
import { createBox, createPlane } from './primitives.js';

/** The viewer's lights as it starts: ambient 0.15, and a key light of 0.9 at azimuth 40°, elevation 45°. */
export const VIEWER_LIGHTS = { ambient: 0.15, key: 0.9, azimuth: 40, elevation: 45 } as const;

/** The viewer's two lights, as nodes to add beside the content. */
export function viewerLights(): { ambient: Node; key: Node } {
  const ambient = new Node({ name: 'viewer ambient', light: new AmbientLight({ intensity: VIEWER_LIGHTS.ambient }) });
  // The key light casts the shadows a renderer with `shadows` draws.
  const key = new Node({
    name: 'viewer key light',
    light: new DirectionalLight({ intensity: VIEWER_LIGHTS.key, castShadow: true }),
  });
  aimKeyLight(key, VIEWER_LIGHTS.azimuth, VIEWER_LIGHTS.elevation);
  return { ambient, key };
}

/** A scene to draw: the content with the viewer's two lights beside it, as the viewer shows it. */
export function withViewerLights(content: Node): Scene {
  const world = new Scene('viewer');
  const { ambient, key } = viewerLights();
  world.add(ambient);
  world.add(key);
  world.add(content);
  return world;
}

/** Turns the key light to an azimuth and elevation in degrees. */
export function aimKeyLight(key: Node, azimuth: number, elevation: number): void {
  key.setEuler(-elevation, azimuth, 0);
}

/** A fixed view from the URL or the command line: eye, target and vertical field of view. */
export interface FixedView {
  position: [number, number, number];
  target: [number, number, number];
  fov: number;
}

/** `px,py,pz,tx,ty,tz,fov`, as `?camera=` and `--camera` give it; null for anything else. */
export function parseFixedView(v: string | null | undefined): FixedView | null {
  if (!v) return null;
  const n = v.split(',').map(Number);
  if (n.length !== 7 || !n.every(Number.isFinite)) return null;
  return { position: [n[0]!, n[1]!, n[2]!], target: [n[3]!, n[4]!, n[5]!], fov: n[6]! };
}

/** Looks along a fixed view, with near and far planes that hold content of these bounds. */
export function applyFixedView(camera: Camera, fixed: FixedView, content: Bounds | null): void {
  camera.fov = fixed.fov;
  camera.lookAt(fixed.position, fixed.target, [0, 1, 0]);
  const r = content && !isEmptyBounds(content) ? boundsRadius(content) : 10;
  const d = vec3.distance(fixed.position, fixed.target);
  camera.near = Math.max((d + r) * 1e-4, Math.max(d - r * 2, r * 0.01));
  camera.far = d + r * 4;
  camera.update();
}

/** The viewer's home view of world bounds: 45°, from front right and above, the bounds filling it. */
export function frameHome(camera: Camera, bounds: Bounds | null, aspect: number): void {
  camera.fov = 45;
  vec3.set(camera.up, 0, 1, 0);
  if (bounds) frameBounds(camera, bounds, aspect, [0.6, 0.45, 1]);
}

/** Fits the camera to world bounds at this aspect, from `direction` or from where it looks now. */
export function frameBounds(
  camera: Camera,
  bounds: Bounds,
  aspect: number,
  direction?: [number, number, number],
): void {
  if (isEmptyBounds(bounds)) return;
  camera.aspect = aspect;
  camera.fitToBounds(bounds, { padding: 1.05, ...(direction ? { direction } : {}) });
}

/** How far below the model the shadow catcher lies, in radii of its bounds. */
export const CATCHER_DROP = 0.002;

/**
 * The ground the key light's shadows fall on: a shadow catcher (it shows nothing but the
 * shadows on it) under the bounds, four times their radius across. Drawn only while the
 * renderer draws shadows.
 */
export function createShadowCatcher(bounds: Bounds): Node {
  const empty = isEmptyBounds(bounds);
  const r = empty ? 1 : Math.max(boundsRadius(bounds), 1e-3);
  // A little below the model: a ground of its own at its lowest point hides the catcher
  // there (no double shadow, no fight for the same depth, and no fragments to shade).
  const c = empty
    ? [0, 0, 0]
    : [(bounds.min[0]! + bounds.max[0]!) / 2, bounds.min[1]! - r * CATCHER_DROP, (bounds.min[2]! + bounds.max[2]!) / 2];
  const material = new Material({ name: 'shadow catcher', shadowCatcher: true, opacity: 0.5 });
  const node = new Node({
    name: 'shadow catcher',
    mesh: new Mesh(createPlane(r * 4, r * 4), [material], undefined, 'shadow catcher'),
    position: [c[0]!, c[1]!, c[2]!],
  }).setEuler(-90, 0, 0);
  node.castShadow = false;
  return node;
}

/** Unlit-looking material: black diffuse and specular, colour from emission. */
function glow(name: string, rgb: [number, number, number]): Material {
  return new Material({ name, diffuse: [0, 0, 0], ambient: [0, 0, 0], specular: [0, 0, 0], emissive: rgb });
}

/** A grid of thin quads on the ground plane, spaced by a power of ten that suits the scene. */
function gridGeometry(half: number, step: number, width: number): Geometry {
  const position: number[] = [];
  const normal: number[] = [];
  const indices: number[] = [];
  const quad = (x0: number, z0: number, x1: number, z1: number) => {
    const b = position.length / 3;
    position.push(x0, 0, z0, x1, 0, z0, x1, 0, z1, x0, 0, z1);
    normal.push(0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0);
    indices.push(b, b + 2, b + 1, b, b + 3, b + 2);
  };
  for (let v = -half; v <= half + 1e-9; v += step) {
    quad(v - width, -half, v + width, half);
    quad(-half, v - width, half, v + width);
  }
  return Geometry.fromAttributes({ position: new Float32Array(position), normal: new Float32Array(normal) }, indices);
}

/** Grid and axes sized to `bounds`: X red, Y green, Z blue. */
export function createHelpers(bounds: Bounds): Node {
  const r = isEmptyBounds(bounds) ? 1 : Math.max(boundsRadius(bounds), 1e-3);
  const step = 10 ** Math.floor(Math.log10(r));
  const half = Math.ceil((r * 1.2) / step) * step;
  const root = new Node({ name: 'helpers' });
  const y = isEmptyBounds(bounds) ? 0 : bounds.min[1]!;
  const grid = new Mesh(gridGeometry(half, step, step * 0.006), [glow('grid', [0.09, 0.1, 0.12])], undefined, 'grid');
  const gridNode = new Node({ name: 'grid', mesh: grid, position: [0, y, 0] });
  gridNode.mesh!.materials[0]!.doubleSided = true;
  root.add(gridNode);
  const t = step * 0.015;
  const len = half * 0.5;
  const axis = (
    name: string,
    size: [number, number, number],
    at: [number, number, number],
    rgb: [number, number, number],
  ) =>
    root.add(new Node({ name, mesh: new Mesh(createBox(...size), [glow(name, rgb)], undefined, name), position: at }));
  axis('x axis', [len, t, t], [len / 2, y, 0], [0.7, 0.15, 0.15]);
  axis('y axis', [t, len, t], [0, y + len / 2, 0], [0.15, 0.6, 0.15]);
  axis('z axis', [t, t, len], [0, y, len / 2], [0.2, 0.3, 0.8]);
  return root;
}

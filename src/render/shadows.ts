// Shadow maps: which light casts (the first directional, else spot, light with castShadow),
// its camera fitted to what the frame shows, and the matrix and parameters that
// shaders/shadow.glsl reads. The renderer draws the casters into a depth texture from that
// camera (drawShadowPass) before the frame.
//
//   new Renderer(canvas, { shadows: true, shadowMaps });
//
// It is the renderer's only through `shadowMaps`, so an app that draws no shadows does not
// ship this code (the lit box's bundle budget, docs/benchmarks.md), as valo/stages'
// createProgram keeps the stage emulation out of apps without stages.
import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import type { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import { Framebuffer } from '../gl/framebuffer.js';
import { isEmptyBounds, type Bounds } from '../scene/bounds.js';
import { Camera } from '../scene/camera.js';
import type { Geometry } from '../scene/geometry.js';
import type { DirectionalLight, SpotLight } from '../scene/light.js';
import type { Node } from '../scene/node.js';
import type { DrawItem } from './draw-list.js';
import { packFrame, type SceneLight } from './frame-uniforms.js';

/** Texels a side of the shadow map: 1024, twice three.js's default; the fit to the frame keeps it sharp. */
export const SHADOW_MAP_SIZE = 1024;
/** The fragment moves along its normal by this many texels before its lookup (shadow.glsl). */
const NORMAL_OFFSET_TEXELS = 1.5;
/** Depth bias in the map's 0..1 depth, on top of the normal offset and the pass's polygon offset. */
const DEPTH_BIAS = 0.0005;

/** The SHADOWS define: 1 the map is directional light 0's, 2 spot light 0's. */
export type ShadowKind = 1 | 2;

export interface ShadowPlan {
  kind: ShadowKind;
  light: SceneLight;
  /** The light's view of the casters. */
  camera: Camera;
  /** World to the map's texture coordinates and depth, 0..1. */
  matrix: Float32Array;
  /** Normal offset in world units, one texel in texture units, depth bias, unused. */
  params: [number, number, number, number];
}

type Caster = SceneLight & { light: DirectionalLight | SpotLight };

/** The light whose shadows the frame draws: the first directional light that casts, else the first spot light. */
export function shadowLight(lights: readonly SceneLight[]): Caster | null {
  const casts = (k: 'directional' | 'spot') =>
    lights.find((l) => l.light.kind === k && (l.light as DirectionalLight | SpotLight).castShadow) as
      | Caster
      | undefined;
  return casts('directional') ?? casts('spot') ?? null;
}

/** Puts the casting light first among the lights of its kind: it is light 0 to the shaders. */
export function castingFirst(lights: SceneLight[], caster: SceneLight): void {
  const at = lights.indexOf(caster);
  const first = lights.findIndex((l) => l.light.kind === caster.light.kind);
  if (at > first && first >= 0) {
    lights.splice(at, 1);
    lights.splice(first, 0, caster);
  }
}

function corners(b: Bounds): vec3[] {
  const out: vec3[] = [];
  for (let i = 0; i < 8; i++)
    out.push(
      vec3.fromValues(i & 1 ? b.max[0]! : b.min[0]!, i & 2 ? b.max[1]! : b.min[1]!, i & 4 ? b.max[2]! : b.min[2]!),
    );
  return out;
}

/** The light's direction of travel and position in the world. */
function worldLight(l: Caster): { direction: vec3; position: vec3 } {
  const w = l.node.worldMatrix;
  const rot = mat4.clone(w);
  rot[12] = rot[13] = rot[14] = 0;
  const direction = vec3.transformMat4(vec3.create(), l.light.direction, rot);
  vec3.normalize(direction, direction);
  return { direction, position: vec3.fromValues(w[12]!, w[13]!, w[14]!) };
}

/**
 * The casting light's camera, fitted to the frame: a directional light's box spans the
 * receivers in view across the light (so a large scene keeps sharp shadows near what is on
 * screen) and every caster and receiver along it; a spot light's cone spans its own angle,
 * from the nearest to the farthest of them. Null where nothing casts or nothing receives.
 */
export function planShadow(
  lights: SceneLight[],
  b: { receivers: Bounds; casters: Bounds },
  size: number,
): ShadowPlan | null {
  const caster = shadowLight(lights);
  if (!caster || isEmptyBounds(b.receivers) || isEmptyBounds(b.casters)) return null;
  castingFirst(lights, caster);
  const { direction, position } = worldLight(caster);
  const up = Math.abs(direction[1]!) < 0.99 ? vec3.fromValues(0, 1, 0) : vec3.fromValues(1, 0, 0);
  const all = [...corners(b.receivers), ...corners(b.casters)];
  const camera = new Camera({});
  let normalOffset: number;
  if (caster.light.kind === 'directional') {
    const centre = vec3.lerp(vec3.create(), b.receivers.min as vec3, b.receivers.max as vec3, 0.5);
    mat4.lookAt(camera.viewMatrix, vec3.sub(vec3.create(), centre, direction), centre, up);
    // Across the light: the receivers in view, within the casters' reach.
    const across = (pts: vec3[]) => {
      const r = { min: [Infinity, Infinity], max: [-Infinity, -Infinity] };
      for (const p of pts) {
        const v = vec3.transformMat4(vec3.create(), p, camera.viewMatrix);
        for (let k = 0; k < 2; k++) {
          r.min[k] = Math.min(r.min[k]!, v[k]!);
          r.max[k] = Math.max(r.max[k]!, v[k]!);
        }
      }
      return r;
    };
    const rx = across(corners(b.receivers));
    const cx = across(corners(b.casters));
    const lo = [Math.max(rx.min[0]!, cx.min[0]!), Math.max(rx.min[1]!, cx.min[1]!)];
    const hi = [Math.min(rx.max[0]!, cx.max[0]!), Math.min(rx.max[1]!, cx.max[1]!)];
    if (!(lo[0]! < hi[0]!) || !(lo[1]! < hi[1]!)) return null;
    // Square texels: the box's larger side, centred.
    const half = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!) * 0.5 * 1.02;
    const cxm = (lo[0]! + hi[0]!) / 2;
    const cym = (lo[1]! + hi[1]!) / 2;
    let near = Infinity;
    let far = -Infinity;
    for (const p of all) {
      const z = -vec3.transformMat4(vec3.create(), p, camera.viewMatrix)[2]!;
      near = Math.min(near, z);
      far = Math.max(far, z);
    }
    const pad = Math.max(far - near, 1e-6) * 0.01;
    mat4.ortho(camera.projectionMatrix, cxm - half, cxm + half, cym - half, cym + half, near - pad, far + pad);
    camera.projection = 'orthographic';
    normalOffset = ((2 * half) / size) * NORMAL_OFFSET_TEXELS;
  } else {
    const spot = caster.light as SpotLight;
    mat4.lookAt(camera.viewMatrix, position, vec3.add(vec3.create(), position, direction), up);
    let near = Infinity;
    let far = 0;
    for (const p of all) {
      const z = -vec3.transformMat4(vec3.create(), p, camera.viewMatrix)[2]!;
      far = Math.max(far, z);
      if (z > 0) near = Math.min(near, z);
    }
    if (!(far > 0)) return null;
    near = Math.max(near * 0.9, far * 1e-3);
    const fov = Math.min(2 * spot.outerAngle * 1.05, 170);
    mat4.perspective(camera.projectionMatrix, (fov * Math.PI) / 180, 1, near, far * 1.01);
    camera.projection = 'perspective';
    // A texel's size at the middle of the receivers.
    const mid = vec3.lerp(vec3.create(), b.receivers.min as vec3, b.receivers.max as vec3, 0.5);
    const d = Math.max(vec3.distance(mid, position), near);
    normalOffset = ((2 * d * Math.tan((fov * Math.PI) / 360)) / size) * NORMAL_OFFSET_TEXELS;
  }
  const inverse = mat4.invert(mat4.create(), camera.viewMatrix);
  if (inverse) vec3.set(camera.position, inverse[12]!, inverse[13]!, inverse[14]!);
  mat4.multiply(camera.viewProjection, camera.projectionMatrix, camera.viewMatrix);
  // Clip space to texture space: x, y and depth from -1..1 to 0..1.
  const toTexture = mat4.fromValues(0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1);
  const matrix = new Float32Array(mat4.multiply(mat4.create(), toTexture, camera.viewProjection));
  return {
    kind: caster.light.kind === 'directional' ? 1 : 2,
    light: caster,
    camera,
    matrix,
    params: [normalOffset, 1 / size, DEPTH_BIAS, 0],
  };
}

/**
 * The shadow pass: the casters' depth as the light sees them, into `map`, through their
 * depth programs, with the light's Frame block, pushed back by a polygon offset. The faces
 * drawn are those the light sees, as a frame culls them (both of a double-sided material):
 * a closed mesh costs half its triangles, and an open surface casts from the side it shows.
 */
export function drawShadowPass(
  ctx: GLContext,
  o: {
    map: Framebuffer;
    block: Buffer;
    data: Float32Array;
    binding: number;
    plan: ShadowPlan;
    casters: readonly DrawItem[];
    /** Draws one caster's depth (draw-paths.ts, drawDepth). */
    draw: (item: DrawItem) => void;
  },
): void {
  const gl = ctx.gl;
  const state = ctx.state;
  packFrame(o.data, o.plan.camera, [], {
    srgbOutput: false,
    wireframeColor: [0, 0, 0],
    wireframeWidth: 0,
    viewport: [o.map.width, o.map.height],
  });
  o.block.updateIfChanged(o.data);
  o.block.bindBase(o.binding);
  o.map.bind();
  state.enable('scissorTest', false);
  state.enable('blend', false);
  state.depthMask(true);
  state.clearDepth(1);
  state.clear(gl.DEPTH_BUFFER_BIT);
  state.enable('depthTest', true);
  state.depthFunc(gl.LEQUAL);
  state.enable('polygonOffsetFill', true);
  state.polygonOffset(2, 2);
  for (const item of o.casters) o.draw(item);
  state.enable('polygonOffsetFill', false);
}

/**
 * Where on screen a flat shadow catcher can show a shadow: the map's footprint on its plane
 * (each of the light frustum's four side edges met with the plane), projected with the
 * camera, as a scissor box [x, y, width, height] in pixels, a pixel wider each way. Outside
 * it the catcher's alpha is 0 and leaves every pixel as it was, so the box changes no pixel
 * and spares the rasteriser the rest of the ground. Null where it cannot be bounded (a
 * catcher that is not flat, a plane along the light, a corner behind the camera): drawn whole.
 */
export function catcherFootprint(
  plan: ShadowPlan,
  viewProjection: mat4,
  node: Node,
  geometry: Geometry,
  width: number,
  height: number,
): [number, number, number, number] | null {
  const b = geometry.bounds;
  if (isEmptyBounds(b)) return null;
  const size = Math.max(b.max[0]! - b.min[0]!, b.max[1]! - b.min[1]!, b.max[2]! - b.min[2]!);
  const axis = [0, 1, 2].find((k) => b.max[k]! - b.min[k]! <= size * 1e-6);
  if (axis === undefined) return null;
  const local = vec3.lerp(vec3.create(), b.min, b.max, 0.5);
  const origin = vec3.transformMat4(vec3.create(), local, node.worldMatrix);
  const n = vec3.create();
  n[axis] = 1;
  vec3.normalize(n, vec3.transformMat3(n, n, mat3.normalFromMat4(mat3.create(), node.worldMatrix) ?? mat3.create()));
  const inverse = mat4.invert(mat4.create(), plan.camera.viewProjection);
  if (!inverse) return null;
  const unproject = (x: number, y: number, z: number) => {
    const p = vec4.transformMat4(vec4.create(), [x, y, z, 1], inverse);
    return vec3.fromValues(p[0]! / p[3]!, p[1]! / p[3]!, p[2]! / p[3]!);
  };
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const [sx, sy] of [
    [-1, -1],
    [1, -1],
    [-1, 1],
    [1, 1],
  ] as const) {
    const near = unproject(sx, sy, -1);
    const along = vec3.sub(vec3.create(), unproject(sx, sy, 1), near);
    const facing = vec3.dot(n, along);
    if (Math.abs(facing) < 1e-9 * vec3.length(along)) return null;
    const t = vec3.dot(n, vec3.sub(vec3.create(), origin, near)) / facing;
    const q = vec4.transformMat4(
      vec4.create(),
      [near[0]! + along[0]! * t, near[1]! + along[1]! * t, near[2]! + along[2]! * t, 1],
      viewProjection,
    );
    if (!(q[3]! > 1e-6)) return null;
    const px = ((q[0]! / q[3]!) * 0.5 + 0.5) * width;
    const py = ((q[1]! / q[3]!) * 0.5 + 0.5) * height;
    x0 = Math.min(x0, px);
    x1 = Math.max(x1, px);
    y0 = Math.min(y0, py);
    y1 = Math.max(y1, py);
  }
  const left = Math.max(0, Math.floor(x0) - 1);
  const bottom = Math.max(0, Math.floor(y0) - 1);
  const right = Math.min(width, Math.ceil(x1) + 1);
  const top = Math.min(height, Math.ceil(y1) + 1);
  return [left, bottom, Math.max(0, right - left), Math.max(0, top - bottom)];
}

/** The scissor box of a transparent draw: a flat catcher's footprint, else none. */
export function clipCatcher(
  ctx: GLContext,
  plan: ShadowPlan,
  viewProjection: mat4,
  item: DrawItem,
  width: number,
  height: number,
): void {
  const box = item.material.shadowCatcher
    ? catcherFootprint(plan, viewProjection, item.node, item.geometry, width, height)
    : null;
  ctx.state.enable('scissorTest', !!box);
  if (box) ctx.state.scissor(box[0], box[1], box[2], box[3]);
}

/** A shadow map of SHADOW_MAP_SIZE texels a side, made on first use. */
export function shadowMap(ctx: GLContext, current: Framebuffer | null, size: number): Framebuffer {
  if (current && current.width === size) return current;
  current?.dispose();
  return new Framebuffer(ctx, { width: size, height: size, depthTexture: true });
}

/** What a Renderer draws shadows with: pass `shadowMaps` as the option of that name. Its parts are the renderer's own. */
export interface ShadowMaps {
  readonly kind: 'shadow maps';
}

/** The parts, for the renderer. */
export interface ShadowPass extends ShadowMaps {
  plan: typeof planShadow;
  draw: typeof drawShadowPass;
  map: typeof shadowMap;
  clip: typeof clipCatcher;
}

const pass: ShadowPass = {
  kind: 'shadow maps',
  plan: planShadow,
  draw: drawShadowPass,
  map: shadowMap,
  clip: clipCatcher,
};

/** Shadow maps for `new Renderer(canvas, { shadows: true, shadowMaps })`. */
export const shadowMaps: ShadowMaps = pass;

// The frame: its uniform block packed (std140, shaders/frame.glsl), its target bound and
// cleared, and the state transparent draws blend with.
import { mat4, vec3 } from 'gl-matrix';
import type { Buffer } from '../gl/buffer.js';
import type { GLContext } from '../gl/context.js';
import type { Framebuffer } from '../gl/framebuffer.js';
import type { Camera } from '../scene/camera.js';
import type { Light } from '../scene/light.js';
import type { Node } from '../scene/node.js';

/** Must match MAX_LIGHTS in shaders/frame.glsl. */
export const MAX_LIGHTS = 8;

// std140 offsets in floats; every member is a vec4, ivec4 or mat4, so there is no padding.
const VIEW = 0;
const PROJECTION = 16;
const CAMERA = 32;
const AMBIENT = 36;
const COUNT = 40;
const DIRECTIONAL = 44;
const POINT = DIRECTIONAL + MAX_LIGHTS * 2 * 4;
const SPOT = POINT + MAX_LIGHTS * 3 * 4;
const WIREFRAME = SPOT + MAX_LIGHTS * 5 * 4;
const VIEWPORT = WIREFRAME + 4;
const SHADOW_MATRIX = VIEWPORT + 4;
const SHADOW_PARAMS = SHADOW_MATRIX + 16;
export const FRAME_FLOATS = SHADOW_PARAMS + 4;
export const FRAME_BYTES = FRAME_FLOATS * 4;

export interface FrameSettings {
  /** Encode output colour as sRGB (lighting happens in linear space). */
  srgbOutput: boolean;
  wireframeColor: [number, number, number];
  wireframeWidth: number;
  /** The drawing size in pixels, for subpixel snapping. */
  viewport: [number, number];
  /** The frame's shadow map: world to its texture coordinates and depth, and shadow.glsl's parameters. */
  shadow?: { matrix: Float32Array | number[]; params: [number, number, number, number] };
}

export interface SceneLight {
  light: Light;
  node: Node;
}

/**
 * Packs the Frame uniform block. Lights beyond MAX_LIGHTS of a kind are dropped; the
 * renderer warns once.
 */
export function packFrame(
  out: Float32Array,
  camera: Camera,
  lights: readonly SceneLight[],
  s: FrameSettings,
): { dropped: number } {
  out.fill(0);
  const ints = new Int32Array(out.buffer, out.byteOffset, out.length);
  out.set(camera.viewMatrix, VIEW);
  out.set(camera.projectionMatrix, PROJECTION);
  out.set(camera.position, CAMERA);
  out[CAMERA + 3] = camera.projection === 'orthographic' ? 1 : 0;
  out[AMBIENT + 3] = s.srgbOutput ? 1 : 0;
  const counts = [0, 0, 0];
  let dropped = 0;
  const p = vec3.create();
  const d = vec3.create();
  const rot = mat4.create();
  for (const { light, node } of lights) {
    const w = node.worldMatrix;
    vec3.set(p, w[12]!, w[13]!, w[14]!);
    const c = light.color.map((x) => x * light.intensity) as [number, number, number];
    if (light.kind === 'ambient') {
      for (let i = 0; i < 3; i++) out[AMBIENT + i]! += c[i]!;
      continue;
    }
    if (light.kind === 'directional' || light.kind === 'spot') {
      // Directions turn with the node but do not scale or move.
      mat4.copy(rot, w);
      rot[12] = rot[13] = rot[14] = 0;
      vec3.transformMat4(d, light.direction, rot);
      vec3.normalize(d, d);
    }
    const kind = light.kind === 'directional' ? 0 : light.kind === 'point' ? 1 : 2;
    const n = counts[kind]!;
    if (n >= MAX_LIGHTS) {
      dropped++;
      continue;
    }
    counts[kind] = n + 1;
    if (light.kind === 'directional') {
      out.set(d, DIRECTIONAL + n * 8);
      out.set(c, DIRECTIONAL + n * 8 + 4);
    } else if (light.kind === 'point') {
      out.set(p, POINT + n * 12);
      out.set(c, POINT + n * 12 + 4);
      out.set(light.attenuation, POINT + n * 12 + 8);
    } else {
      const o = SPOT + n * 20;
      out.set(p, o);
      out.set(d, o + 4);
      out.set(c, o + 8);
      out.set(light.attenuation, o + 12);
      out[o + 16] = Math.cos((light.innerAngle * Math.PI) / 180);
      out[o + 17] = Math.cos((light.outerAngle * Math.PI) / 180);
    }
  }
  ints[COUNT] = counts[0]!;
  ints[COUNT + 1] = counts[1]!;
  ints[COUNT + 2] = counts[2]!;
  out.set(s.wireframeColor, WIREFRAME);
  out[WIREFRAME + 3] = s.wireframeWidth;
  out[VIEWPORT] = s.viewport[0];
  out[VIEWPORT + 1] = s.viewport[1];
  if (s.shadow) {
    out.set(s.shadow.matrix, SHADOW_MATRIX);
    out.set(s.shadow.params, SHADOW_PARAMS);
  }
  return { dropped };
}

/** Binds the frame's block and target, clears it, and sets the opaque draws' state. */
export function beginFrame(
  ctx: GLContext,
  block: Buffer,
  binding: number,
  o: {
    target: Framebuffer | undefined;
    width: number;
    height: number;
    background: readonly [number, number, number, number];
  },
): void {
  const gl = ctx.gl;
  const state = ctx.state;
  block.bindBase(binding);
  if (o.target) o.target.bind();
  else {
    state.bindFramebuffer(gl.FRAMEBUFFER, null);
    state.viewport(0, 0, o.width, o.height);
  }
  state.enable('scissorTest', false);
  state.enable('stencilTest', false);
  state.colorMask(true, true, true, true);
  state.depthMask(true);
  state.stencilMask(0xff);
  state.clearColor(...o.background);
  state.clearDepth(1);
  state.clearStencil(0);
  state.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
  state.enable('depthTest', true);
  state.depthFunc(gl.LEQUAL);
  state.enable('blend', false);
}

/** Transparent draws blend over the opaque ones and leave the depth buffer as it is. */
export function transparentDraws(ctx: GLContext, draw: () => void): void {
  const gl = ctx.gl;
  const state = ctx.state;
  state.enable('blend', true);
  state.blendEquation(gl.FUNC_ADD);
  state.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  state.depthMask(false);
  draw();
  state.depthMask(true);
}

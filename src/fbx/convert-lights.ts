// FBXLoader's cameras and lights as valo's: the camera's projection and clip planes, and
// ambient, directional, point and spot lights with their colours, intensities and cones.
import type { Object3D } from 'three';
import { mat4, vec3 } from 'gl-matrix';
import { Camera } from '../scene/camera.js';
import { AmbientLight, DirectionalLight, PointLight, SpotLight, type Light } from '../scene/light.js';
import { rgb, type ThreeColor } from './convert-materials.js';

export function convertCamera(o: Object3D): Camera {
  const c = o as Object3D & {
    isPerspectiveCamera?: boolean;
    fov?: number;
    near?: number;
    far?: number;
    aspect?: number;
    top?: number;
    bottom?: number;
  };
  // valo cameras look at a target; the node's transform places them (looking down local -Z).
  return new Camera({
    projection: c.isPerspectiveCamera ? 'perspective' : 'orthographic',
    fov: c.fov ?? 45,
    near: c.near ?? 0.1,
    far: c.far ?? 1000,
    aspect: c.aspect ?? 1,
    orthoHeight: c.top !== undefined && c.bottom !== undefined ? c.top - c.bottom : 10,
    position: [0, 0, 0],
    target: [0, 0, -1],
  });
}

/** three aims directional and spot lights at a target object; valo wants a direction in the node's space. */
function localDirectionTo(o: Object3D, target: Object3D | undefined): [number, number, number] {
  o.updateWorldMatrix(true, false);
  const w = o.matrixWorld.elements;
  const t = target
    ? target.parent
      ? (target.updateWorldMatrix(true, false), target.matrixWorld.elements.slice(12, 15))
      : target.position.toArray()
    : [0, 0, 0];
  const dir = vec3.fromValues(t[0]! - w[12]!, t[1]! - w[13]!, t[2]! - w[14]!);
  if (vec3.length(dir) === 0) return [0, 0, -1];
  const inv = mat4.invert(mat4.create(), w as unknown as mat4);
  if (!inv) return [0, 0, -1];
  inv[12] = inv[13] = inv[14] = 0;
  vec3.normalize(dir, vec3.transformMat4(dir, dir, inv));
  return [dir[0]!, dir[1]!, dir[2]!];
}

/**
 * three.js's lights are physical (its Lambert and Blinn-Phong terms divide by π); valo's are
 * its units times π, the scale at which a white surface facing a light of 1 shows white. So
 * FBXLoader's intensity is divided by π here, and every mode draws the file's lights as
 * bright as three.js does. The C++ twin divides the same (native/src/fbx/convert.cpp).
 */
export const THREE_LIGHT_UNITS = Math.PI;

/**
 * FBXLoader's light as valo's. Point and spot lights fall off as 1/d, three.js's decay of 1
 * that FBXLoader gives them; its window at FarAttenuationEnd is not kept.
 */
export function convertLight(o: Object3D): Light | null {
  const l = o as Object3D & {
    type: string;
    color: ThreeColor;
    intensity: number;
    distance?: number;
    angle?: number;
    penumbra?: number;
    target?: Object3D;
    castShadow?: boolean;
  };
  const color = rgb(l.color) ?? [1, 1, 1];
  const intensity = l.intensity / THREE_LIGHT_UNITS;
  const attenuation: [number, number, number] = [0, 1, 0];
  switch (l.type) {
    case 'AmbientLight':
      return new AmbientLight({ color, intensity });
    case 'DirectionalLight':
      return new DirectionalLight({
        color,
        intensity,
        direction: localDirectionTo(o, l.target),
        castShadow: !!l.castShadow,
      });
    case 'PointLight':
      return new PointLight({ color, intensity, attenuation });
    case 'SpotLight': {
      const outer = ((l.angle ?? Math.PI / 6) * 180) / Math.PI;
      return new SpotLight({
        color,
        intensity,
        attenuation,
        direction: localDirectionTo(o, l.target),
        outerAngle: outer,
        innerAngle: outer * (1 - (l.penumbra ?? 0)),
        castShadow: !!l.castShadow,
      });
    }
    default:
      return null;
  }
}

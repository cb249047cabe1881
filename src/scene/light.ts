import type { RGB } from './material.js';

interface LightBase {
  color: RGB;
  intensity: number;
}

/** ia: lights every surface equally. */
export class AmbientLight implements LightBase {
  readonly kind = 'ambient';
  color: RGB;
  intensity: number;
  constructor(o: Partial<LightBase> = {}) {
    this.color = o.color ?? [1, 1, 1];
    this.intensity = o.intensity ?? 0.1;
  }
}

/** Parallel light along `direction`, given in the node's space (default: the node's -Z). */
export class DirectionalLight implements LightBase {
  readonly kind = 'directional';
  color: RGB;
  intensity: number;
  direction: [number, number, number];
  /** Casts shadows where the renderer draws them (`shadows`), as three.js's castShadow; default false. */
  castShadow: boolean;
  constructor(o: Partial<LightBase> & { direction?: [number, number, number]; castShadow?: boolean } = {}) {
    this.color = o.color ?? [1, 1, 1];
    this.intensity = o.intensity ?? 1;
    this.direction = o.direction ?? [0, 0, -1];
    this.castShadow = o.castShadow ?? false;
  }
}

/** Attenuation 1 / (constant + linear·d + quadratic·d²). */
export type Attenuation = [constant: number, linear: number, quadratic: number];

/** Light from the node's position in every direction. */
export class PointLight implements LightBase {
  readonly kind = 'point';
  color: RGB;
  intensity: number;
  attenuation: Attenuation;
  constructor(o: Partial<LightBase> & { attenuation?: Attenuation } = {}) {
    this.color = o.color ?? [1, 1, 1];
    this.intensity = o.intensity ?? 1;
    this.attenuation = o.attenuation ?? [1, 0, 0];
  }
}

/** A point light limited to a cone; angles are half-angles in degrees, soft between inner and outer. */
export class SpotLight implements LightBase {
  readonly kind = 'spot';
  color: RGB;
  intensity: number;
  attenuation: Attenuation;
  direction: [number, number, number];
  innerAngle: number;
  outerAngle: number;
  /** Casts shadows where the renderer draws them (`shadows`), as three.js's castShadow; default false. */
  castShadow: boolean;
  constructor(
    o: Partial<LightBase> & {
      attenuation?: Attenuation;
      direction?: [number, number, number];
      innerAngle?: number;
      outerAngle?: number;
      castShadow?: boolean;
    } = {},
  ) {
    this.color = o.color ?? [1, 1, 1];
    this.intensity = o.intensity ?? 1;
    this.attenuation = o.attenuation ?? [1, 0, 0];
    this.direction = o.direction ?? [0, 0, -1];
    this.innerAngle = o.innerAngle ?? 20;
    this.outerAngle = o.outerAngle ?? 30;
    this.castShadow = o.castShadow ?? false;
  }
}

export type Light = AmbientLight | DirectionalLight | PointLight | SpotLight;

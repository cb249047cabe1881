// FBXLoader's materials as valo's Phong materials, one per three.js material, with a
// texture request for each map the loader resolves afterwards.
import type { Material as ThreeMaterial, Texture as ThreeTexture } from 'three';
import { Material, type MaterialMaps, type RGB } from '../scene/material.js';
import type { ConvertContext, TextureRequest } from './convert-context.js';

const WRAP: Record<number, TextureRequest['wrapS']> = { 1000: 'repeat', 1001: 'clamp', 1002: 'mirror' };

export type ThreeColor = { r: number; g: number; b: number };
export const rgb = (c: ThreeColor | undefined, scale = 1): RGB | undefined =>
  c ? [c.r * scale, c.g * scale, c.b * scale] : undefined;

/** Converts each three.js material once; the maps it finds go to `textures`. */
export class MaterialConverter {
  private materials = new Map<ThreeMaterial, Material>();

  constructor(
    private readonly ctx: ConvertContext,
    private readonly textures: TextureRequest[],
  ) {}

  convert(m: ThreeMaterial): Material {
    let out = this.materials.get(m);
    if (out) return out;
    const p = m as ThreeMaterial & {
      color?: ThreeColor;
      specular?: ThreeColor;
      emissive?: ThreeColor;
      emissiveIntensity?: number;
      shininess?: number;
      map?: ThreeTexture | null;
      normalMap?: ThreeTexture | null;
      bumpMap?: ThreeTexture | null;
      specularMap?: ThreeTexture | null;
      emissiveMap?: ThreeTexture | null;
      alphaMap?: ThreeTexture | null;
    };
    const lambert = m.type === 'MeshLambertMaterial';
    out = new Material({
      name: m.name || 'material',
      diffuse: rgb(p.color) ?? [0.8, 0.8, 0.8],
      specular: lambert ? [0, 0, 0] : (rgb(p.specular) ?? [0.07, 0.07, 0.07]),
      emissive: rgb(p.emissive, p.emissiveIntensity ?? 1) ?? [0, 0, 0],
      shininess: lambert ? 1 : (p.shininess ?? 30),
      opacity: m.transparent ? m.opacity : 1,
    });
    const slots: [keyof MaterialMaps, ThreeTexture | null | undefined][] = [
      ['diffuse', p.map],
      ['normal', p.normalMap],
      ['bump', p.bumpMap],
      ['specular', p.specularMap],
      ['emissive', p.emissiveMap],
      ['opacity', p.alphaMap],
    ];
    for (const [slot, t] of slots) {
      const url = (t?.userData as { valoUrl?: string } | undefined)?.valoUrl;
      if (!t || !url) continue;
      this.textures.push({
        url,
        material: out,
        slot,
        wrapS: WRAP[t.wrapS] ?? 'repeat',
        wrapT: WRAP[t.wrapT] ?? 'repeat',
      });
      if (t.repeat.x !== 1 || t.repeat.y !== 1 || t.offset.x !== 0 || t.offset.y !== 0) {
        this.ctx.diagnostics.info(
          'FBX_TEXTURE_TRANSFORM',
          this.ctx.file,
          `${slot} map has a UV scale or offset, which valo does not apply yet.`,
          out.name,
        );
      }
    }
    this.materials.set(m, out);
    return out;
  }
}

// The mesh program variants: which #defines a draw's program is compiled with, and the
// cache of linked programs under that structured key. The user's stage files replace the
// mode's shaders here, and what comes back after a context loss is checked here.
import { ValoError } from '../errors.js';
import type { GLContext } from '../gl/context.js';
import type { GPUProgram, ProgramFactory, ProgramOptions } from '../gl/program.js';
import type { ShaderFile } from '../gl/shader-source.js';
import { ATTRIBUTE_LOCATIONS, type Geometry } from '../scene/geometry.js';
import type { Material } from '../scene/material.js';
import { DATA_TEXTURE_WIDTH } from '../gl/data-texture.js';
import { mergeable } from './merging.js';
import { FRAME_BYTES } from './frame-uniforms.js';
import { INSTANCE_LOCATIONS } from './instancing.js';
import { LIGHTING_MODES, MODE_DEFINE, type LightingMode } from './modes.js';
import { SHADER_FILES, shaderFile } from './shader-library.js';

/** Directional, point and spot lights in a frame. */
export type LightCounts = [number, number, number];

/** 0: one draw each; 1: drawElementsInstanced; 2: merged into one index buffer (src/render/merging.ts). */
export type Instancing = 0 | 1 | 2;

/** Material maps: the slot, the sampler that reads it, and its bit in the MAPS define. */
export const MAP_SLOTS = [
  ['diffuse', 'uDiffuseMap', 1],
  ['normal', 'uNormalMap', 2],
  ['specular', 'uSpecularMap', 4],
  ['emissive', 'uEmissiveMap', 8],
  ['opacity', 'uOpacityMap', 16],
  ['bump', 'uBumpMap', 32],
] as const;

/** Which maps a material has, as the MAPS bits the shader is compiled with. */
export function mapBits(m: Material): number {
  let bits = 0;
  for (const [slot, , bit] of MAP_SLOTS) if (m.maps[slot]) bits |= bit;
  return bits;
}

/** The binding point of the Frame uniform block (shaders/frame.glsl). */
export const FRAME_BINDING = 0;

/**
 * What picks a mesh program. Each field is a #define, so a program runs only the code its
 * draws need: a branch on a uniform costs software rasterisers both sides of it.
 */
export interface ProgramVariant {
  mode: LightingMode;
  wire: boolean;
  lights: LightCounts;
  maps: number;
  instanced: Instancing;
  colors: boolean;
  doubleSided: boolean;
  orthographic: boolean;
  /** The frame's lights go to the fragments flat (LIGHT_VARYINGS; see lightVaryings). */
  flatLights: boolean;
  /** Skinned in the vertex shader from a bone texture (SKINNED; render/skinning.ts): 0 not, 1 linear, 2 dual-quaternion. */
  skinned: 0 | 1 | 2;
  /** Blend shapes applied in the vertex shader from a morph texture (MORPHED; render/skinning.ts). */
  morphed: boolean;
  /** The shadow map the fragments read (SHADOWS): 0 none, 1 of directional light 0, 2 of spot light 0. */
  shadows: 0 | 1 | 2;
  /** The material shows only the shadow on it (SHADOW_CATCHER). */
  catcher: boolean;
  /** The shadow pass's depth-only program: mesh.vert with depth.frag (render/shadows.ts). */
  depth: boolean;
}

/** A variant with the renderer-wide settings it was made under: the cache's key, field by field. */
interface ProgramKey extends ProgramVariant {
  /** Which set of user stage files, or null for the mode's shaders. */
  stages: number | null;
  anisotropic: boolean;
  srgbOutput: boolean;
  flatMaterial: boolean;
}

interface Entry {
  key: ProgramKey;
  program: GPUProgram;
  /** Draws sort by it, so those of one program go together. */
  id: number;
}

/** The key's fields in a fixed order, as the map's index; every field counts, none by prefix. */
function keyIndex(k: ProgramKey): string {
  return [
    k.stages,
    k.mode,
    k.wire,
    k.lights.join(','),
    k.maps,
    k.instanced,
    k.colors,
    k.doubleSided,
    k.orthographic,
    k.flatLights,
    k.skinned,
    k.morphed,
    k.shadows,
    k.catcher,
    k.depth,
    k.anisotropic,
    k.srgbOutput,
    k.flatMaterial,
  ].join('|');
}

/** A short name for a program's label and its errors. */
function describe(k: ProgramKey): string {
  const flags = `${k.anisotropic ? '+aniso' : ''}${k.doubleSided ? '+2sided' : ''}${k.orthographic ? '+ortho' : ''}${k.srgbOutput ? '' : '+linear'}${k.flatMaterial ? '+flat' : ''}${k.flatLights ? '+flatlights' : ''}`;
  if (k.stages !== null) return `stages${k.stages}:${k.mode}/${k.lights.join(',')}/maps${k.maps}${flags}`;
  if (k.depth)
    return `depth/${k.instanced === 1 ? 'inst' : 'single'}${k.skinned ? '+skin' : ''}${k.morphed ? '+morph' : ''}`;
  return `${k.mode}${k.wire ? '+wire' : ''}${k.shadows ? `+shadow${k.shadows}` : ''}${k.catcher ? '+catcher' : ''}/${k.lights.join(',')}/maps${k.maps}${flags}${k.instanced === 1 ? '+inst' : k.instanced === 2 ? '+merged' : ''}${k.colors ? '' : '+nocol'}${k.skinned === 1 ? '+skin' : k.skinned === 2 ? '+dqskin' : ''}${k.morphed ? '+morph' : ''}`;
}

/** The modes that light each fragment, which shadows darken. */
export const perFragment = (m: LightingMode) => m === 'three' || m === 'phong' || m === 'blinn';

/** The largest submesh, in triangles, whose program carries the lights flat. */
const FLAT_LIGHTS_MAX_TRIANGLES = 32768;

/**
 * Whether the mesh program copies the frame's lights flat to the fragments (LIGHT_VARYINGS
 * in shaders/modes.glsl): the per-fragment modes, a few lights, and room among the device's
 * varyings, counting each as a whole row of four, as the packing rules allow at worst.
 * Pixels are the same either way. Each triangle pays for the copies in its setup, so large
 * meshes, whose triangles are mostly small, read the block instead (docs/benchmarks.md).
 */
function lightVaryings(v: ProgramVariant, triangles: number, maxRows: number): boolean {
  const [directional, point, spot] = v.lights;
  if (
    (v.mode !== 'phong' && v.mode !== 'blinn' && v.mode !== 'three') ||
    directional > 2 ||
    point > 2 ||
    spot > 1 ||
    triangles > FLAT_LIGHTS_MAX_TRIANGLES
  )
    return false;
  // Position, normal, UVs, colour, barycentrics, the material's 4, the lights, eye and ambient.
  const rows =
    2 + (v.maps !== 0 ? 1 : 0) + (v.colors ? 1 : 0) + (v.wire ? 1 : 0) + 4 + directional * 2 + point * 3 + spot * 5 + 2;
  return rows <= maxRows;
}

/** A program the context restored that links and checks; false for one that did not come back. */
function restoredWell(p: GPUProgram): boolean {
  try {
    p.check();
    return true;
  } catch {
    return false;
  }
}

/** The renderer-wide settings a program is compiled under. */
export interface ProgramSettings {
  anisotropy: number;
  srgbOutput: boolean;
}

/**
 * The programs a renderer draws with, one per variant, made on first use. Made ones are
 * compiled at once and checked later where a caller collects them (`unchecked`), so a
 * frame that needs several hands them all to the driver before it waits on the first.
 */
export class ProgramVariants {
  private entries = new Map<string, Entry>();
  /** Programs whose compile, link and Frame block have been checked. */
  private verified = new WeakSet<GPUProgram>();
  private stageFiles: readonly ShaderFile[] | null = null;
  private stageSet = 0;
  private nextId = 1;
  /** caps.maxVaryingVectors when the cached programs were made. */
  private varyingsAtLink: number;
  /**
   * Material and lights go to the fragments as flat varyings (MATERIAL_VARYINGS,
   * LIGHT_VARYINGS) on software rasterisers, where reading uniforms per fragment is dear.
   * Elsewhere uniforms are cheap, and ANGLE on D3D11 adds a geometry shader to programs
   * with flat varyings (GL's provoking vertex); the pixels are the same either way.
   */
  private flatVaryings: boolean;

  constructor(
    private readonly ctx: GLContext,
    private readonly settings: () => ProgramSettings,
    private readonly createProgram: ProgramFactory,
  ) {
    this.varyingsAtLink = ctx.caps.maxVaryingVectors;
    this.flatVaryings = ctx.caps.softwareRasterizer;
  }

  get stages(): readonly ShaderFile[] | null {
    return this.stageFiles;
  }

  /**
   * Links the user's stage files at once, with no lights or maps, so errors reach the
   * caller rather than a frame; until new files link, the old ones stay in use.
   */
  setStages(files: readonly ShaderFile[] | null, mode: LightingMode): void {
    const next = files && files.length ? files.map((f) => ({ name: f.name, source: f.source })) : null;
    const previous = { files: this.stageFiles, set: this.stageSet };
    this.stageFiles = next;
    this.stageSet++;
    const v = this.variant(mode, false, [0, 0, 0], 0);
    let linked: GPUProgram | null = null;
    try {
      if (next) {
        linked = this.createProgram(this.ctx, next, this.options(this.key(v)));
        linked.compile();
        linked.check();
        checkFrameBlock(linked);
      }
    } catch (e) {
      linked?.dispose();
      this.stageFiles = previous.files;
      this.stageSet = previous.set;
      throw e;
    }
    for (const [index, e] of this.entries) {
      if (e.key.stages === null) continue;
      e.program.dispose();
      this.entries.delete(index);
    }
    if (linked) {
      const key = this.key(v);
      this.verified.add(linked);
      this.entries.set(keyIndex(key), { key, program: linked, id: this.nextId++ });
    }
  }

  /** The variant a small, single-sided mesh with colours gets for the given mode, overlay, lights and maps. */
  variant(mode: LightingMode, wire: boolean, lights: LightCounts, maps: number): ProgramVariant {
    const v: ProgramVariant = {
      mode,
      wire,
      lights,
      maps,
      instanced: 0,
      colors: true,
      doubleSided: false,
      orthographic: false,
      flatLights: false,
      skinned: 0,
      morphed: false,
      shadows: 0,
      catcher: false,
      depth: false,
    };
    v.flatLights = this.lightsFlat(v, 0);
    return v;
  }

  /** Whether a draw of `triangles` with this variant carries the lights flat (see lightVaryings). */
  lightsFlat(v: ProgramVariant, triangles: number): boolean {
    return !this.stageFiles && this.flatVaryings && lightVaryings(v, triangles, this.ctx.caps.maxVaryingVectors);
  }

  private key(v: ProgramVariant): ProgramKey {
    const { anisotropy, srgbOutput } = this.settings();
    // User stages may read aColor whatever the mesh has, and draw whole meshes, one at a time.
    const base = this.stageFiles && !v.depth ? { ...v, wire: false, instanced: 0 as const, colors: true } : v;
    return {
      ...base,
      stages: this.stageFiles && !v.depth ? this.stageSet : null,
      anisotropic: anisotropy > 1,
      srgbOutput,
      flatMaterial: this.flatVaryings,
    };
  }

  /**
   * The program for a draw of `triangles` of a geometry with a material, and how its
   * instances, if any, are drawn: merged into one index buffer where `mergeInstances` and
   * the data textures allow, else instanced.
   */
  forDraw(
    d: {
      geometry: Geometry;
      material: Material;
      triangles: number;
      instances: number;
      skinned?: 0 | 1 | 2;
      morphed?: boolean;
    },
    o: {
      mode: LightingMode;
      wireframe: boolean;
      lights: LightCounts;
      mergeInstances: boolean;
      orthographic: boolean;
      /** The frame's shadow map, for a mesh that receives shadows (0: none). */
      shadows?: 0 | 1 | 2;
      /** The shadow pass's depth program. */
      depth?: boolean;
    },
    unchecked: GPUProgram[],
  ): { program: GPUProgram; id: number; instanced: Instancing } {
    const instanced: Instancing = !d.instances
      ? 0
      : o.mergeInstances && mergeable(d.geometry, d.instances, this.ctx.caps.maxTextureSize * DATA_TEXTURE_WIDTH)
        ? 2
        : 1;
    // Meshes without vertex colours get programs that do not carry the (white) colour to the fragments.
    const v: ProgramVariant = {
      mode: o.mode,
      wire: o.wireframe && !this.stageFiles,
      lights: o.lights,
      maps: mapBits(d.material),
      instanced,
      colors: d.geometry.hasAttribute('aColor'),
      doubleSided: d.material.doubleSided,
      orthographic: o.orthographic,
      flatLights: false,
      skinned: !instanced && !this.stageFiles ? (d.skinned ?? 0) : 0,
      morphed: !!d.morphed && !instanced && !this.stageFiles,
      // Shadows darken the lights of the per-fragment modes, for the mode's own shaders.
      shadows: !this.stageFiles && !o.depth && perFragment(o.mode) ? (o.shadows ?? 0) : 0,
      catcher: !o.depth && d.material.shadowCatcher,
      depth: !!o.depth,
    };
    if (v.depth) Object.assign(v, { mode: 'unlit', wire: false, lights: [0, 0, 0], maps: 0, colors: false });
    v.flatLights = this.lightsFlat(v, d.triangles);
    return { ...this.get(v, unchecked), instanced };
  }

  /** The program and its id for a variant; one made here is checked now, or, with `unchecked`, added to it. */
  get(v: ProgramVariant, unchecked?: GPUProgram[]): { program: GPUProgram; id: number } {
    const key = this.key(v);
    const index = keyIndex(key);
    let entry = this.entries.get(index);
    if (!entry) {
      const files = key.depth
        ? [shaderFile('mesh.vert'), shaderFile('depth.frag')]
        : (this.stageFiles ?? [shaderFile('mesh.vert'), shaderFile('mesh.frag')]);
      const p = this.createProgram(this.ctx, files, this.options(key));
      p.compile();
      entry = { key, program: p, id: this.nextId++ };
      this.entries.set(index, entry);
      if (unchecked) unchecked.push(p);
      else this.finish(p);
    } else if (!this.verified.has(entry.program)) {
      // Made for a frame or prepare() that has not checked it yet.
      this.finish(entry.program);
    }
    return entry;
  }

  /**
   * Reads a program's compile and link results and its Frame block. A program that fails
   * leaves the cache, so the next frame makes it again and reports the same error at its
   * file and line, rather than a bare link failure.
   */
  finish(p: GPUProgram): void {
    if (this.verified.has(p)) return;
    try {
      p.check();
      checkFrameBlock(p);
      this.verified.add(p);
    } catch (e) {
      for (const [index, entry] of this.entries) if (entry.program === p) this.entries.delete(index);
      p.dispose();
      throw e;
    }
  }

  /** Compiles the programs for the given modes side by side, without blocking the page. */
  async compile(
    modes: readonly LightingMode[] = LIGHTING_MODES,
    o: { wireframe: boolean; lights?: LightCounts; maps?: number },
  ): Promise<void> {
    const pending: GPUProgram[] = [];
    for (const mode of modes) {
      const v = this.variant(mode, o.wireframe && !this.stageFiles, o.lights ?? [0, 0, 0], o.maps ?? 0);
      if (!this.entries.has(keyIndex(this.key(v)))) this.get(v, pending);
    }
    await Promise.all(pending.map((p) => p.ready()));
    for (const p of pending) this.finish(p);
  }

  private options(k: ProgramKey): ProgramOptions {
    const { lights } = k;
    const stages = k.stages !== null;
    return {
      defines: {
        MODE: MODE_DEFINE[k.mode],
        WIREFRAME: k.wire,
        NUM_DIRECTIONAL: lights[0],
        NUM_POINT: lights[1],
        NUM_SPOT: lights[2],
        MAPS: k.maps,
        HARDWARE_LOD: k.anisotropic,
        INSTANCED: k.instanced,
        SKINNED: k.skinned,
        MORPHED: k.morphed,
        VERTEX_COLORS: k.colors,
        DOUBLE_SIDED: k.doubleSided,
        ORTHOGRAPHIC: k.orthographic,
        SRGB_OUTPUT: k.srgbOutput,
        // The normal and UV views use no material; other stages need not write the varyings.
        MATERIAL_VARYINGS: !stages && k.flatMaterial && k.mode !== 'normals' && k.mode !== 'uv',
        LIGHT_VARYINGS: !stages && k.flatLights,
        SHADOWS: k.shadows,
        SHADOW_CATCHER: k.catcher,
      },
      includes: SHADER_FILES,
      attributeLocations: { ...ATTRIBUTE_LOCATIONS, ...INSTANCE_LOCATIONS },
      blockBindings: { Frame: FRAME_BINDING },
      label: `${stages ? 'stages' : 'mesh'} (${describe(k)})`,
    };
  }

  /**
   * After a context restore: the programs were chosen for the device before (flat lights by
   * its varyings). Where it now has fewer, they are made again for it at the next frame, as
   * is any program that did not come back.
   */
  restored(): void {
    const fewer = this.ctx.caps.maxVaryingVectors < this.varyingsAtLink;
    for (const [index, { program }] of this.entries) {
      if (!fewer && restoredWell(program)) continue;
      program.dispose();
      this.entries.delete(index);
    }
    this.varyingsAtLink = this.ctx.caps.maxVaryingVectors;
    this.flatVaryings = this.ctx.caps.softwareRasterizer;
  }

  clear(): void {
    this.entries.clear();
  }
}

function checkFrameBlock(p: GPUProgram): void {
  const block = p.uniformBlocks.get('Frame');
  if (block && block.size !== FRAME_BYTES) {
    throw new ValoError(
      'FRAME_LAYOUT',
      `shaders/frame.glsl's Frame block is ${block.size} bytes but the renderer packs ${FRAME_BYTES}; keep them in step.`,
    );
  }
}

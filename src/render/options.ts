// What a Renderer is made with, and the counters of its last frame.
import type { ContextOptions } from '../gl/context.js';
import type { ProgramFactory } from '../gl/program.js';
import type { GLStats } from '../gl/stats.js';
import type { LightingMode } from './modes.js';
import type { ShadowMaps } from './shadows.js';

export interface RendererOptions extends ContextOptions {
  /**
   * Multisample antialiasing (MSAA_SAMPLES a pixel): each frame is drawn into a multisampled target and
   * resolved into the canvas or the frame's target (the canvas itself is never asked for
   * multisampling, so the pixels are the same on every engine). The viewer, `valo render`,
   * valo/testing and the gl engine turn it on; off by default here. `Renderer.antialias`
   * changes it between frames.
   */
  antialias?: boolean;
  /**
   * Shadow maps: the first directional light with `castShadow` (else the first spot light)
   * darkens what its casters hide from it, in the per-fragment modes (three, phong, blinn),
   * on the nodes that receive shadows; a `shadowCatcher` material shows them on the ground.
   * PCF over 3×3 texels, the light's camera fitted to what the frame shows. Default false.
   */
  shadows?: boolean;
  /** Texels a side of the shadow map; default 1024. */
  shadowMapSize?: number;
  /**
   * What draws them: `shadowMaps` from valo. Without it `shadows` warns once and draws
   * none, and an app that never draws shadows ships none of their code.
   */
  shadowMaps?: ShadowMaps;
  mode?: LightingMode;
  /** Barycentric wireframe drawn over the shaded surface. */
  wireframe?: boolean;
  /** Clear colour, RGBA in 0..1 as shown on screen. */
  background?: [number, number, number, number];
  /** Encode output as sRGB; lighting is computed in linear space either way. Default true. */
  srgbOutput?: boolean;
  /** Skip meshes whose world bounds are outside the view. Default true. */
  frustumCulling?: boolean;
  /**
   * Anisotropic filtering for material maps, up to the device's maximum. Default 1 (off):
   * its sample pattern is left to each implementation, so frames would differ by device.
   */
  anisotropy?: number;
  /**
   * Leave out, on the CPU, the triangles of large meshes that face away or cover no pixel,
   * keeping the picture bit for bit. `auto` (default) does it where the device rasterises in software
   * (SwiftShader, llvmpipe), which pays for every triangle it is handed; a GPU culls them
   * for nothing.
   */
  cpuCulling?: boolean | 'auto';
  /**
   * Draw repeated meshes as one index buffer over all their copies, rather than with
   * drawElementsInstanced (src/render/merging.ts). `auto` (default) does it where the device
   * rasterises in software: SwiftShader runs each instance as a draw of its own.
   */
  mergeInstances?: boolean | 'auto';
  /**
   * Store sRGB colour maps (diffuse, specular, emissive) block-compressed (`Texture`'s
   * `compress`): S3TC where the device has it, BC1 an eighth of RGBA8's memory and BC3
   * (alpha that varies) a quarter; else ETC2 for opaque maps (phones). Lossy (docs/api.md,
   * "Compressed textures", gives the quality and the encode times); normal, bump and
   * opacity maps stay exact. Encoded on the CPU: by `prepare()` a slice at a time, else at
   * the first draw. Default false.
   */
  compressTextures?: boolean;
  /**
   * Where skinned meshes are deformed each frame: `gpu`, in the vertex shader from a bone
   * texture (linear blending; dual-quaternion skins and the wireframe overlay take the CPU);
   * `cpu`, valo's reference deformation (scene/deform.ts), uploaded each frame it changes.
   * `auto` (default) is `cpu` where the device rasterises in software (SwiftShader, llvmpipe):
   * the CPU's positions let `cpuCulling` drop what faces away or covers no pixel, which pays
   * for the deformation several times over there, though the page's thread then does it;
   * `gpu` elsewhere (docs/benchmarks.md, the animation rows).
   */
  skinning?: 'gpu' | 'cpu' | 'auto';
  /**
   * Makes the renderer's programs. The default links vertex and fragment shaders only, so
   * setStages() with .tesc, .tese or .geom files throws STAGE_UNSUPPORTED; pass
   * `createProgram` from valo/stages to run those stages (by emulation on WebGL2).
   */
  createProgram?: ProgramFactory;
}

/** The last frame's real GL calls, plus what the draw list did. */
export interface RenderStats extends GLStats {
  /** Submesh draws that passed culling. */
  objects: number;
  culled: number;
  /** Triangles left out before the draw (`cpuCulling`): facing away, or covering no pixel. */
  cpuCulled: number;
}

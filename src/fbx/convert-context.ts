// What a conversion of FBXLoader's output works with (convert.ts and the converters of its
// geometry, materials, lights and cameras), and the texture requests it hands the loader.
import type { Limits } from '../limits.js';
import type { Material, MaterialMaps } from '../scene/material.js';
import type { Diagnostics } from './diagnostics.js';
import type { FBXNode } from './fbx-tree.js';
import type { GeometryInfo } from './preflight.js';
import type { SkinDeformer } from './skin.js';
import type { ModelTransformInfo } from './transform.js';

/** A map slot waiting for its image; the loader resolves it after conversion. */
export interface TextureRequest {
  /** What FBXLoader asked for: a file name or path, or a blob:/data: URL for embedded images. */
  url: string;
  material: Material;
  slot: keyof MaterialMaps;
  wrapS: 'repeat' | 'clamp' | 'mirror';
  wrapT: 'repeat' | 'clamp' | 'mirror';
}

export interface ConvertContext {
  file: string;
  diagnostics: Diagnostics;
  geometries: GeometryInfo[];
  /** The file's Geometry node by id, for what FBXLoader does not keep (subdivision). */
  geometryNode?: (id: string) => FBXNode | undefined;
  /** Blend shape channels' stored weights (DeformPercent, 0..100), by channel name. */
  morphWeights?: Map<string, number>;
  /** What FBXLoader leaves out of each model's transform, by its id (src/fbx/transform.ts). */
  models?: Map<string, ModelTransformInfo>;
  /** Skin deformers by geometry id (src/fbx/skin.ts), to draw skinned meshes in their stored pose. */
  skins?: Map<string, SkinDeformer>;
  /** The tool that wrote the file, as the preflight names it. */
  exporter?: string;
  /** The file animates blend shapes: meshes with them draw a copy their weights can deform. */
  animatedMorphs?: boolean;
  /** The load's budgets (src/limits.ts); the defaults where absent. */
  limits?: Limits;
}

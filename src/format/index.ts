/**
 * valo/format: .valo scenes written and read, without parsing FBX (native/FORMAT.md).
 *
 * @module valo/format
 */
export {
  writeValo,
  readValo,
  isValoFile,
  imagePixels,
  VALO_VERSION,
  VALO_READS,
  CURVE_KEY_BYTES,
  type ValoDocument,
  type ValoClip,
  type ValoCurve,
  type ValoRig,
  type ValoTriple,
  type ValoView,
  type ValoNode,
  type ValoMesh,
  type ValoMaterial,
  type ValoTexture,
  type ValoLight,
  type ValoCamera,
  type MapSlot,
  type WriteValoOptions,
  type ReadValoResult,
} from './valo-file.js';
export { VALO_LIMITS } from './valo-limits.js';

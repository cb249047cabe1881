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
  VALO_LIMITS,
  type ValoDocument,
  type WriteValoOptions,
  type ReadValoResult,
} from './valo-file.js';

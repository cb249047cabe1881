// Mirrors src/image/compress.ts: a texture's blocks made on the CPU, in the format the device
// takes for the image, level 0 and its mip chain (the given one, or one built here).
#pragma once
#include <cstdint>
#include <optional>

#include "gl/texture.h"

namespace valo {

/** S3TC where the device has it (BC3 where alpha varies), else ETC2 for opaque images; nothing where none fits. */
std::optional<BlockFormat> blockFormatOn(const BlockCaps& caps, ColorSpace colorSpace, const std::uint8_t* pixels, int width, int height);

/** The blocks, for TextureOptions::encoder; throws ValoError TEXTURE_MIPS for a given level of the wrong size. */
std::optional<TextureBlocks> encodeTextureSync(const BlockCaps& caps, const std::uint8_t* pixels, int width, int height, const EncodeOptions& o);

}  // namespace valo

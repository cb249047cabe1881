// Mirrors src/image/bc.ts: S3TC block compression, BC1 for opaque images and BC3 where alpha
// varies, byte for byte the same blocks as the TS core (tests/unit/bc.test.ts and
// native/tests/bc_test.cpp hold both to one digest); ETC2 RGB (image/etc.h) for devices
// without S3TC.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gl/texture.h"

namespace valo {

/** Bytes of one mip level: 8 (BC1, ETC2) or 16 (BC3) per 4x4 block, partial blocks whole. */
std::size_t blockByteLength(int width, int height, BlockFormat format);
/** BC3 where some texel is not fully opaque, BC1 otherwise. */
BlockFormat blockFormatFor(const std::uint8_t* rgba, int width, int height);
/** Compresses RGBA8 pixels (top row first) to blocks, row by row of blocks. */
std::vector<std::uint8_t> encodeBlocks(const std::uint8_t* rgba, int width, int height, BlockFormat format);

}  // namespace valo

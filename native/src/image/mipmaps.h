// Mirrors src/image/mipmaps.ts: a mip chain built on the CPU with a 2x2 box filter, in linear
// light for sRGB images. .valo files carry theirs; this one is for textures made without
// one that are compressed (image/bc.h), which cannot have the GPU build their levels.
#pragma once
#include <cstdint>
#include <vector>

#include "gl/image_source.h"

namespace valo {

/** An sRGB-encoded channel (0..1) in linear light. */
double srgbToLinear(double c);

/** Levels 1 and down to 1x1 of RGBA8 `pixels`; each is max(1, size / 2) of the one above. */
std::vector<std::vector<std::uint8_t>> buildMipChain(const std::uint8_t* pixels, int width, int height, ColorSpace colorSpace);

}  // namespace valo

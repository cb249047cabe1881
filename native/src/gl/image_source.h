// Mirrors src/gl/image-source.ts: what a texture is made from, RGBA8 pixels top row first,
// and their colour space. The GL layer uploads these; the codecs that make them are in
// image/.
#pragma once
#include <cstdint>
#include <vector>

namespace valo {

struct RawImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;
};

/** Srgb colour maps are decoded to linear by the sampler; data maps (normals, masks) stay Linear. */
enum class ColorSpace { Srgb, Linear };

}  // namespace valo

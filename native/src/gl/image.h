// Mirrors src/gl/image.ts: images as RGBA8, top row first. PNG files are written with libpng;
// decoding (PNG, JPEG, BMP, GIF, TGA, for models loaded through Assimp) uses stb_image.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace valo {

struct RawImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;
};

/** Writes RGBA8 pixels, top row first, as a PNG file; throws ValoError on failure. */
void writePng(const std::string& path, const std::uint8_t* rgba, int width, int height);
/** Decodes image bytes to RGBA8; throws ValoError naming `name` when it cannot. */
RawImage decodeImage(const std::uint8_t* bytes, std::size_t length, const std::string& name);

}  // namespace valo

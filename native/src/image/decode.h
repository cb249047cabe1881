// Mirrors src/image/decode.ts: image bytes to RGBA8, top row first, with stb_image (PNG,
// JPEG, BMP, GIF, TGA, for models loaded through Assimp); and PNG files written with libpng,
// which the TS core leaves to its command line (src/cli/node-images.ts).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gl/image_source.h"

namespace valo {

/** Writes RGBA8 pixels, top row first, as a PNG file; throws ValoError on failure. */
void writePng(const std::string& path, const std::uint8_t* rgba, int width, int height);
/** Decodes image bytes to RGBA8; throws ValoError naming `name` when it cannot. */
RawImage decodeImage(const std::uint8_t* bytes, std::size_t length, const std::string& name);

}  // namespace valo

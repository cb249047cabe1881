// Mirrors src/image/decode.ts: image bytes to RGBA8, top row first, with stb_image (PNG,
// JPEG, BMP, GIF, TGA, for models loaded through Assimp); and PNG files written with libpng,
// which the TS core leaves to its command line (src/cli/node-images.ts).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fbx/limits.h"
#include "gl/image_source.h"

namespace valo {

/** Writes RGBA8 pixels, top row first, as a PNG file; throws ValoError on failure. */
void writePng(const std::string& path, const std::uint8_t* rgba, int width, int height);
/** The size an image's header declares, before any pixel is decoded (as src/image/image-size.ts); {0, 0} where none is read. */
std::pair<std::uint64_t, std::uint64_t> declaredImageSize(const std::uint8_t* bytes, std::size_t length);
/** Decodes image bytes to RGBA8; throws ValoError naming `name` when it cannot, FBX_LIMIT past texturePixels. */
RawImage decodeImage(const std::uint8_t* bytes, std::size_t length, const std::string& name, const Limits& limits = {});

}  // namespace valo

// Mirrors src/render/height-map.ts: the height texture user stage files sample as
// `uHeightMap` (see Renderer::setStages). Both cores make the same pixels.
#pragma once
#include <cstdint>
#include <vector>

namespace valo {

constexpr int HEIGHT_MAP_SIZE = 128;

/**
 * HEIGHT_MAP_SIZE² RGBA8 pixels, row 0 first: for pixel (x, y), h = min(255, tri(x) · tri(y))
 * with tri(t) = |(t & 31) − 16|, so a grid of 4 × 4 bumps; R = G = B = h, A = 255.
 */
std::vector<std::uint8_t> heightMapPixels();

}  // namespace valo

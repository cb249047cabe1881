// Mirrors src/image/etc.ts: ETC2 RGB blocks in ETC1's individual and differential modes, for
// devices without S3TC, byte for byte the TS core's (native/tests/bc_test.cpp).
#pragma once
#include <cstdint>

namespace valo {

/** Encodes rows of blocks [from, to) of opaque RGBA8 pixels (top row first) as ETC2 RGB into `out`. */
void encodeEtcRows(const std::uint8_t* rgba, int width, int height, std::uint8_t* out, int from, int to);

}  // namespace valo

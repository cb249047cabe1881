#include "image/mipmaps.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace valo {

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

namespace {
const std::array<double, 256>& toLinear() {
  static const auto table = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = srgbToLinear(i / 255.0);
    return t;
  }();
  return table;
}

std::uint8_t toSrgbByte(double linear) {
  const double c = linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, std::floor(c * 255 + 0.5))));
}
}  // namespace

std::vector<std::vector<std::uint8_t>> buildMipChain(const std::uint8_t* pixels, int width, int height, ColorSpace colorSpace) {
  std::vector<std::vector<std::uint8_t>> levels;
  const auto& lin = toLinear();
  const bool srgb = colorSpace == ColorSpace::Srgb;
  const std::uint8_t* src = pixels;
  int sw = width, sh = height;
  while (sw > 1 || sh > 1) {
    const int w = std::max(1, sw >> 1), h = std::max(1, sh >> 1);
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    // A dimension already at 1 is not halved: its one texel is used twice.
    const int sx = sw > 1 ? 1 : 0, sy = sh > 1 ? 1 : 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int x0 = x * 2 * sx, y0 = y * 2 * sy;
        const std::size_t at[4] = {
            (static_cast<std::size_t>(y0) * sw + x0) * 4,
            (static_cast<std::size_t>(y0) * sw + x0 + sx) * 4,
            (static_cast<std::size_t>(y0 + sy) * sw + x0) * 4,
            (static_cast<std::size_t>(y0 + sy) * sw + x0 + sx) * 4,
        };
        const std::size_t o = (static_cast<std::size_t>(y) * w + x) * 4;
        for (int c = 0; c < 3; ++c) {
          if (srgb) {
            double sum = 0;
            for (const auto i : at) sum += lin[src[i + c]];
            out[o + c] = toSrgbByte(sum / 4);
          } else {
            int sum = 0;
            for (const auto i : at) sum += src[i + c];
            out[o + c] = static_cast<std::uint8_t>((sum + 2) >> 2);
          }
        }
        int alpha = 0;
        for (const auto i : at) alpha += src[i + 3];
        out[o + 3] = static_cast<std::uint8_t>((alpha + 2) >> 2);
      }
    levels.push_back(std::move(out));
    src = levels.back().data();
    sw = w;
    sh = h;
  }
  return levels;
}

}  // namespace valo

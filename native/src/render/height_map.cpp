#include "render/height_map.h"

#include <algorithm>
#include <cstdlib>

namespace valo {

std::vector<std::uint8_t> heightMapPixels() {
  const auto tri = [](int t) { return std::abs((t & 31) - 16); };
  std::vector<std::uint8_t> out(static_cast<size_t>(HEIGHT_MAP_SIZE) * HEIGHT_MAP_SIZE * 4);
  for (int y = 0; y < HEIGHT_MAP_SIZE; ++y) {
    for (int x = 0; x < HEIGHT_MAP_SIZE; ++x) {
      const auto h = static_cast<std::uint8_t>(std::min(255, tri(x) * tri(y)));
      std::uint8_t* p = &out[(static_cast<size_t>(y) * HEIGHT_MAP_SIZE + x) * 4];
      p[0] = p[1] = p[2] = h;
      p[3] = 255;
    }
  }
  return out;
}

}  // namespace valo

#include "render/frustum.h"

#include <cmath>

namespace valo {

std::array<double, 24> frustumFromMatrix(const glm::mat4& m) {
  std::array<double, 24> out{};
  for (int p = 0; p < 6; ++p) {
    const int axis = p >> 1;
    const double sign = (p & 1) ? -1 : 1;
    double len = 0;
    for (int i = 0; i < 4; ++i) {
      out[p * 4 + i] = static_cast<double>(m[i][3]) + sign * m[i][axis];
      if (i < 3) len += out[p * 4 + i] * out[p * 4 + i];
    }
    len = std::sqrt(len);
    if (len == 0) len = 1;
    for (int i = 0; i < 4; ++i) out[p * 4 + i] /= len;
  }
  return out;
}

bool boundsInFrustum(const std::array<double, 24>& f, const Bounds& b) {
  for (int p = 0; p < 6; ++p) {
    const double a = f[p * 4], bb = f[p * 4 + 1], c = f[p * 4 + 2], d = f[p * 4 + 3];
    const double x = a >= 0 ? b.max.x : b.min.x, y = bb >= 0 ? b.max.y : b.min.y, z = c >= 0 ? b.max.z : b.min.z;
    if (a * x + bb * y + c * z + d < 0) return false;
  }
  return true;
}

}  // namespace valo

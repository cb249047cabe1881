#include "scene/bounds.h"

#include "scene/math.h"

namespace valo {

Bounds transformBounds(const Bounds& b, const glm::mat4& m) {
  Bounds out;
  if (b.empty()) return out;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
    out.expand(math::transformPoint(p, m));
  }
  return out;
}

glm::vec3 boundsCenter(const Bounds& b) {
  // gl-matrix's vec3.lerp at 0.5, in double.
  auto mid = [](double a, double c) { return static_cast<float>(a + 0.5 * (c - a)); };
  return {mid(b.min.x, b.max.x), mid(b.min.y, b.max.y), mid(b.min.z, b.max.z)};
}

double boundsRadius(const Bounds& b) { return b.empty() ? 0 : math::distance(b.min, b.max) / 2; }

}  // namespace valo

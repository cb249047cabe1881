// Mirrors src/scene/bounds.ts: axis-aligned boxes; empty boxes have min > max.
#pragma once
#include <limits>

#include <glm/glm.hpp>

namespace valo {

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};
  bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
  void expand(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void unite(const Bounds& b) {
    if (b.empty()) return;
    expand(b.min);
    expand(b.max);
  }
};

/** The box around the 8 corners of `b` moved by `m`. */
Bounds transformBounds(const Bounds& b, const glm::mat4& m);
glm::vec3 boundsCenter(const Bounds& b);
/** Half the diagonal. */
double boundsRadius(const Bounds& b);

}  // namespace valo

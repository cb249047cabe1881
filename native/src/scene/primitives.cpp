#include "scene/primitives.h"

#include <cstring>

#include "gl/gl.h"

namespace valo {

std::shared_ptr<Geometry> createPlane(double width, double height, int segments) {
  auto g = std::make_shared<Geometry>();
  const int row = segments + 1;
  // Interleaved as Geometry.fromAttributes does: aPosition, aNormal, aUv, floats.
  constexpr GLsizei stride = (3 + 3 + 2) * 4;
  g->layout = {stride, {{"aPosition", 3, GL_FLOAT, false, 0}, {"aNormal", 3, GL_FLOAT, false, 12}, {"aUv", 2, GL_FLOAT, false, 24}}};
  g->vertexCount = static_cast<std::int64_t>(row) * row;
  std::vector<float> v;
  for (int y = 0; y <= segments; ++y) {
    for (int x = 0; x <= segments; ++x) {
      const double u = static_cast<double>(x) / segments, w = static_cast<double>(y) / segments;
      const glm::vec3 p(static_cast<float>((u - 0.5) * width), static_cast<float>((w - 0.5) * height), 0.0f);
      v.insert(v.end(), {p.x, p.y, p.z, 0, 0, 1, static_cast<float>(u), static_cast<float>(w)});
      g->bounds.expand(p);
    }
  }
  g->vertices.resize(v.size() * 4);
  std::memcpy(g->vertices.data(), v.data(), g->vertices.size());
  std::vector<std::uint16_t> indices;
  for (int y = 0; y < segments; ++y) {
    for (int x = 0; x < segments; ++x) {
      const int a = y * row + x;
      for (const int i : {a, a + 1, a + row + 1, a, a + row + 1, a + row}) indices.push_back(static_cast<std::uint16_t>(i));
    }
  }
  g->indexType = GL_UNSIGNED_SHORT;
  g->indexCount = static_cast<std::int64_t>(indices.size());
  g->indices.resize(indices.size() * 2);
  std::memcpy(g->indices.data(), indices.data(), g->indices.size());
  return g;
}

}  // namespace valo

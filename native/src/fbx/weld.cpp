#include "fbx/weld.h"

#include <cstring>

namespace valo {

std::size_t meshLayout(Geometry& g, bool uv, bool color) {
  GLuint offset = 0;
  g.layout.attributes.push_back({"aPosition", 3, GL_FLOAT, false, offset});
  offset += 12;
  g.layout.attributes.push_back({"aNormal", 3, GL_FLOAT, false, offset});
  offset += 12;
  if (uv) g.layout.attributes.push_back({"aUv", 2, GL_FLOAT, false, offset}), offset += 8;
  if (color) g.layout.attributes.push_back({"aColor", 4, GL_FLOAT, false, offset}), offset += 16;
  g.layout.stride = static_cast<GLsizei>(offset);
  return offset / 4;
}

void packGeometry(Geometry& g, const std::vector<float>& vertices, std::size_t floats, const std::vector<std::uint32_t>& indices) {
  g.vertexCount = static_cast<std::int64_t>(vertices.size() / floats);
  g.vertices.resize(vertices.size() * 4);
  std::memcpy(g.vertices.data(), vertices.data(), g.vertices.size());
  g.indexCount = static_cast<std::int64_t>(indices.size());
  if (g.vertexCount <= 0x10000) {
    g.indexType = GL_UNSIGNED_SHORT;
    g.indices.resize(indices.size() * 2);
    for (std::size_t i = 0; i < indices.size(); ++i) {
      const auto s = static_cast<std::uint16_t>(indices[i]);
      std::memcpy(&g.indices[i * 2], &s, 2);
    }
  } else {
    g.indexType = GL_UNSIGNED_INT;
    g.indices.resize(indices.size() * 4);
    std::memcpy(g.indices.data(), indices.data(), g.indices.size());
  }
}

}  // namespace valo

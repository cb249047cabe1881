#include "render/wireframe.h"

#include <cstring>

namespace valo {

std::vector<std::uint8_t> expandForWireframe(const Geometry& g, VertexLayout& layout) {
  const size_t inStride = static_cast<size_t>(g.layout.stride), stride = inStride + 12;
  const auto count = static_cast<size_t>(g.indexCount);
  std::vector<std::uint8_t> out(count * stride);
  for (size_t i = 0; i < count; ++i) {
    std::uint32_t v;
    if (g.indexType == GL_UNSIGNED_INT) std::memcpy(&v, &g.indices[i * 4], 4);
    else {
      std::uint16_t s;
      std::memcpy(&s, &g.indices[i * 2], 2);
      v = s;
    }
    std::memcpy(&out[i * stride], &g.vertices[static_cast<size_t>(v) * inStride], inStride);
    float bary[3] = {i % 3 == 0 ? 1.f : 0.f, i % 3 == 1 ? 1.f : 0.f, i % 3 == 2 ? 1.f : 0.f};
    std::memcpy(&out[i * stride + inStride], bary, 12);
  }
  layout = g.layout;
  layout.stride = static_cast<GLsizei>(stride);
  layout.attributes.push_back({"aBarycentric", 3, GL_FLOAT, false, static_cast<GLuint>(g.layout.stride)});
  return out;
}

}  // namespace valo

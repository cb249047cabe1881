#include "gl/vertex_array.h"

namespace valo {

VertexArray::VertexArray(const VertexLayout& layout, const Buffer& vertices, const Buffer* indices, const std::map<std::string, GLint>& locations) {
  glCreateVertexArrays(1, &handle_);
  glVertexArrayVertexBuffer(handle_, 0, vertices.handle(), 0, layout.stride);
  for (const auto& a : layout.attributes) {
    const auto it = locations.find(a.name);
    if (it == locations.end() || it->second < 0) continue;  // the program does not use it
    const auto loc = static_cast<GLuint>(it->second);
    glEnableVertexArrayAttrib(handle_, loc);
    glVertexArrayAttribFormat(handle_, loc, a.size, a.type, a.normalized, a.offset);
    glVertexArrayAttribBinding(handle_, loc, 0);
  }
  if (indices) glVertexArrayElementBuffer(handle_, indices->handle());
}

VertexArray::~VertexArray() {
  if (handle_) glDeleteVertexArrays(1, &handle_);
}

}  // namespace valo

#include "gl/vertex_array.h"

namespace valo {

VertexArray::VertexArray(const VertexLayout& layout, const Buffer& vertices, const Buffer* indices, const std::map<std::string, GLint>& locations) {
  glGenVertexArrays(1, &handle_);
  glBindVertexArray(handle_);
  glBindBuffer(GL_ARRAY_BUFFER, vertices.handle());
  for (const auto& a : layout.attributes) {
    const auto it = locations.find(a.name);
    if (it == locations.end() || it->second < 0) continue;  // the program does not use it
    const auto loc = static_cast<GLuint>(it->second);
    const auto* offset = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(a.offset));
    glEnableVertexAttribArray(loc);
    if (a.integer) glVertexAttribIPointer(loc, a.size, a.type, layout.stride, offset);
    else glVertexAttribPointer(loc, a.size, a.type, a.normalized ? GL_TRUE : GL_FALSE, layout.stride, offset);
  }
  if (indices) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices->handle());
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

VertexArray::~VertexArray() {
  if (handle_) glDeleteVertexArrays(1, &handle_);
}

}  // namespace valo

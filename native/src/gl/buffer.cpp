#include "gl/buffer.h"

namespace valo {

Buffer::Buffer(BufferKind kind, const void* data, std::size_t bytes, GLenum indexType) : kind_(kind), bytes_(bytes), indexType_(indexType) {
  // Bind-to-edit rather than direct state access, so one source serves GL 4.5 and WebGL2.
  // Vertex array 0 is bound first: an index buffer must not land in someone's vertex array.
  // WebGL2 also ties a buffer to the kind of target it is first bound to.
  glGenBuffers(1, &handle_);
  const GLenum target = kind == BufferKind::Index ? GL_ELEMENT_ARRAY_BUFFER : kind == BufferKind::Uniform ? GL_UNIFORM_BUFFER : GL_ARRAY_BUFFER;
  if (kind == BufferKind::Index) glBindVertexArray(0);
  glBindBuffer(target, handle_);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, kind == BufferKind::Uniform ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  glBindBuffer(target, 0);
}

void Buffer::update(const void* data, std::size_t bytes) {
  const GLenum target = kind_ == BufferKind::Uniform ? GL_UNIFORM_BUFFER : kind_ == BufferKind::Index ? GL_ELEMENT_ARRAY_BUFFER : GL_ARRAY_BUFFER;
  if (kind_ == BufferKind::Index) glBindVertexArray(0);
  glBindBuffer(target, handle_);
  glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
  glBindBuffer(target, 0);
}

Buffer::Buffer(Buffer&& other) noexcept : handle_(other.handle_), kind_(other.kind_), bytes_(other.bytes_), indexType_(other.indexType_) { other.handle_ = 0; }

Buffer::~Buffer() {
  if (handle_) glDeleteBuffers(1, &handle_);
}

}  // namespace valo

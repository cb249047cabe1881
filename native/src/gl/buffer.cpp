#include "gl/buffer.h"

namespace valo {

Buffer::Buffer(BufferKind kind, const void* data, std::size_t bytes, GLenum indexType) : kind_(kind), bytes_(bytes), indexType_(indexType) {
  // Direct state access: no binding to disturb, so index buffers cannot land in a bound vertex array.
  glCreateBuffers(1, &handle_);
  glNamedBufferData(handle_, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
}

Buffer::Buffer(Buffer&& other) noexcept : handle_(other.handle_), kind_(other.kind_), bytes_(other.bytes_), indexType_(other.indexType_) { other.handle_ = 0; }

Buffer::~Buffer() {
  if (handle_) glDeleteBuffers(1, &handle_);
}

}  // namespace valo

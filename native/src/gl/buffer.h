// Mirrors src/gl/buffer.ts: a GPU buffer that owns its GL object.
#pragma once
#include "gl/gl.h"

#include <cstddef>

namespace valo {

enum class BufferKind { Vertex, Index, Uniform };

class Buffer {
 public:
  /** Static data (dynamic for uniform buffers); for index buffers `indexType` is GL_UNSIGNED_SHORT or GL_UNSIGNED_INT. */
  Buffer(BufferKind kind, const void* data, std::size_t bytes, GLenum indexType = 0);
  ~Buffer();
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&& other) noexcept;

  /** Replaces the first `bytes` of the contents (the frame's uniform block, say). Unbinds its target. */
  void update(const void* data, std::size_t bytes);
  GLuint handle() const { return handle_; }
  BufferKind kind() const { return kind_; }
  GLenum indexType() const { return indexType_; }
  std::size_t byteLength() const { return bytes_; }

 private:
  GLuint handle_ = 0;
  BufferKind kind_;
  std::size_t bytes_;
  GLenum indexType_;
};

}  // namespace valo

// Mirrors src/gl/vertex-array.ts: a vertex array from a layout description, each attribute
// wired to the location of the same-named program attribute.
#pragma once
#include "gl/gl.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gl/buffer.h"

namespace valo {

struct VertexAttribute {
  std::string name;
  GLint size;
  GLenum type;  // GL_FLOAT, GL_UNSIGNED_SHORT, ...
  bool normalized;
  GLuint offset;
  /** Read as an integer in the shader (ivec/uvec). */
  bool integer = false;
};

struct VertexLayout {
  GLsizei stride;
  std::vector<VertexAttribute> attributes;
};

class VertexArray {
 public:
  VertexArray(const VertexLayout& layout, const Buffer& vertices, const Buffer* indices, const std::map<std::string, GLint>& locations);
  ~VertexArray();
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;

  GLuint handle() const { return handle_; }
  void bind() const { glBindVertexArray(handle_); }

 private:
  GLuint handle_ = 0;
};

}  // namespace valo

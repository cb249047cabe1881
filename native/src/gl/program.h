// Mirrors src/gl/program.ts: a program from shader files, the stage taken from each
// extension, all five stages on OpenGL 4.5, errors with the user's file and line.
#pragma once
#include <epoxy/gl.h>

#include <map>
#include <string>
#include <vector>

#include "gl/shader_source.h"

namespace valo {

struct ProgramOptions {
  std::vector<std::pair<std::string, std::string>> defines;
  std::map<std::string, std::string> includes;
  std::string label;
};

struct UniformInfo {
  GLint location;
  GLenum type;
  GLint size;
};

class Program {
 public:
  Program(const std::vector<ShaderFile>& files, const ProgramOptions& options = {});
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program(Program&& other) noexcept;

  GLuint handle() const { return handle_; }
  const std::vector<ShaderStage>& stages() const { return stages_; }
  const std::map<std::string, UniformInfo>& uniforms() const { return uniforms_; }
  const std::map<std::string, GLint>& attributes() const { return attributes_; }
  void use() const { glUseProgram(handle_); }

 private:
  void reflect();
  GLuint handle_ = 0;
  std::vector<ShaderStage> stages_;
  std::map<std::string, UniformInfo> uniforms_;
  std::map<std::string, GLint> attributes_;
};

}  // namespace valo

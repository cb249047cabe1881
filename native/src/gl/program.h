// Mirrors src/gl/program.ts: a program from shader files, the stage taken from each
// extension, all five stages on OpenGL 4.5, errors with the user's file and line.
#pragma once
#include "gl/gl.h"

#include <map>
#include <string>
#include <vector>

#include "gl/shader_source.h"

namespace valo {

struct ProgramOptions {
  std::vector<std::pair<std::string, std::string>> defines;
  std::map<std::string, std::string> includes;
  std::string label;
  /** Bound before linking, so one vertex array fits every program (as in the TS core). */
  std::map<std::string, GLuint> attributeLocations;
  /** Uniform block name to binding point. */
  std::map<std::string, GLuint> blockBindings;
  /** Outputs captured by transform feedback, interleaved in this order into one buffer. */
  std::vector<std::string> transformFeedbackVaryings;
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

  // Uniform setters for the bound program. Like the TS core, each compares with the value
  // it last sent and skips the call when nothing changed; they return whether GL was called.
  bool setUniform(const std::string& name, float v);
  bool setUniform(const std::string& name, int v);
  bool setUniform(const std::string& name, const float* values, int count);  // vec2..4, mat3, mat4 by the uniform's type
  /** The texture unit of a sampler uniform (units are given out at link time), or -1. */
  int samplerUnit(const std::string& name) const;
  /** Size in bytes of a uniform block, or -1 if the program has none by that name. */
  GLint uniformBlockSize(const std::string& name) const;
  /** Real uniform uploads since the program was made. */
  int uniformUploads() const { return uploads_; }

 private:
  void reflect();
  GLuint handle_ = 0;
  std::vector<ShaderStage> stages_;
  std::map<std::string, UniformInfo> uniforms_;
  std::map<std::string, GLint> attributes_;
  std::map<std::string, std::vector<float>> uniformValues_;
  std::map<std::string, int> samplerUnits_;
  int uploads_ = 0;
};

}  // namespace valo

#include "gl/program.h"

#include <algorithm>
#include <memory>

#include "errors.h"

namespace valo {

namespace {

GLenum glStage(ShaderStage s, const std::string& file) {
  switch (s) {
    case ShaderStage::Vertex: return GL_VERTEX_SHADER;
    case ShaderStage::Fragment: return GL_FRAGMENT_SHADER;
#ifdef VALO_GLES
    default:
      throw ShaderError("SHADER_STAGE", file + ": WebGL2 has no " + stageName(s) + " stage; the TypeScript core emulates it (src/stages), the web build of the twin does not.", stageName(s), file, 0, "", "");
#else
    case ShaderStage::TessControl: return GL_TESS_CONTROL_SHADER;
    case ShaderStage::TessEvaluation: return GL_TESS_EVALUATION_SHADER;
    case ShaderStage::Geometry: return GL_GEOMETRY_SHADER;
#endif
  }
  (void)file;
  return GL_VERTEX_SHADER;
}

/** Deletes a shader object when it leaves scope, attached or not (GL frees it after detach). */
struct ShaderObject {
  GLuint id;
  explicit ShaderObject(GLenum type) : id(glCreateShader(type)) {}
  ~ShaderObject() { glDeleteShader(id); }
  ShaderObject(const ShaderObject&) = delete;
  ShaderObject& operator=(const ShaderObject&) = delete;
};

std::string infoLog(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data()) : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

ShaderError errorFromLog(const std::string& code, const std::string& stage, const AssembledSource* a, const std::string& fallback, const std::string& log) {
  const auto entries = parseShaderLog(log);
  const LogEntry* first = nullptr;
  for (const auto& e : entries) {
    if (e.line > 0) { first = &e; break; }
  }
  if (!first && !entries.empty()) first = &entries.front();
  const SourceLine* src = first && first->line > 0 && a && first->line <= static_cast<int>(a->lines.size()) ? &a->lines[first->line - 1] : nullptr;
  const std::string file = src ? src->file : fallback;
  const int line = src ? src->line : 0;
  const std::string what = stage == "link" ? "link error" : stage + " shader error";
  std::string message = (line > 0 ? file + ":" + std::to_string(line) : file) + ": " + what + ": " + (first ? first->message : log);
  if (src) message += "\n  " + std::to_string(line) + " | " + src->text;
  return ShaderError(code, message, stage, file, line, log, src ? src->text : "");
}

}  // namespace

Program::Program(const std::vector<ShaderFile>& files, const ProgramOptions& o) {
  AssembleOptions ao{CORE_PROLOGUE, o.defines, o.includes};
  std::vector<std::unique_ptr<ShaderObject>> shaders;
  std::vector<AssembledSource> sources;
  for (const auto& f : files) stages_.push_back(stageFromFileName(f.name));
  handle_ = glCreateProgram();
  try {
    for (size_t i = 0; i < files.size(); ++i) {
      sources.push_back(assembleSource(files[i], ao));
      auto s = std::make_unique<ShaderObject>(glStage(stages_[i], files[i].name));
      const char* text = sources.back().text.c_str();
      glShaderSource(s->id, 1, &text, nullptr);
      glCompileShader(s->id);
      GLint ok = 0;
      glGetShaderiv(s->id, GL_COMPILE_STATUS, &ok);
      if (!ok) throw errorFromLog("SHADER_COMPILE", stageName(stages_[i]), &sources.back(), files[i].name, infoLog(s->id, false));
      glAttachShader(handle_, s->id);
      shaders.push_back(std::move(s));
    }
    for (const auto& [name, location] : o.attributeLocations) glBindAttribLocation(handle_, location, name.c_str());
    if (!o.transformFeedbackVaryings.empty()) {
      std::vector<const char*> names;
      for (const auto& v : o.transformFeedbackVaryings) names.push_back(v.c_str());
      glTransformFeedbackVaryings(handle_, static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(handle_);
    GLint linked = 0;
    glGetProgramiv(handle_, GL_LINK_STATUS, &linked);
    for (const auto& s : shaders) glDetachShader(handle_, s->id);
    if (!linked) throw errorFromLog("SHADER_LINK", "link", nullptr, o.label.empty() ? files.front().name : o.label, infoLog(handle_, true));
  } catch (...) {
    glDeleteProgram(handle_);
    handle_ = 0;
    throw;
  }
  reflect();
  for (const auto& [name, binding] : o.blockBindings) {
    const GLuint index = glGetUniformBlockIndex(handle_, name.c_str());
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(handle_, index, binding);
  }
  // Each sampler gets its own unit once, so binding a texture never re-sends the uniform.
  int unit = 0;
  glUseProgram(handle_);
  for (const auto& [name, u] : uniforms_) {
    if (u.type != GL_SAMPLER_2D && u.type != GL_SAMPLER_2D_SHADOW) continue;
    samplerUnits_[name] = unit;
    glUniform1i(u.location, unit++);
  }
  glUseProgram(0);
}

bool Program::setUniform(const std::string& name, float v) { return setUniform(name, &v, 1); }

bool Program::setUniform(const std::string& name, int v) {
  const auto it = uniforms_.find(name);
  if (it == uniforms_.end()) return false;
  auto& known = uniformValues_[name];
  const float f = static_cast<float>(v);
  if (known.size() == 1 && known[0] == f) return false;
  known.assign(1, f);
  glUniform1i(it->second.location, v);
  ++uploads_;
  return true;
}

bool Program::setUniform(const std::string& name, const float* values, int count) {
  const auto it = uniforms_.find(name);
  if (it == uniforms_.end()) return false;  // compiled out: nothing to send
  auto& known = uniformValues_[name];
  if (known.size() == static_cast<size_t>(count) && std::equal(known.begin(), known.end(), values)) return false;
  known.assign(values, values + count);
  const GLint loc = it->second.location;
  switch (it->second.type) {
    case GL_FLOAT: glUniform1fv(loc, 1, values); break;
    case GL_FLOAT_VEC2: glUniform2fv(loc, 1, values); break;
    case GL_FLOAT_VEC3: glUniform3fv(loc, 1, values); break;
    case GL_FLOAT_VEC4: glUniform4fv(loc, 1, values); break;
    case GL_FLOAT_MAT3: glUniformMatrix3fv(loc, 1, GL_FALSE, values); break;
    case GL_FLOAT_MAT4: glUniformMatrix4fv(loc, 1, GL_FALSE, values); break;
    default: glUniform1i(loc, static_cast<GLint>(values[0])); break;
  }
  ++uploads_;
  return true;
}

int Program::samplerUnit(const std::string& name) const {
  const auto it = samplerUnits_.find(name);
  return it == samplerUnits_.end() ? -1 : it->second;
}

GLint Program::uniformBlockSize(const std::string& name) const {
  const GLuint index = glGetUniformBlockIndex(handle_, name.c_str());
  if (index == GL_INVALID_INDEX) return -1;
  GLint size = 0;
  glGetActiveUniformBlockiv(handle_, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
  return size;
}

Program::Program(Program&& other) noexcept
    : handle_(other.handle_),
      stages_(std::move(other.stages_)),
      uniforms_(std::move(other.uniforms_)),
      attributes_(std::move(other.attributes_)),
      uniformValues_(std::move(other.uniformValues_)),
      samplerUnits_(std::move(other.samplerUnits_)),
      uploads_(other.uploads_) {
  other.handle_ = 0;
}

Program::~Program() {
  if (handle_) glDeleteProgram(handle_);
}

void Program::reflect() {
  GLint count = 0;
  glGetProgramiv(handle_, GL_ACTIVE_UNIFORMS, &count);
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(handle_, static_cast<GLuint>(i), sizeof name, nullptr, &size, &type, name);
    const GLint location = glGetUniformLocation(handle_, name);
    if (location < 0) continue;  // a block member
    std::string key = name;
    if (key.size() > 3 && key.compare(key.size() - 3, 3, "[0]") == 0) key.resize(key.size() - 3);
    uniforms_[key] = {location, type, size};
  }
  glGetProgramiv(handle_, GL_ACTIVE_ATTRIBUTES, &count);
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLint size = 0;
    GLenum type = 0;
    glGetActiveAttrib(handle_, static_cast<GLuint>(i), sizeof name, nullptr, &size, &type, name);
    if (std::string(name).rfind("gl_", 0) == 0) continue;
    attributes_[name] = glGetAttribLocation(handle_, name);
  }
}

}  // namespace valo

#include "gl/shader_source.h"

#include <dirent.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "errors.h"
#include "gl/gl.h"

namespace valo {

const std::vector<std::string> GL450_PROLOGUE = {"#version 450 core"};
const std::vector<std::string> WEBGL2_PROLOGUE = {
    "#version 300 es", "precision highp float;", "precision highp int;", "precision highp sampler2D;", "precision highp samplerCube;",
};
#ifdef VALO_GLES
const std::vector<std::string>& CORE_PROLOGUE = WEBGL2_PROLOGUE;
#else
const std::vector<std::string>& CORE_PROLOGUE = GL450_PROLOGUE;
#endif

const char* stageName(ShaderStage s) {
  switch (s) {
    case ShaderStage::Vertex: return "vertex";
    case ShaderStage::Fragment: return "fragment";
    case ShaderStage::TessControl: return "tess-control";
    case ShaderStage::TessEvaluation: return "tess-evaluation";
    case ShaderStage::Geometry: return "geometry";
  }
  return "vertex";
}

ShaderStage stageFromFileName(const std::string& name) {
  const auto dot = name.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : name.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "vert" || ext == "vs") return ShaderStage::Vertex;
  if (ext == "frag" || ext == "fs") return ShaderStage::Fragment;
  if (ext == "tesc" || ext == "tcs") return ShaderStage::TessControl;
  if (ext == "tese" || ext == "tes") return ShaderStage::TessEvaluation;
  if (ext == "geom" || ext == "gs") return ShaderStage::Geometry;
  throw ValoError("SHADER_EXTENSION", name + ": cannot tell the shader stage from the file extension. Use .vert, .frag, .tesc/.tcs, .tese/.tes or .geom.");
}

namespace {

void append(const std::string& name, const std::string& source, const AssembleOptions& o, std::vector<std::string>& stack, std::vector<SourceLine>& out) {
  for (const auto& s : stack) {
    if (s == name) throw ValoError("SHADER_INCLUDE", name + ": circular #include.");
  }
  if (stack.size() > 16) throw ValoError("SHADER_INCLUDE", name + ": #include nests too deeply.");
  stack.push_back(name);
  static const std::regex include(R"re(^\s*#\s*include\s+"([^"]+)"\s*$)re");
  std::istringstream in(source);
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::smatch m;
    if (std::regex_match(text, m, include)) {
      const auto it = o.includes.find(m[1]);
      if (it == o.includes.end()) {
        throw ShaderError("SHADER_INCLUDE", name + ":" + std::to_string(n) + ": #include \"" + m[1].str() + "\" not found.", "vertex", name, n, "", text);
      }
      append(it->first, it->second, o, stack, out);
    } else {
      out.push_back({name, n, text});
    }
  }
  stack.pop_back();
}

}  // namespace

AssembledSource assembleSource(const ShaderFile& file, const AssembleOptions& o) {
  AssembledSource a;
  for (const auto& p : o.prologue) a.lines.push_back({"<prologue>", 0, p});
  for (const auto& [k, v] : o.defines) a.lines.push_back({"<prologue>", 0, "#define " + k + " " + v});
  std::vector<std::string> stack;
  append(file.name, file.source, o, stack, a.lines);
  for (const auto& l : a.lines) {
    if (l.file != "<prologue>" && std::regex_search(l.text, std::regex(R"(^\s*#\s*version\b)"))) {
      throw ShaderError("SHADER_VERSION", l.file + ":" + std::to_string(l.line) + ": remove the #version line; each core adds its own prologue.", "vertex", l.file, l.line, "", l.text);
    }
  }
  for (const auto& l : a.lines) a.text += l.text + "\n";
  return a;
}

std::vector<LogEntry> parseShaderLog(const std::string& log) {
  std::vector<LogEntry> out;
  static const std::regex angle(R"(^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$)", std::regex::icase);
  static const std::regex mesa(R"(^\d+:(\d+)\(\d+\):\s*(?:error|warning):?\s*(.*)$)", std::regex::icase);
  static const std::regex nvidia(R"(^\d+\((\d+)\)\s*:\s*(?:error|warning)\s*\w*:?\s*(.*)$)", std::regex::icase);
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\0')) line.pop_back();
    if (line.empty()) continue;
    std::smatch m;
    if (std::regex_match(line, m, angle) || std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
      out.push_back({std::stoi(m[1]), m[2]});
    } else {
      out.push_back({0, line});
    }
  }
  return out;
}

std::string readTextFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ValoError("FILE_READ", path + ": cannot be read.");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::map<std::string, std::string> loadIncludes(const std::string& dir) {
  std::map<std::string, std::string> out;
  DIR* d = opendir(dir.c_str());
  if (!d) throw ValoError("FILE_READ", dir + ": cannot be listed.");
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() > 5 && name.substr(name.size() - 5) == ".glsl") out[name] = readTextFile(dir + "/" + name);
  }
  closedir(d);
  return out;
}

}  // namespace valo

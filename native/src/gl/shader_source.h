// Mirrors src/gl/shader-source.ts: stage from the file extension, the prologue and #include
// assembly with a line table, and driver-log parsing.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace valo {

enum class ShaderStage { Vertex, Fragment, TessControl, TessEvaluation, Geometry };

const char* stageName(ShaderStage stage);
/** `.vert`, `.frag`, `.tesc`/`.tcs`, `.tese`/`.tes`, `.geom`; throws ValoError otherwise. */
ShaderStage stageFromFileName(const std::string& name);

struct ShaderFile {
  std::string name;
  std::string source;
};

struct SourceLine {
  std::string file;  // "<prologue>" for injected lines
  int line;          // 1-based; 0 for injected lines
  std::string text;
};

struct AssembledSource {
  std::string text;
  std::vector<SourceLine> lines;
};

struct AssembleOptions {
  std::vector<std::string> prologue;
  std::vector<std::pair<std::string, std::string>> defines;
  std::map<std::string, std::string> includes;
};

/** The desktop core's prologue. */
extern const std::vector<std::string> GL450_PROLOGUE;
/** WebGL2's, the same lines as src/gl/program.ts's WEBGL2_PROLOGUE. */
extern const std::vector<std::string> WEBGL2_PROLOGUE;
/** The prologue of the build: GL450 on the desktop, WEBGL2 under emscripten. */
extern const std::vector<std::string>& CORE_PROLOGUE;

AssembledSource assembleSource(const ShaderFile& file, const AssembleOptions& options);

struct LogEntry {
  int line;  // in the assembled source; 0 if none
  std::string message;
};

std::vector<LogEntry> parseShaderLog(const std::string& log);

/** Reads a file from disk; throws ValoError if it cannot. */
std::string readTextFile(const std::string& path);

/** Every shared .glsl include in a directory, by file name. */
std::map<std::string, std::string> loadIncludes(const std::string& dir);

}  // namespace valo

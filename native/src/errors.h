// Mirrors src/errors.ts: every error valo throws on purpose carries a stable code.
#pragma once
#include <stdexcept>
#include <string>

namespace valo {

class ValoError : public std::runtime_error {
 public:
  ValoError(std::string code, const std::string& message) : std::runtime_error(message), code_(std::move(code)) {}
  const std::string& code() const { return code_; }

 private:
  std::string code_;
};

/** A shader failed to compile or link; file and line are the user's, mapped back through the prologue and includes. */
class ShaderError : public ValoError {
 public:
  ShaderError(std::string code, const std::string& message, std::string stage, std::string file, int line, std::string log, std::string sourceLine)
      : ValoError(std::move(code), message), stage(std::move(stage)), file(std::move(file)), line(line), log(std::move(log)), sourceLine(std::move(sourceLine)) {}
  std::string stage;
  std::string file;
  int line;
  std::string log;
  std::string sourceLine;
};

}  // namespace valo

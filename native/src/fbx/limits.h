// Budgets on the work a file may ask for, as src/limits.ts holds them in the TS core (the same
// names and defaults, less the zip limits: the twin reads no zips; its subdivision and NURBS
// output are ufbx's, held to inflatedBytes). Each is checked before the allocation that
// would pass it, and fails with ValoError FBX_LIMIT naming the limit, the value and how to
// raise it: --limit name=value,… on valo-native and valo-native-render (setLimits).
//
//   valo::Limits limits;
//   valo::setLimits(limits, "triangles=50000000");  // throws UsageError-like std::invalid_argument on a bad name
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "errors.h"

namespace valo {

struct Limits {
  std::uint64_t inputBytes = 1024ull << 20;
  std::uint64_t inflatedBytes = 1024ull << 20;
  std::uint64_t vertices = 20'000'000;
  std::uint64_t triangles = 20'000'000;
  std::uint64_t texturePixels = 8192ull * 8192;
  std::uint64_t textureBytes = 1024ull << 20;
};

/** The message's end: how to raise a limit, in the twin. */
inline std::string raiseLimit(const std::string& limit) {
  return "If the file is trusted, raise it: --limit " + limit + "=... on valo-native-render, valo::Limits in C++.";
}

/** Throws FBX_LIMIT where `value` passes `max`. */
inline void within(const char* limit, std::uint64_t value, std::uint64_t max, const std::string& what) {
  if (value > max)
    throw ValoError("FBX_LIMIT", what + " (" + std::to_string(value) + ") is past the " + limit + " limit of " + std::to_string(max) +
                                     ", so valo stopped before allocating for it. " + raiseLimit(limit));
}

/** name=value,…: each named limit set; std::invalid_argument names what is wrong. */
inline void setLimits(Limits& limits, const std::string& spec) {
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::string part = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t eq = part.find('=');
    const std::string name = part.substr(0, eq);
    std::uint64_t* field = name == "inputBytes"      ? &limits.inputBytes
                           : name == "inflatedBytes" ? &limits.inflatedBytes
                           : name == "vertices"      ? &limits.vertices
                           : name == "triangles"     ? &limits.triangles
                           : name == "texturePixels" ? &limits.texturePixels
                           : name == "textureBytes"  ? &limits.textureBytes
                                                     : nullptr;
    if (!field || eq == std::string::npos)
      throw std::invalid_argument("--limit takes name=value, where name is one of inputBytes, inflatedBytes, vertices, triangles, texturePixels, textureBytes");
    const std::string value = part.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end || !(v > 0) || v > 1.8e19) throw std::invalid_argument("--limit " + name + "= needs a positive number");
    *field = static_cast<std::uint64_t>(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

}  // namespace valo

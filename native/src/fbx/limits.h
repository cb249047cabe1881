// Budgets on the work a file may ask for, as src/limits.ts holds them in the TS core (the same
// names and defaults). Each is checked before the allocation that would pass it, and fails
// with ValoError FBX_LIMIT naming the limit, the value and how to raise it.
#pragma once

#include <cstddef>
#include <cstdint>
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

/** Throws FBX_LIMIT where `value` passes `max`. */
inline void within(const char* limit, std::uint64_t value, std::uint64_t max, const std::string& what) {
  if (value > max)
    throw ValoError("FBX_LIMIT", what + " (" + std::to_string(value) + ") is past the " + limit + " limit of " + std::to_string(max) +
                                     ", so valo stopped before allocating for it. If the file is trusted, raise it in valo::Limits.");
}

}  // namespace valo

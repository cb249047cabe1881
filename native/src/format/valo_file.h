// Mirrors src/format/valo-file.ts: reads the .valo scene files of native/FORMAT.md.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/node.h"

namespace valo {

/** Reads .valo bytes; damaged or foreign files throw ValoError (codes VALO_*) naming `file`. */
std::unique_ptr<Scene> readValo(const std::vector<std::uint8_t>& bytes, const std::string& file);
/** Reads a .valo file from disk. */
std::unique_ptr<Scene> readValoFile(const std::string& path);
bool isValoFile(const std::vector<std::uint8_t>& bytes);

}  // namespace valo

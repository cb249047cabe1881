// Textures of the twin's FBX readers (fbx/convert.cpp, fbx/assimp_scene.cpp), found beside
// the model as the TS bridge finds them (src/fbx/textures.ts): the path as written, relative
// to the model, then its base name there, then that name in lower case. A texture is only
// ever a regular file inside the model's folder, once symlinks are resolved: a path that
// climbs out with `..`, or a link that points out, is refused (issue #32), and a folder is
// skipped, never read.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "image/decode.h"

namespace valo {

std::string baseName(const std::string& path);
std::string lowerCase(std::string s);

/** A texture file's bytes and the name it was found by; nullopt when none of the candidates is a readable file. */
struct FoundTexture {
  std::string name;
  std::vector<std::uint8_t> bytes;
};
/** `refused`, when given, gets the first candidate that exists but lies outside `dir` (for the warning). */
std::optional<FoundTexture> findTextureBeside(const std::string& dir, const std::string& written, std::string* refused = nullptr);

/** Whether `path` is a regular file inside `dir` once both are resolved (symlinks followed). */
bool insideFolder(const std::string& dir, const std::string& path);

/** The rule a refused texture broke, for the warnings that name it. */
constexpr const char* TEXTURE_FOLDER_RULE = "a texture must be a file inside the model's folder (no `..` or link out of it)";

/** Magenta and black 64×64, as the TS bridge's missing-texture checker. */
RawImage missingTextureChecker();

}  // namespace valo

// Textures of the twin's FBX readers (fbx/convert.cpp, fbx/assimp_scene.cpp), found beside
// the model as the TS bridge finds them (src/fbx/textures.ts): the path as written, relative
// to the model, then its base name there, then that name in lower case.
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
std::optional<FoundTexture> findTextureBeside(const std::string& dir, const std::string& written);

/** Magenta and black 64×64, as the TS bridge's missing-texture checker. */
RawImage missingTextureChecker();

}  // namespace valo

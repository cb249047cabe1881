// The twin's way in from FBX, as src/fbx/convert.ts is the TS core's: ufbx reads the file
// (binary or ASCII, 3.0 to 7.7, either byte order), and its scene becomes a valo scene with the
// conventions of the TS bridge, so one file shows one picture in both cores: the file's axes
// turned to Y-up at the root, no unit scaling, materials and lights read from the properties
// FBXLoader reads with its defaults, colours linear, corners welded by exact equality, a
// submesh per material, skinned meshes in the pose the file stores.
#pragma once
#include <memory>
#include <string>

#include "fbx/limits.h"
#include "scene/node.h"

namespace valo {

/**
 * Throws ValoError: FILE_READ when the file cannot be read, FBX_PARSE (or FBX_DAMAGED for a
 * truncated or corrupt file) naming the file and what ufbx found, with what to do; FBX_LIMIT
 * where the file passes one of `limits` (a texture past them is a checker and a warning).
 */
std::unique_ptr<Scene> loadFbxScene(const std::string& path, const Limits& limits = {});

/** FBX from bytes already read; `dir` is where the file's textures are looked for. */
std::unique_ptr<Scene> loadFbxScene(const std::uint8_t* data, std::size_t size, const std::string& file, const std::string& dir,
                                    const Limits& limits = {});

}  // namespace valo

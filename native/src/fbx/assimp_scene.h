// The desktop twin's own way in from FBX (and the other formats Assimp reads), for
// valo-native: the TS core's bridge is FBXLoader; here it is Assimp. Triangles are welded by
// exact attribute equality (aiProcess_JoinIdenticalVertices), so normal and UV seams stay
// split per polygon-vertex, and each node's meshes become one valo Mesh with a submesh per
// material.
#pragma once
#include <memory>
#include <string>

#include "scene/node.h"

namespace valo {

/**
 * Throws ValoError: FILE_READ when the file cannot be read, FBX_DAMAGED or FBX_BIG_ENDIAN when
 * an FBX file fails the structural check that runs before Assimp (fbx/fbx_check.h), FBX_PARSE
 * with Assimp's reason when Assimp cannot read it.
 */
std::unique_ptr<Scene> loadAssimpScene(const std::string& path);

}  // namespace valo

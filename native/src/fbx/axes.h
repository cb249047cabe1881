// The file's axes to valo's Y-up world, as src/fbx/axes.ts has it: the file's right, up and
// front axes become +X, +Y and +Z (a Z-up file turns -90° about X), for both FBX readers.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

namespace valo {

/**
 * From GlobalSettings' UpAxis, FrontAxis and CoordAxis (0, 1, 2 for X, Y, Z) and their signs;
 * an axis named twice, or out of range, gives no conversion.
 */
glm::mat4 axisConversion(std::int64_t up, std::int64_t upSign, std::int64_t front, std::int64_t frontSign, std::int64_t coord, std::int64_t coordSign);

}  // namespace valo

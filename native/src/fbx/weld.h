// Vertices and indices into a Geometry's bytes, as src/fbx/weld.ts leaves them: 16-bit
// indices while the vertices fit, 32-bit beyond.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/mesh.h"

namespace valo {

/** Position and normal, then a UV and an RGBA colour where asked: the layout both readers write; returns the floats a vertex. */
std::size_t meshLayout(Geometry& g, bool uv, bool color);

/** `vertices` holds `floats` floats a vertex; the bounds are left to the caller. */
void packGeometry(Geometry& g, const std::vector<float>& vertices, std::size_t floats, const std::vector<std::uint32_t>& indices);

}  // namespace valo

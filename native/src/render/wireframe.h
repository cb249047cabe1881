// Mirrors src/render/wireframe.ts: one vertex per triangle corner, with a barycentric
// coordinate, for the wireframe overlay.
#pragma once
#include <cstdint>
#include <vector>

#include "gl/vertex_array.h"
#include "scene/mesh.h"

namespace valo {

/** The geometry's triangles apart; `layout` gets the input's attributes and aBarycentric after them. */
std::vector<std::uint8_t> expandForWireframe(const Geometry& g, VertexLayout& layout);

}  // namespace valo

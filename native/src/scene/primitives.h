// Mirrors src/scene/primitives.ts, in the part the twin needs: the plane its viewer puts
// the shadow catcher on (scene/staging.h), vertex for vertex as the TS core builds it.
#pragma once
#include <memory>

#include "scene/mesh.h"

namespace valo {

/** A plane in XY facing +Z, `width` × `height`, centred, `segments` quads a side: positions, normals and UVs. */
std::shared_ptr<Geometry> createPlane(double width = 1, double height = 1, int segments = 1);

}  // namespace valo

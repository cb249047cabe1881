// Mirrors src/render/frustum.ts: the view's six planes, and whether bounds reach inside them.
#pragma once
#include <array>

#include <glm/glm.hpp>

#include "scene/bounds.h"

namespace valo {

/** Six inward planes from a view-projection matrix (Gribb & Hartmann), a, b, c, d each. */
std::array<double, 24> frustumFromMatrix(const glm::mat4& m);
bool boundsInFrustum(const std::array<double, 24>& f, const Bounds& b);

}  // namespace valo

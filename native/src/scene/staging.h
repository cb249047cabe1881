// Mirrors src/scene/staging.ts, in the part the twin needs: the ground under a model that
// the viewer's key light casts its shadows on.
#pragma once
#include <memory>

#include "scene/bounds.h"
#include "scene/node.h"

namespace valo {

/**
 * A shadow catcher (it shows nothing but the shadows on it) under `bounds`, four times their
 * radius across, as createShadowCatcher in the TS core. Drawn only while the renderer draws
 * shadows; it casts none.
 */
std::unique_ptr<Node> createShadowCatcher(const Bounds& bounds);

/** How far below the model the shadow catcher lies, in radii of its bounds (CATCHER_DROP in the TS core). */
constexpr double CATCHER_DROP = 0.002;

}  // namespace valo

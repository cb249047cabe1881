#include "scene/staging.h"

#include <algorithm>

#include "scene/primitives.h"

namespace valo {

std::unique_ptr<Node> createShadowCatcher(const Bounds& bounds) {
  const bool empty = bounds.empty();
  const double r = empty ? 1 : std::max(boundsRadius(bounds), 1e-3);
  auto material = std::make_shared<Material>();
  material->name = "shadow catcher";
  material->shadowCatcher = true;
  material->opacity = 0.5f;
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "shadow catcher";
  mesh->geometry = createPlane(r * 4, r * 4);
  mesh->materials = {material};
  mesh->submeshes = {{0, mesh->geometry->indexCount, 0}};
  auto node = std::make_unique<Node>("shadow catcher");
  node->mesh = std::move(mesh);
  if (!empty) {
    const double cx = (static_cast<double>(bounds.min.x) + bounds.max.x) / 2, cz = (static_cast<double>(bounds.min.z) + bounds.max.z) / 2;
    // A little below the model: a ground of its own at its lowest point hides the catcher there.
    node->position = glm::vec3(static_cast<float>(cx), static_cast<float>(bounds.min.y - r * CATCHER_DROP), static_cast<float>(cz));
  }
  node->setEuler(-90, 0, 0);
  node->castShadow = false;
  return node;
}

}  // namespace valo

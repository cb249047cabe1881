// Mirrors src/scene/camera.ts: a look-at camera. Call update() (the renderer does) after
// changing its fields.
#pragma once
#include <optional>

#include <glm/glm.hpp>

#include "scene/bounds.h"
#include "scene/node.h"

namespace valo {

class Camera {
 public:
  Projection projection = Projection::Perspective;
  /** Vertical field of view in degrees. */
  double fov = 45;
  double near = 0.1;
  double far = 1000;
  double aspect = 1;
  /** Height of the view in world units, for orthographic projection. */
  double orthoHeight = 10;
  glm::vec3 position{0, 0, 5};
  glm::vec3 target{0.0f};
  glm::vec3 up{0, 1, 0};
  glm::mat4 viewMatrix{1.0f};
  glm::mat4 projectionMatrix{1.0f};
  glm::mat4 viewProjection{1.0f};

  Camera() { update(); }
  Camera& lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& upVector);
  Camera& update();
  glm::vec3 forward() const;
  double distance() const;
  /**
   * Frames `bounds` so its bounding sphere fits the narrower field of view, keeping the
   * current view direction unless one is given. Near and far follow the size.
   */
  Camera& fitToBounds(const Bounds& bounds, std::optional<glm::dvec3> direction = std::nullopt, double padding = 1.1);
};

}  // namespace valo

#include "scene/camera.h"

#include <algorithm>
#include <cmath>

#include "scene/math.h"

namespace valo {

Camera& Camera::lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& upVector) {
  position = eye;
  target = center;
  up = upVector;
  return update();
}

Camera& Camera::update() {
  viewMatrix = math::lookAt(position, target, up);
  if (projection == Projection::Perspective) {
    projectionMatrix = math::perspective(fov * M_PI / 180, aspect, near, far);
  } else {
    const double h = orthoHeight / 2, w = h * aspect;
    projectionMatrix = math::ortho(-w, w, -h, h, near, far);
  }
  viewProjection = math::multiply(projectionMatrix, viewMatrix);
  return *this;
}

glm::vec3 Camera::forward() const { return math::normalize(target - position); }

double Camera::distance() const { return math::distance(position, target); }

Camera& Camera::fitToBounds(const Bounds& bounds, std::optional<glm::dvec3> direction, double padding) {
  if (bounds.empty()) return *this;
  const glm::vec3 center = boundsCenter(bounds);
  const double radius = std::max(boundsRadius(bounds), 1e-6);
  // A given direction is normalised from its double components, as gl-matrix does with a plain array.
  const glm::dvec3 raw = direction ? *direction : glm::dvec3(position - target);
  double len = raw.x * raw.x + raw.y * raw.y + raw.z * raw.z;
  if (len > 0) len = 1 / std::sqrt(len);
  glm::vec3 dir(static_cast<float>(raw.x * len), static_cast<float>(raw.y * len), static_cast<float>(raw.z * len));
  if (!std::isfinite(dir.x) || (dir.x == 0 && dir.y == 0 && dir.z == 0)) dir = {0, 0, 1};
  const double vfov = fov * M_PI / 180;
  const double hfov = 2 * std::atan(std::tan(vfov / 2) * aspect);
  const double half = std::min(vfov, hfov) / 2;
  const double dist = projection == Projection::Perspective ? radius * padding / std::sin(half) : radius * 4;
  orthoHeight = 2 * radius * padding / std::min(1.0, aspect);
  target = center;
  position = glm::vec3(static_cast<float>(center.x + dir.x * dist), static_cast<float>(center.y + dir.y * dist), static_cast<float>(center.z + dir.z * dist));
  near = std::max(dist - radius * 2, radius * 0.01);
  far = dist + radius * 4;
  return update();
}

}  // namespace valo

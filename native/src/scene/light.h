// Mirrors src/scene/light.ts. Directions are in the node's space; the node places the light.
#pragma once
#include <glm/glm.hpp>

namespace valo {

enum class LightKind { Ambient, Directional, Point, Spot };

struct Light {
  LightKind kind = LightKind::Directional;
  // Double, as JavaScript numbers are: colour times intensity then rounds like the TS core's.
  glm::dvec3 color{1.0};
  double intensity = 1;
  glm::vec3 direction{0, 0, -1};
  /** 1 / (constant + linear·d + quadratic·d²). */
  glm::vec3 attenuation{1, 0, 0};
  /** Spot cone half-angles in degrees, soft between inner and outer. */
  float innerAngle = 20;
  float outerAngle = 30;
  /** Casts shadows where the renderer draws them (Renderer::shadows); directional and spot lights only. */
  bool castShadow = false;
};

}  // namespace valo

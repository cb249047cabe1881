// Mirrors src/render/shadows.ts: which light casts (the first directional, else spot, light
// with castShadow), its camera fitted to what the frame shows, and the matrix and parameters
// that shaders/shadow.glsl reads. The renderer draws the casters into a depth texture from
// that camera (drawShadowPass) before the frame.
//
//   renderer.shadows = true;  // the first casting light's shadows, on the receiving meshes
//
// Every step rounds where gl-matrix stores a float (scene/math.h), so both cores' maps and
// matrices agree to the bit.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "gl/buffer.h"
#include "gl/framebuffer.h"
#include "gl/state.h"
#include "render/frame_uniforms.h"
#include "scene/bounds.h"
#include "scene/camera.h"

namespace valo {

/** Texels a side of the shadow map: 1024, as SHADOW_MAP_SIZE in the TS core. */
constexpr int SHADOW_MAP_SIZE = 1024;

struct ShadowPlan {
  /** The SHADOWS define: 1 the map is directional light 0's, 2 spot light 0's. */
  int kind;
  SceneLight light;
  /** The light's view of the casters. */
  Camera camera;
  /** World to the map's texture coordinates and depth, 0..1. */
  glm::mat4 matrix;
  /** Normal offset in world units, one texel in texture units, depth bias, unused. */
  std::array<float, 4> params;
};

/** The light whose shadows the frame draws: the first directional light that casts, else the first spot light. */
const SceneLight* shadowLight(const std::vector<SceneLight>& lights);
/** Puts the casting light first among the lights of its kind: it is light 0 to the shaders. */
void castingFirst(std::vector<SceneLight>& lights, const SceneLight& caster);

/**
 * The casting light's camera, fitted to the frame, as planShadow in the TS core: a
 * directional light's box spans the receivers in view across the light, within the casters'
 * reach, and every caster and receiver along it; a spot light's cone its own angle, from the
 * nearest to the farthest of them. None where nothing casts or nothing receives.
 */
std::optional<ShadowPlan> planShadow(std::vector<SceneLight>& lights, const Bounds& receivers, const Bounds& casters, int size);

/**
 * The shadow pass: the casters' depth as the light sees them, into `map`, with the light's
 * Frame block in `block`; `draw` draws each caster's depth (draw_paths.h, drawDepth: the
 * faces the light sees, both of a double-sided material), pushed back by a polygon offset.
 */
void drawShadowPass(StateCache& state, Framebuffer& map, Buffer& block, GLuint binding, const ShadowPlan& plan, const std::function<void()>& draw);

/** A shadow map of `size` texels a side: `current` where it is that size, else a new one. */
void shadowMap(std::unique_ptr<Framebuffer>& current, int size);

}  // namespace valo

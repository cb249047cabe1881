// Mirrors src/render/frame-uniforms.ts: packs the std140 Frame block of shaders/frame.glsl.
#pragma once
#include <array>
#include <vector>

#include "scene/camera.h"
#include "scene/node.h"

namespace valo {

/** Must match MAX_LIGHTS in shaders/frame.glsl. */
constexpr int MAX_LIGHTS = 8;
// std140 offsets in floats; every member is a vec4, ivec4 or mat4, so there is no padding.
constexpr int FRAME_VIEW = 0, FRAME_PROJECTION = 16, FRAME_CAMERA = 32, FRAME_AMBIENT = 36, FRAME_COUNT = 40, FRAME_DIRECTIONAL = 44;
constexpr int FRAME_POINT = FRAME_DIRECTIONAL + MAX_LIGHTS * 2 * 4;
constexpr int FRAME_SPOT = FRAME_POINT + MAX_LIGHTS * 3 * 4;
constexpr int FRAME_WIREFRAME = FRAME_SPOT + MAX_LIGHTS * 5 * 4;
constexpr int FRAME_VIEWPORT = FRAME_WIREFRAME + 4;
constexpr int FRAME_FLOATS = FRAME_VIEWPORT + 4;
constexpr int FRAME_BYTES = FRAME_FLOATS * 4;

struct FrameSettings {
  bool srgbOutput = true;
  glm::vec3 wireframeColor{0.05f};
  float wireframeWidth = 1.2f;
  /** The drawing size in pixels, for subpixel snapping. */
  int viewport[2] = {1, 1};
};

struct SceneLight {
  const Light* light;
  const Node* node;
};

/** Packs the block; lights past MAX_LIGHTS of a kind are dropped and counted in the result. */
int packFrame(std::array<float, FRAME_FLOATS>& out, const Camera& camera, const std::vector<SceneLight>& lights, const FrameSettings& s);

}  // namespace valo

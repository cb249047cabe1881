// Mirrors src/render/frame-uniforms.ts: the frame, its std140 Frame block of
// shaders/frame.glsl packed, its target bound and cleared, and the state transparent draws
// blend with.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "gl/buffer.h"
#include "gl/framebuffer.h"
#include "gl/state.h"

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
// The shadow map's matrix and parameters (shaders/shadow.glsl, render/shadows.h); 0 without one.
constexpr int FRAME_SHADOW_MATRIX = FRAME_VIEWPORT + 4;
constexpr int FRAME_SHADOW_PARAMS = FRAME_SHADOW_MATRIX + 16;
constexpr int FRAME_FLOATS = FRAME_SHADOW_PARAMS + 4;
constexpr int FRAME_BYTES = FRAME_FLOATS * 4;

struct FrameSettings {
  bool srgbOutput = true;
  glm::vec3 wireframeColor{0.05f};
  float wireframeWidth = 1.2f;
  /** The drawing size in pixels, for subpixel snapping. */
  int viewport[2] = {1, 1};
  /** The frame's shadow map: world to its texture coordinates and depth, and shadow.glsl's parameters. */
  const glm::mat4* shadowMatrix = nullptr;
  const std::array<float, 4>* shadowParams = nullptr;
};

struct SceneLight {
  const Light* light;
  const Node* node;
};

/** Packs the block; lights past MAX_LIGHTS of a kind are dropped and counted in the result. */
int packFrame(std::array<float, FRAME_FLOATS>& out, const Camera& camera, const std::vector<SceneLight>& lights, const FrameSettings& s);

/** Binds the frame's block and target (the default framebuffer without one), clears it, and sets the opaque draws' state. */
void beginFrame(StateCache& state, const Buffer& block, GLuint binding, Framebuffer* target, int width, int height, const std::array<float, 4>& background);
/** Transparent draws blend over the opaque ones and leave the depth buffer as it is. */
void transparentDraws(StateCache& state, const std::function<void()>& draw);

}  // namespace valo

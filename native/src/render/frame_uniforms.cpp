#include "render/frame_uniforms.h"

#include <cmath>
#include <cstring>

#include "scene/math.h"

namespace valo {

int packFrame(std::array<float, FRAME_FLOATS>& out, const Camera& camera, const std::vector<SceneLight>& lights, const FrameSettings& s) {
  out.fill(0);
  std::memcpy(&out[FRAME_VIEW], &camera.viewMatrix[0][0], 64);
  std::memcpy(&out[FRAME_PROJECTION], &camera.projectionMatrix[0][0], 64);
  out[FRAME_CAMERA] = camera.position.x;
  out[FRAME_CAMERA + 1] = camera.position.y;
  out[FRAME_CAMERA + 2] = camera.position.z;
  out[FRAME_CAMERA + 3] = camera.projection == Projection::Orthographic ? 1 : 0;
  out[FRAME_AMBIENT + 3] = s.srgbOutput ? 1 : 0;
  int counts[3] = {0, 0, 0};
  int dropped = 0;
  auto put = [&](int at, const glm::dvec3& v) {
    out[at] = static_cast<float>(v.x);
    out[at + 1] = static_cast<float>(v.y);
    out[at + 2] = static_cast<float>(v.z);
  };
  for (const auto& [light, node] : lights) {
    const glm::mat4& w = node->worldMatrix;
    const glm::vec3 p(w[3]);
    // colour * intensity in double, stored as float, as light.color.map(x => x * intensity).
    const glm::dvec3 c = light->color * light->intensity;  // a JavaScript array of doubles in the TS core
    if (light->kind == LightKind::Ambient) {
      for (int i = 0; i < 3; ++i) out[FRAME_AMBIENT + i] = static_cast<float>(static_cast<double>(out[FRAME_AMBIENT + i]) + c[i]);
      continue;
    }
    glm::vec3 d(0.0f);
    if (light->kind == LightKind::Directional || light->kind == LightKind::Spot) {
      // Directions turn with the node but do not scale or move.
      glm::mat4 rot = w;
      rot[3] = glm::vec4(0, 0, 0, w[3][3]);
      d = math::normalize(math::transformPoint(light->direction, rot));
    }
    const int kind = light->kind == LightKind::Directional ? 0 : light->kind == LightKind::Point ? 1 : 2;
    const int n = counts[kind];
    if (n >= MAX_LIGHTS) {
      ++dropped;
      continue;
    }
    counts[kind] = n + 1;
    if (light->kind == LightKind::Directional) {
      put(FRAME_DIRECTIONAL + n * 8, d);
      put(FRAME_DIRECTIONAL + n * 8 + 4, c);
    } else if (light->kind == LightKind::Point) {
      put(FRAME_POINT + n * 12, p);
      put(FRAME_POINT + n * 12 + 4, c);
      put(FRAME_POINT + n * 12 + 8, light->attenuation);
    } else {
      const int o = FRAME_SPOT + n * 20;
      put(o, p);
      put(o + 4, d);
      put(o + 8, c);
      put(o + 12, light->attenuation);
      out[o + 16] = static_cast<float>(std::cos(light->innerAngle * M_PI / 180));
      out[o + 17] = static_cast<float>(std::cos(light->outerAngle * M_PI / 180));
    }
  }
  std::memcpy(&out[FRAME_COUNT], &counts[0], 4);
  std::memcpy(&out[FRAME_COUNT + 1], &counts[1], 4);
  std::memcpy(&out[FRAME_COUNT + 2], &counts[2], 4);
  put(FRAME_WIREFRAME, s.wireframeColor);
  out[FRAME_WIREFRAME + 3] = s.wireframeWidth;
  out[FRAME_VIEWPORT] = static_cast<float>(s.viewport[0]);
  out[FRAME_VIEWPORT + 1] = static_cast<float>(s.viewport[1]);
  if (s.shadowMatrix && s.shadowParams) {
    std::memcpy(&out[FRAME_SHADOW_MATRIX], &(*s.shadowMatrix)[0][0], 64);
    std::memcpy(&out[FRAME_SHADOW_PARAMS], s.shadowParams->data(), 16);
  }
  return dropped;
}

void beginFrame(StateCache& state, const Buffer& block, GLuint binding, Framebuffer* target, int width, int height, const std::array<float, 4>& background) {
  state.bindBufferBase(GL_UNIFORM_BUFFER, binding, block.handle());
  state.bindFramebuffer(GL_FRAMEBUFFER, target ? target->handle() : 0);
  state.viewport(0, 0, width, height);
  state.enable(Capability::ScissorTest, false);
  state.enable(Capability::StencilTest, false);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state.depthMask(true);
  glStencilMask(0xff);
  state.clearColor(background[0], background[1], background[2], background[3]);
  glClearDepthf(1);
  glClearStencil(0);
  state.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  state.enable(Capability::DepthTest, true);
  state.depthFunc(GL_LEQUAL);
}

void transparentDraws(StateCache& state, const std::function<void()>& draw) {
  state.enable(Capability::Blend, true);
  state.blendEquation(GL_FUNC_ADD);
  state.blendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state.depthMask(false);
  draw();
  state.depthMask(true);
}

}  // namespace valo

#include "render/shadows.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/math.h"

namespace valo {

namespace {

/** The fragment moves along its normal by this many texels before its lookup (shadow.glsl). */
constexpr double NORMAL_OFFSET_TEXELS = 1.5;
/** Depth bias in the map's 0..1 depth, on top of the normal offset and the pass's polygon offset. */
constexpr double DEPTH_BIAS = 0.0005;

inline float f(double x) { return static_cast<float>(x); }

std::array<glm::vec3, 8> corners(const Bounds& b) {
  std::array<glm::vec3, 8> out;
  for (int i = 0; i < 8; ++i) out[i] = {i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z};
  return out;
}

/** gl-matrix's vec3.lerp at one half. */
glm::vec3 middle(const Bounds& b) {
  const auto l = [](double a, double c) { return f(a + 0.5 * (c - a)); };
  return {l(b.min.x, b.max.x), l(b.min.y, b.max.y), l(b.min.z, b.max.z)};
}

bool casts(const SceneLight& l, LightKind kind) { return l.light->kind == kind && l.light->castShadow; }

struct Range2 {
  double min[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double max[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
};

/** The points across the light: their box in the light view's x and y. */
Range2 across(const std::array<glm::vec3, 8>& pts, const glm::mat4& view) {
  Range2 r;
  for (const auto& p : pts) {
    const glm::vec3 v = math::transformPoint(p, view);
    for (int k = 0; k < 2; ++k) {
      r.min[k] = std::min(r.min[k], static_cast<double>(v[k]));
      r.max[k] = std::max(r.max[k], static_cast<double>(v[k]));
    }
  }
  return r;
}

}  // namespace

const SceneLight* shadowLight(const std::vector<SceneLight>& lights) {
  for (const LightKind k : {LightKind::Directional, LightKind::Spot}) {
    for (const auto& l : lights)
      if (casts(l, k)) return &l;
  }
  return nullptr;
}

void castingFirst(std::vector<SceneLight>& lights, const SceneLight& caster) {
  const auto at = std::find_if(lights.begin(), lights.end(), [&](const SceneLight& l) { return l.light == caster.light && l.node == caster.node; });
  const auto first = std::find_if(lights.begin(), lights.end(), [&](const SceneLight& l) { return l.light->kind == caster.light->kind; });
  if (at != lights.end() && first != lights.end() && at > first) std::rotate(first, at, at + 1);
}

std::optional<ShadowPlan> planShadow(std::vector<SceneLight>& lights, const Bounds& receivers, const Bounds& casters, int size) {
  const SceneLight* found = shadowLight(lights);
  if (!found || receivers.empty() || casters.empty()) return std::nullopt;
  const SceneLight caster = *found;
  castingFirst(lights, caster);
  // The light's direction of travel and its position, as the Frame block has them.
  const glm::mat4& w = caster.node->worldMatrix;
  glm::mat4 rot = w;
  rot[3] = glm::vec4(0, 0, 0, w[3][3]);
  const glm::vec3 direction = math::normalize(math::transformPoint(caster.light->direction, rot));
  const glm::vec3 position(w[3]);
  const glm::vec3 up = std::abs(direction.y) < 0.99 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  std::vector<glm::vec3> all;
  for (const auto& b : {receivers, casters})
    for (const auto& p : corners(b)) all.push_back(p);
  ShadowPlan plan{caster.light->kind == LightKind::Directional ? 1 : 2, caster, Camera(), glm::mat4(1.0f), {}};
  Camera& camera = plan.camera;
  double normalOffset;
  if (caster.light->kind == LightKind::Directional) {
    const glm::vec3 centre = middle(receivers);
    const glm::vec3 eye(f(static_cast<double>(centre.x) - direction.x), f(static_cast<double>(centre.y) - direction.y), f(static_cast<double>(centre.z) - direction.z));
    camera.viewMatrix = math::lookAt(eye, centre, up);
    // Across the light: the receivers in view, within the casters' reach.
    const Range2 rx = across(corners(receivers), camera.viewMatrix), cx = across(corners(casters), camera.viewMatrix);
    const double lo[2] = {std::max(rx.min[0], cx.min[0]), std::max(rx.min[1], cx.min[1])};
    const double hi[2] = {std::min(rx.max[0], cx.max[0]), std::min(rx.max[1], cx.max[1])};
    if (!(lo[0] < hi[0]) || !(lo[1] < hi[1])) return std::nullopt;
    // Square texels: the box's larger side, centred.
    const double half = std::max(hi[0] - lo[0], hi[1] - lo[1]) * 0.5 * 1.02;
    const double cxm = (lo[0] + hi[0]) / 2, cym = (lo[1] + hi[1]) / 2;
    double near = std::numeric_limits<double>::infinity(), far = -std::numeric_limits<double>::infinity();
    for (const auto& p : all) {
      const double z = -static_cast<double>(math::transformPoint(p, camera.viewMatrix).z);
      near = std::min(near, z);
      far = std::max(far, z);
    }
    const double pad = std::max(far - near, 1e-6) * 0.01;
    camera.projectionMatrix = math::ortho(cxm - half, cxm + half, cym - half, cym + half, near - pad, far + pad);
    camera.projection = Projection::Orthographic;
    normalOffset = ((2 * half) / size) * NORMAL_OFFSET_TEXELS;
  } else {
    const glm::vec3 ahead(f(static_cast<double>(position.x) + direction.x), f(static_cast<double>(position.y) + direction.y), f(static_cast<double>(position.z) + direction.z));
    camera.viewMatrix = math::lookAt(position, ahead, up);
    double near = std::numeric_limits<double>::infinity(), far = 0;
    for (const auto& p : all) {
      const double z = -static_cast<double>(math::transformPoint(p, camera.viewMatrix).z);
      far = std::max(far, z);
      if (z > 0) near = std::min(near, z);
    }
    if (!(far > 0)) return std::nullopt;
    near = std::max(near * 0.9, far * 1e-3);
    const double fov = std::min(2 * static_cast<double>(caster.light->outerAngle) * 1.05, 170.0);
    camera.projectionMatrix = math::perspective(fov * M_PI / 180, 1, near, far * 1.01);
    camera.projection = Projection::Perspective;
    // A texel's size at the middle of the receivers.
    const double d = std::max(math::distance(middle(receivers), position), near);
    normalOffset = ((2 * d * std::tan(fov * M_PI / 360)) / size) * NORMAL_OFFSET_TEXELS;
  }
  glm::mat4 inverse;
  if (math::invert(camera.viewMatrix, inverse)) camera.position = glm::vec3(inverse[3]);
  camera.viewProjection = math::multiply(camera.projectionMatrix, camera.viewMatrix);
  // Clip space to texture space: x, y and depth from -1..1 to 0..1.
  glm::mat4 toTexture(0.5f);
  toTexture[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  plan.matrix = math::multiply(toTexture, camera.viewProjection);
  plan.params = {f(normalOffset), f(1.0 / size), f(DEPTH_BIAS), 0};
  return plan;
}

void drawShadowPass(StateCache& state, Framebuffer& map, Buffer& block, GLuint binding, const ShadowPlan& plan, const std::function<void()>& draw) {
  std::array<float, FRAME_FLOATS> data{};
  FrameSettings fs;
  fs.srgbOutput = false;
  fs.wireframeColor = glm::vec3(0.0f);
  fs.wireframeWidth = 0;
  fs.viewport[0] = map.width();
  fs.viewport[1] = map.height();
  packFrame(data, plan.camera, {}, fs);
  block.update(data.data(), FRAME_BYTES);
  ++state.stats.bufferUploads;
  state.reset();  // the upload bound the uniform buffer target
  state.bindBufferBase(GL_UNIFORM_BUFFER, binding, block.handle());
  state.bindFramebuffer(GL_FRAMEBUFFER, map.handle());
  state.viewport(0, 0, map.width(), map.height());
  state.enable(Capability::ScissorTest, false);
  state.enable(Capability::Blend, false);
  state.depthMask(true);
  glClearDepthf(1);
  state.clear(GL_DEPTH_BUFFER_BIT);
  state.enable(Capability::DepthTest, true);
  state.depthFunc(GL_LEQUAL);
  state.enable(Capability::PolygonOffsetFill, true);
  state.polygonOffset(2, 2);
  draw();
  state.enable(Capability::PolygonOffsetFill, false);
}

void shadowMap(std::unique_ptr<Framebuffer>& current, int size) {
  if (current && current->width() == size) return;
  current.reset();
  current = std::make_unique<Framebuffer>(size, size, DepthTexture{});
}

}  // namespace valo

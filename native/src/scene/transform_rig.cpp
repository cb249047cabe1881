#include "scene/transform_rig.h"

#include <cmath>

#include "scene/math.h"

namespace valo {

namespace {

inline float f(double x) { return static_cast<float>(x); }
constexpr double kDeg = M_PI / 180;

// gl-matrix's vec3 operations on Float32Array vectors: each result rounds to float.
glm::vec3 add(const glm::vec3& a, const glm::vec3& b) { return {f(double(a.x) + b.x), f(double(a.y) + b.y), f(double(a.z) + b.z)}; }
glm::vec3 sub(const glm::vec3& a, const glm::vec3& b) { return {f(double(a.x) - b.x), f(double(a.y) - b.y), f(double(a.z) - b.z)}; }
glm::vec3 mul(const glm::vec3& a, const glm::vec3& b) { return {f(double(a.x) * b.x), f(double(a.y) * b.y), f(double(a.z) * b.z)}; }
glm::vec3 vec(const std::optional<glm::dvec3>& v, double fallback) {
  return v ? glm::vec3(f(v->x), f(v->y), f(v->z)) : glm::vec3(f(fallback));
}

/** T · R · S from a translation, a rotation matrix and a scale. */
glm::mat4 compose(const glm::vec3& t, const glm::mat4& r, const glm::vec3& s) {
  glm::mat4 out = r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) out[c][k] = f(double(out[c][k]) * s[c]);
  out[3][0] = t.x;
  out[3][1] = t.y;
  out[3][2] = t.z;
  return out;
}

struct Parts {
  glm::vec3 translation;
  glm::mat4 rotation;
  glm::vec3 scale;
};

Parts rigParts(const TransformRig& t) {
  glm::mat4 rotation = math::multiply(eulerMatrix(t.preRotation.value_or(glm::dvec3(0)), "ZYX"), eulerMatrix(t.rotation.value_or(glm::dvec3(0)), t.eulerOrder));
  glm::mat4 post;
  if (!math::invert(eulerMatrix(t.postRotation.value_or(glm::dvec3(0)), "ZYX"), post)) post = glm::mat4(1.0f);
  rotation = math::multiply(rotation, post);
  const glm::vec3 scale = vec(t.scale, 1);
  const glm::vec3 sp = vec(t.scalingPivot, 0), rp = vec(t.rotationPivot, 0);
  // The origin through Sp⁻¹, S, Sp, Soff, Rp⁻¹, R, Rp, Roff and T.
  glm::vec3 p = -sp;
  p = mul(p, scale);
  p = add(p, sp);
  p = add(p, vec(t.scalingOffset, 0));
  p = sub(p, rp);
  p = math::transformPoint(p, rotation);
  p = add(p, rp);
  p = add(p, vec(t.rotationOffset, 0));
  p = add(p, vec(t.translation, 0));
  return {p, rotation, scale};
}

}  // namespace

glm::mat4 eulerMatrix(const glm::dvec3& deg, const std::string& order) {
  glm::mat4 m(1.0f);
  for (const char axis : order) {
    const int i = axis == 'X' ? 0 : axis == 'Y' ? 1 : 2;
    const double a = deg[i] * kDeg;
    if (axis == 'X') m = math::rotateX(m, a);
    else if (axis == 'Y') m = math::rotateY(m, a);
    else m = math::rotateZ(m, a);
  }
  return m;
}

RigState plainState(const glm::mat4& local, const RigState& parent) {
  const glm::vec3 s = math::getScaling(local);
  glm::mat4 u = local;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (s[c] > 0) u[c][k] = f(double(u[c][k]) / s[c]);
  return {math::multiply(parent.world, local), math::multiply(parent.world, u), s, std::nullopt};
}

ComposedRig composeRig(const TransformRig& t, const RigState& parent) {
  const Parts p = rigParts(t);
  const int mode = t.inheritType;
  if (mode != 0 && mode != 2) {
    const glm::mat4 local = compose(p.translation, p.rotation, p.scale);
    const glm::mat4 unscaledLocal = compose(p.translation, p.rotation, glm::vec3(1.0f));
    return {local, {math::multiply(parent.world, local), math::multiply(parent.world, unscaledLocal), p.scale, std::nullopt}};
  }
  const std::optional<glm::vec3> source = mode == 0 ? std::optional<glm::vec3>(parent.inheritScale) : parent.scaleSource;
  const glm::vec3 s = source ? mul(p.scale, *source) : p.scale;
  const glm::vec3 tr = mul(p.translation, parent.inheritScale);
  const glm::mat4 world = math::multiply(parent.unscaled, compose(tr, p.rotation, s));
  const glm::mat4 unscaled = math::multiply(parent.unscaled, compose(tr, p.rotation, glm::vec3(1.0f)));
  glm::mat4 inv;
  const glm::mat4 local = math::invert(parent.world, inv) ? math::multiply(inv, world) : world;
  return {local, {world, unscaled, s, source}};
}

}  // namespace valo

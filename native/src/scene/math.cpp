#include "scene/math.h"

#include <cmath>

namespace valo::math {

namespace {
inline float f(double x) { return static_cast<float>(x); }
}  // namespace

glm::mat4 multiply(const glm::mat4& a, const glm::mat4& b) {
  glm::mat4 out;
  for (int c = 0; c < 4; ++c) {
    const double b0 = b[c][0], b1 = b[c][1], b2 = b[c][2], b3 = b[c][3];
    for (int r = 0; r < 4; ++r) out[c][r] = f(b0 * a[0][r] + b1 * a[1][r] + b2 * a[2][r] + b3 * a[3][r]);
  }
  return out;
}

glm::mat4 fromRotationTranslationScale(const glm::quat& q, const glm::vec3& v, const glm::vec3& s) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  const double x2 = x + x, y2 = y + y, z2 = z + z;
  const double xx = x * x2, xy = x * y2, xz = x * z2, yy = y * y2, yz = y * z2, zz = z * z2;
  const double wx = w * x2, wy = w * y2, wz = w * z2;
  const double sx = s.x, sy = s.y, sz = s.z;
  glm::mat4 o(1.0f);
  o[0][0] = f((1 - (yy + zz)) * sx);
  o[0][1] = f((xy + wz) * sx);
  o[0][2] = f((xz - wy) * sx);
  o[0][3] = 0;
  o[1][0] = f((xy - wz) * sy);
  o[1][1] = f((1 - (xx + zz)) * sy);
  o[1][2] = f((yz + wx) * sy);
  o[1][3] = 0;
  o[2][0] = f((xz + wy) * sz);
  o[2][1] = f((yz - wx) * sz);
  o[2][2] = f((1 - (xx + yy)) * sz);
  o[2][3] = 0;
  o[3] = glm::vec4(v, 1.0f);
  return o;
}

glm::quat fromEuler(double x, double y, double z) {
  const double halfToRad = M_PI / 360;
  x *= halfToRad;
  y *= halfToRad;
  z *= halfToRad;
  const double sx = std::sin(x), cx = std::cos(x), sy = std::sin(y), cy = std::cos(y), sz = std::sin(z), cz = std::cos(z);
  glm::quat q;
  q.x = f(sx * cy * cz - cx * sy * sz);
  q.y = f(cx * sy * cz + sx * cy * sz);
  q.z = f(cx * cy * sz - sx * sy * cz);
  q.w = f(cx * cy * cz + sx * sy * sz);
  return q;
}

glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up) {
  const double ex = eye.x, ey = eye.y, ez = eye.z, ux = up.x, uy = up.y, uz = up.z;
  const double cx = center.x, cy = center.y, cz = center.z;
  constexpr double kEpsilon = 0.000001;
  if (std::abs(ex - cx) < kEpsilon && std::abs(ey - cy) < kEpsilon && std::abs(ez - cz) < kEpsilon) return glm::mat4(1.0f);
  double z0 = ex - cx, z1 = ey - cy, z2 = ez - cz;
  double len = 1 / std::hypot(z0, z1, z2);
  z0 *= len;
  z1 *= len;
  z2 *= len;
  double x0 = uy * z2 - uz * z1, x1 = uz * z0 - ux * z2, x2 = ux * z1 - uy * z0;
  len = std::hypot(x0, x1, x2);
  if (len == 0) x0 = x1 = x2 = 0;
  else {
    len = 1 / len;
    x0 *= len;
    x1 *= len;
    x2 *= len;
  }
  double y0 = z1 * x2 - z2 * x1, y1 = z2 * x0 - z0 * x2, y2 = z0 * x1 - z1 * x0;
  len = std::hypot(y0, y1, y2);
  if (len == 0) y0 = y1 = y2 = 0;
  else {
    len = 1 / len;
    y0 *= len;
    y1 *= len;
    y2 *= len;
  }
  glm::mat4 o;
  o[0] = glm::vec4(f(x0), f(y0), f(z0), 0);
  o[1] = glm::vec4(f(x1), f(y1), f(z1), 0);
  o[2] = glm::vec4(f(x2), f(y2), f(z2), 0);
  o[3] = glm::vec4(f(-(x0 * ex + x1 * ey + x2 * ez)), f(-(y0 * ex + y1 * ey + y2 * ez)), f(-(z0 * ex + z1 * ey + z2 * ez)), 1);
  return o;
}

glm::mat4 perspective(double fovy, double aspect, double near, double far) {
  const double t = 1.0 / std::tan(fovy / 2);
  glm::mat4 o(0.0f);
  o[0][0] = f(t / aspect);
  o[1][1] = f(t);
  o[2][3] = -1;
  const double nf = 1 / (near - far);
  o[2][2] = f((far + near) * nf);
  o[3][2] = f(2 * far * near * nf);
  return o;
}

glm::mat4 ortho(double left, double right, double bottom, double top, double near, double far) {
  const double lr = 1 / (left - right), bt = 1 / (bottom - top), nf = 1 / (near - far);
  glm::mat4 o(0.0f);
  o[0][0] = f(-2 * lr);
  o[1][1] = f(-2 * bt);
  o[2][2] = f(2 * nf);
  o[3] = glm::vec4(f((left + right) * lr), f((top + bottom) * bt), f((far + near) * nf), 1);
  return o;
}

glm::mat3 normalFromMat4(const glm::mat4& m) {
  const double a00 = m[0][0], a01 = m[0][1], a02 = m[0][2], a03 = m[0][3];
  const double a10 = m[1][0], a11 = m[1][1], a12 = m[1][2], a13 = m[1][3];
  const double a20 = m[2][0], a21 = m[2][1], a22 = m[2][2], a23 = m[2][3];
  const double a30 = m[3][0], a31 = m[3][1], a32 = m[3][2], a33 = m[3][3];
  const double b00 = a00 * a11 - a01 * a10, b01 = a00 * a12 - a02 * a10, b02 = a00 * a13 - a03 * a10;
  const double b03 = a01 * a12 - a02 * a11, b04 = a01 * a13 - a03 * a11, b05 = a02 * a13 - a03 * a12;
  const double b06 = a20 * a31 - a21 * a30, b07 = a20 * a32 - a22 * a30, b08 = a20 * a33 - a23 * a30;
  const double b09 = a21 * a32 - a22 * a31, b10 = a21 * a33 - a23 * a31, b11 = a22 * a33 - a23 * a32;
  double det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (det == 0) return glm::mat3(1.0f);  // gl-matrix leaves its output, a fresh node's identity, alone
  det = 1.0 / det;
  glm::mat3 o;
  o[0][0] = f((a11 * b11 - a12 * b10 + a13 * b09) * det);
  o[0][1] = f((a12 * b08 - a10 * b11 - a13 * b07) * det);
  o[0][2] = f((a10 * b10 - a11 * b08 + a13 * b06) * det);
  o[1][0] = f((a02 * b10 - a01 * b11 - a03 * b09) * det);
  o[1][1] = f((a00 * b11 - a02 * b08 + a03 * b07) * det);
  o[1][2] = f((a01 * b08 - a00 * b10 - a03 * b06) * det);
  o[2][0] = f((a31 * b05 - a32 * b04 + a33 * b03) * det);
  o[2][1] = f((a32 * b02 - a30 * b05 - a33 * b01) * det);
  o[2][2] = f((a30 * b04 - a31 * b02 + a33 * b00) * det);
  return o;
}

double determinant(const glm::mat3& m) {
  const double a00 = m[0][0], a01 = m[0][1], a02 = m[0][2];
  const double a10 = m[1][0], a11 = m[1][1], a12 = m[1][2];
  const double a20 = m[2][0], a21 = m[2][1], a22 = m[2][2];
  return a00 * (a22 * a11 - a12 * a21) + a01 * (-a22 * a10 + a12 * a20) + a02 * (a21 * a10 - a11 * a20);
}

glm::vec3 transformPoint(const glm::vec3& p, const glm::mat4& m) {
  const double x = p.x, y = p.y, z = p.z;
  double w = m[0][3] * x + m[1][3] * y + m[2][3] * z + m[3][3];
  if (w == 0) w = 1;
  return {f((m[0][0] * x + m[1][0] * y + m[2][0] * z + m[3][0]) / w), f((m[0][1] * x + m[1][1] * y + m[2][1] * z + m[3][1]) / w),
          f((m[0][2] * x + m[1][2] * y + m[2][2] * z + m[3][2]) / w)};
}

glm::vec3 normalize(const glm::vec3& v) {
  const double x = v.x, y = v.y, z = v.z;
  double len = x * x + y * y + z * z;
  if (len > 0) len = 1 / std::sqrt(len);
  return {f(x * len), f(y * len), f(z * len)};
}

double distance(const glm::vec3& a, const glm::vec3& b) {
  return std::hypot(static_cast<double>(b.x) - a.x, static_cast<double>(b.y) - a.y, static_cast<double>(b.z) - a.z);
}


bool invert(const glm::mat4& m, glm::mat4& out) {
  const double a00 = m[0][0], a01 = m[0][1], a02 = m[0][2], a03 = m[0][3];
  const double a10 = m[1][0], a11 = m[1][1], a12 = m[1][2], a13 = m[1][3];
  const double a20 = m[2][0], a21 = m[2][1], a22 = m[2][2], a23 = m[2][3];
  const double a30 = m[3][0], a31 = m[3][1], a32 = m[3][2], a33 = m[3][3];
  const double b00 = a00 * a11 - a01 * a10, b01 = a00 * a12 - a02 * a10, b02 = a00 * a13 - a03 * a10;
  const double b03 = a01 * a12 - a02 * a11, b04 = a01 * a13 - a03 * a11, b05 = a02 * a13 - a03 * a12;
  const double b06 = a20 * a31 - a21 * a30, b07 = a20 * a32 - a22 * a30, b08 = a20 * a33 - a23 * a30;
  const double b09 = a21 * a32 - a22 * a31, b10 = a21 * a33 - a23 * a31, b11 = a22 * a33 - a23 * a32;
  double det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (det == 0) return false;
  det = 1.0 / det;
  out[0][0] = f((a11 * b11 - a12 * b10 + a13 * b09) * det);
  out[0][1] = f((a02 * b10 - a01 * b11 - a03 * b09) * det);
  out[0][2] = f((a31 * b05 - a32 * b04 + a33 * b03) * det);
  out[0][3] = f((a22 * b04 - a21 * b05 - a23 * b03) * det);
  out[1][0] = f((a12 * b08 - a10 * b11 - a13 * b07) * det);
  out[1][1] = f((a00 * b11 - a02 * b08 + a03 * b07) * det);
  out[1][2] = f((a32 * b02 - a30 * b05 - a33 * b01) * det);
  out[1][3] = f((a20 * b05 - a22 * b02 + a23 * b01) * det);
  out[2][0] = f((a10 * b10 - a11 * b08 + a13 * b06) * det);
  out[2][1] = f((a01 * b08 - a00 * b10 - a03 * b06) * det);
  out[2][2] = f((a30 * b04 - a31 * b02 + a33 * b00) * det);
  out[2][3] = f((a21 * b02 - a20 * b04 - a23 * b00) * det);
  out[3][0] = f((a11 * b07 - a10 * b09 - a12 * b06) * det);
  out[3][1] = f((a00 * b09 - a01 * b07 + a02 * b06) * det);
  out[3][2] = f((a31 * b01 - a30 * b03 - a32 * b00) * det);
  out[3][3] = f((a20 * b03 - a21 * b01 + a22 * b00) * det);
  return true;
}

glm::mat4 rotateX(const glm::mat4& a, double rad) {
  const double s = std::sin(rad), c = std::cos(rad);
  glm::mat4 o = a;
  for (int r = 0; r < 4; ++r) {
    const double a1 = a[1][r], a2 = a[2][r];
    o[1][r] = f(a1 * c + a2 * s);
    o[2][r] = f(a2 * c - a1 * s);
  }
  return o;
}

glm::mat4 rotateY(const glm::mat4& a, double rad) {
  const double s = std::sin(rad), c = std::cos(rad);
  glm::mat4 o = a;
  for (int r = 0; r < 4; ++r) {
    const double a0 = a[0][r], a2 = a[2][r];
    o[0][r] = f(a0 * c - a2 * s);
    o[2][r] = f(a0 * s + a2 * c);
  }
  return o;
}

glm::mat4 rotateZ(const glm::mat4& a, double rad) {
  const double s = std::sin(rad), c = std::cos(rad);
  glm::mat4 o = a;
  for (int r = 0; r < 4; ++r) {
    const double a0 = a[0][r], a1 = a[1][r];
    o[0][r] = f(a0 * c + a1 * s);
    o[1][r] = f(a1 * c - a0 * s);
  }
  return o;
}

glm::vec3 getScaling(const glm::mat4& m) {
  return {f(std::hypot(static_cast<double>(m[0][0]), static_cast<double>(m[0][1]), static_cast<double>(m[0][2]))),
          f(std::hypot(static_cast<double>(m[1][0]), static_cast<double>(m[1][1]), static_cast<double>(m[1][2]))),
          f(std::hypot(static_cast<double>(m[2][0]), static_cast<double>(m[2][1]), static_cast<double>(m[2][2])))};
}

glm::vec3 transformMat3(const glm::vec3& v, const glm::mat3& m) {
  const double x = v.x, y = v.y, z = v.z;
  return {f(x * m[0][0] + y * m[1][0] + z * m[2][0]), f(x * m[0][1] + y * m[1][1] + z * m[2][1]), f(x * m[0][2] + y * m[1][2] + z * m[2][2])};
}

bool normalMatrix(const glm::mat4& m, glm::mat3& out) {
  glm::mat4 unused;
  if (!invert(m, unused)) return false;  // the same determinant as normalFromMat4's
  out = normalFromMat4(m);
  return true;
}

}  // namespace valo::math

#include "scene/deform.h"

#include <array>
#include <cmath>
#include <cstring>
#include <optional>

#include "scene/math.h"

namespace valo {

namespace {

inline float f(double x) { return static_cast<float>(x); }
using Quat = std::array<float, 4>;  // x, y, z, w, as gl-matrix's quat

/** Float offset of an attribute in a vertex, or -1. */
long floatOffset(const Geometry& g, const char* name) {
  const VertexAttribute* a = g.attribute(name);
  return a ? static_cast<long>(a->offset / 4) : -1;
}

// gl-matrix's mat4.getRotation, quat.multiply, mat3.fromQuat and mat3.multiply, for the
// dual-quaternion path (Float32Array results, double arithmetic).
Quat getRotation(const glm::mat4& m) {
  const glm::vec3 s = math::getScaling(m);
  const double is1 = 1.0 / s.x, is2 = 1.0 / s.y, is3 = 1.0 / s.z;
  const double sm11 = m[0][0] * is1, sm12 = m[0][1] * is2, sm13 = m[0][2] * is3;
  const double sm21 = m[1][0] * is1, sm22 = m[1][1] * is2, sm23 = m[1][2] * is3;
  const double sm31 = m[2][0] * is1, sm32 = m[2][1] * is2, sm33 = m[2][2] * is3;
  const double trace = sm11 + sm22 + sm33;
  double S;
  if (trace > 0) {
    S = std::sqrt(trace + 1.0) * 2;
    return {f((sm23 - sm32) / S), f((sm31 - sm13) / S), f((sm12 - sm21) / S), f(0.25 * S)};
  }
  if (sm11 > sm22 && sm11 > sm33) {
    S = std::sqrt(1.0 + sm11 - sm22 - sm33) * 2;
    return {f(0.25 * S), f((sm12 + sm21) / S), f((sm31 + sm13) / S), f((sm23 - sm32) / S)};
  }
  if (sm22 > sm33) {
    S = std::sqrt(1.0 + sm22 - sm11 - sm33) * 2;
    return {f((sm12 + sm21) / S), f(0.25 * S), f((sm23 + sm32) / S), f((sm31 - sm13) / S)};
  }
  S = std::sqrt(1.0 + sm33 - sm11 - sm22) * 2;
  return {f((sm31 + sm13) / S), f((sm23 + sm32) / S), f(0.25 * S), f((sm12 - sm21) / S)};
}

Quat normalized(const Quat& q) {
  double len = double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3];
  if (len > 0) len = 1 / std::sqrt(len);
  return {f(q[0] * len), f(q[1] * len), f(q[2] * len), f(q[3] * len)};
}

Quat multiply(const Quat& a, const Quat& b) {
  const double ax = a[0], ay = a[1], az = a[2], aw = a[3], bx = b[0], by = b[1], bz = b[2], bw = b[3];
  return {f(ax * bw + aw * bx + ay * bz - az * by), f(ay * bw + aw * by + az * bx - ax * bz), f(az * bw + aw * bz + ax * by - ay * bx), f(aw * bw - ax * bx - ay * by - az * bz)};
}

/** Column-major 3×3, as gl-matrix's mat3. */
using Mat3 = std::array<double, 9>;

Mat3 fromQuat(const Quat& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double x2 = x + x, y2 = y + y, z2 = z + z;
  const double xx = x * x2, yx = y * x2, yy = y * y2, zx = z * x2, zy = z * y2, zz = z * z2, wx = w * x2, wy = w * y2, wz = w * z2;
  return {f(1 - yy - zz), f(yx + wz), f(zx - wy), f(yx - wz), f(1 - xx - zz), f(zy + wx), f(zx + wy), f(zy - wx), f(1 - xx - yy)};
}

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 o;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) o[c * 3 + r] = f(b[c * 3] * a[r] + b[c * 3 + 1] * a[3 + r] + b[c * 3 + 2] * a[6 + r]);
  return o;
}

/** A bone matrix as [real xyzw, dual xyzw] for its rotation and translation, then its scale part (9). */
std::array<double, 17> dualQuaternion(const glm::mat4& m) {
  const Quat r = normalized(getRotation(m));
  const Quat d = multiply(Quat{m[3][0], m[3][1], m[3][2], 0}, r);
  double dot = double(r[0]) * r[0] + double(r[1]) * r[1] + double(r[2]) * r[2] + double(r[3]) * r[3];
  const double inv = dot ? 1 / dot : 0;
  const Quat rInv{f(-r[0] * inv), f(-r[1] * inv), f(-r[2] * inv), f(r[3] * inv)};
  const Mat3 linear{m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]};
  const Mat3 rest = multiply(fromQuat(rInv), linear);
  std::array<double, 17> out{r[0], r[1], r[2], r[3], d[0] / 2.0, d[1] / 2.0, d[2] / 2.0, d[3] / 2.0};
  for (int i = 0; i < 9; ++i) out[8 + i] = rest[i];
  return out;
}

glm::mat4 fromDualQuaternion(const std::array<double, 17>& b, double total) {
  const double len = std::hypot(std::hypot(b[0], b[1]), std::hypot(b[2], b[3]));
  const Quat r{f(b[0] / len), f(b[1] / len), f(b[2] / len), f(b[3] / len)};
  const Quat d{f(b[4] / len), f(b[5] / len), f(b[6] / len), f(b[7] / len)};
  const Quat t = multiply(d, Quat{-r[0], -r[1], -r[2], r[3]});
  Mat3 scale;
  for (int i = 0; i < 9; ++i) scale[i] = b[8 + i] / total;
  const Mat3 rs = multiply(fromQuat(r), scale);
  glm::mat4 o(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) o[c][k] = f(rs[c * 3 + k]);
  o[3] = glm::vec4(f(2.0 * t[0]), f(2.0 * t[1]), f(2.0 * t[2]), 1.0f);
  return o;
}

void skinVertices(const Geometry& base, std::vector<float>& dst, const Skin& skin, const glm::mat4& meshWorld, long pos, long nrm) {
  const VertexAttribute* idxAttr = base.attribute("aSkinIndex");
  const long wgt = floatOffset(base, "aSkinWeight");
  if (!idxAttr || wgt < 0) return;
  const size_t stride = static_cast<size_t>(base.layout.stride);
  const size_t strideF = stride / 4;
  // Each bone's matrix from geometry space to the mesh node's: meshWorld⁻¹ · Bᵢ · Tᵢ.
  glm::mat4 toLocal;
  if (!math::invert(meshWorld, toLocal)) toLocal = glm::mat4(1.0f);
  std::vector<std::optional<glm::mat4>> bones;
  for (size_t i = 0; i < skin.bones.size(); ++i) {
    if (skin.bindTransforms.size() < (i + 1) * 16 || !skin.bones[i]) {
      bones.emplace_back();
      continue;
    }
    glm::mat4 t;
    std::memcpy(&t[0][0], &skin.bindTransforms[i * 16], 64);
    bones.emplace_back(math::multiply(toLocal, math::multiply(skin.bones[i]->worldMatrix, t)));
  }
  const bool dq = skin.method == SkinningMethod::DualQuaternion;
  std::vector<std::array<double, 17>> dqs;
  if (dq)
    for (const auto& b : bones) dqs.push_back(b ? dualQuaternion(*b) : std::array<double, 17>{});
  glm::mat4 m(0.0f);
  glm::mat3 nm(1.0f);
  std::array<int, 4> lastBones{-1, -1, -1, -1};
  std::array<float, 4> lastWeights{};
  double lastTotal = 0;
  bool lastNormal = false;
  const std::uint8_t* bytes = base.vertices.data();
  for (std::int64_t i = 0; i < base.vertexCount; ++i) {
    const size_t o = static_cast<size_t>(i) * strideF;
    // Neighbouring vertices mostly have the same bones and weights: reuse the last matrix.
    bool same = true;
    for (int k = 0; k < 4; ++k) {
      std::uint16_t bone;
      std::memcpy(&bone, bytes + static_cast<size_t>(i) * stride + idxAttr->offset + k * 2, 2);
      const float w = dst[o + wgt + k];
      if (bone != lastBones[k] || !(w == lastWeights[k])) same = false;
      lastBones[k] = bone;
      lastWeights[k] = w;
    }
    if (!same) {
      m = glm::mat4(0.0f);
      double total = 0;
      std::array<double, 17> blend{};
      for (int k = 0; k < 4; ++k) {
        const double w = lastWeights[k];
        const size_t b = static_cast<size_t>(lastBones[k]);
        if (!(w > 0) || b >= bones.size() || !bones[b]) continue;
        total += w;
        if (dq) {
          const auto& d = dqs[b];
          // Each rotation in the same hemisphere as the first, as dual-quaternion blending needs.
          const double s = blend[0] * d[0] + blend[1] * d[1] + blend[2] * d[2] + blend[3] * d[3] < 0 ? -w : w;
          for (int c = 0; c < 8; ++c) blend[c] += s * d[c];
          for (int c = 8; c < 17; ++c) blend[c] += w * d[c];
        } else {
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = f(m[c][r] + w * (*bones[b])[c][r]);
        }
      }
      lastTotal = total;
      if (total > 0) {
        if (dq) m = fromDualQuaternion(blend, total);
        else
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = f(m[c][r] / total);
        lastNormal = nrm >= 0 && math::normalMatrix(m, nm);
      }
    }
    if (lastTotal == 0) continue;
    const glm::vec3 p = math::transformPoint({dst[o + pos], dst[o + pos + 1], dst[o + pos + 2]}, m);
    dst[o + pos] = p.x;
    dst[o + pos + 1] = p.y;
    dst[o + pos + 2] = p.z;
    if (lastNormal) {
      const glm::vec3 n = math::normalize(math::transformMat3({dst[o + nrm], dst[o + nrm + 1], dst[o + nrm + 2]}, nm));
      dst[o + nrm] = n.x;
      dst[o + nrm + 1] = n.y;
      dst[o + nrm + 2] = n.z;
    }
  }
}

}  // namespace

bool isDeformable(const Mesh& mesh) { return mesh.base && (mesh.skin || !mesh.morphTargets.empty()); }

bool deformMesh(Mesh& mesh, const glm::mat4& meshWorld) {
  if (!isDeformable(mesh) || !mesh.geometry) return false;
  const Geometry& base = *mesh.base;
  Geometry& g = *mesh.geometry;
  // The vertices as floats (every attribute is 4-byte aligned where deformation reads it).
  std::vector<float> dst(base.vertices.size() / 4);
  std::memcpy(dst.data(), base.vertices.data(), dst.size() * 4);
  const size_t strideF = static_cast<size_t>(base.layout.stride) / 4;
  const long pos = floatOffset(base, "aPosition"), nrm = floatOffset(base, "aNormal");
  const auto n = static_cast<size_t>(base.vertexCount);
  // Blend shapes: the base holds each at its stored weight; add the change from it.
  if (pos >= 0 && !mesh.morphWeights.empty())
    for (size_t k = 0; k < mesh.morphTargets.size(); ++k) {
      const MorphTarget& t = mesh.morphTargets[k];
      const double dw = (k < mesh.morphWeights.size() ? double(mesh.morphWeights[k]) : 0.0) - t.weight;
      if (dw == 0 || !t.relative || t.position.size() < n * 3) continue;
      for (size_t v = 0; v < n; ++v) {
        const size_t o = v * strideF + pos;
        for (int c = 0; c < 3; ++c) dst[o + c] = f(dst[o + c] + dw * t.position[v * 3 + c]);
      }
      // Normals turn with the shape; the shaders (and the skin below) normalise them.
      if (nrm < 0 || t.normal.size() < n * 3) continue;
      for (size_t v = 0; v < n; ++v) {
        const size_t o = v * strideF + nrm;
        for (int c = 0; c < 3; ++c) dst[o + c] = f(dst[o + c] + dw * t.normal[v * 3 + c]);
      }
    }
  if (mesh.skin && pos >= 0) skinVertices(base, dst, *mesh.skin, meshWorld, pos, nrm);
  Bounds b;
  if (pos >= 0)
    for (size_t v = 0; v < n; ++v) b.expand({dst[v * strideF + pos], dst[v * strideF + pos + 1], dst[v * strideF + pos + 2]});
  std::memcpy(g.vertices.data(), dst.data(), std::min(g.vertices.size(), dst.size() * 4));
  g.changed(b);
  return true;
}

int deformAll(Node& root) {
  int n = 0;
  root.traverse([&](Node& node) {
    if (node.mesh && deformMesh(*node.mesh, node.worldMatrix)) ++n;
    return true;
  });
  return n;
}

}  // namespace valo

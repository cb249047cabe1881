// Mirrors src/scene/transform-rig.ts: a node's local matrix from FBX's transform model,
//   T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ · Soff · Sp · S · Sp⁻¹
// with the parent's scale inherited as InheritType says (ufbx's composition). Each step
// rounds to float where gl-matrix does, so both cores pose a clip to the same matrices.
#pragma once
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace valo {

/** A node's transform in FBX's model; every member optional, as in the .valo file. */
struct TransformRig {
  std::optional<glm::dvec3> translation, rotation, preRotation, postRotation, scale;
  std::optional<glm::dvec3> scalingOffset, scalingPivot, rotationOffset, rotationPivot;
  /** three.js's intrinsic order for the FBX RotationOrder (`ZYX` for FBX's XYZ). */
  std::string eulerOrder = "ZYX";
  /** 0 RrSs, 1 RSrs (plain composition), 2 Rrs. */
  int inheritType = 1;
};

/** Rotation from Euler angles in degrees, applied in three.js's intrinsic `order` (M = R1 · R2 · R3). */
glm::mat4 eulerMatrix(const glm::dvec3& degrees, const std::string& order = "ZYX");

/** What a node hands its children (src/scene/transform-rig.ts, RigState). */
struct RigState {
  glm::mat4 world{1.0f};
  glm::mat4 unscaled{1.0f};
  glm::vec3 inheritScale{1.0f};
  /** For Rrs children: the inherit scale they take, or none. */
  std::optional<glm::vec3> scaleSource;
};

/** The state of a node whose local matrix is plain, not made from a rig. */
RigState plainState(const glm::mat4& local, const RigState& parent);

struct ComposedRig {
  glm::mat4 local;
  RigState state;
};

/** The rig's local matrix under its parent's state, and its own state for its children. */
ComposedRig composeRig(const TransformRig& rig, const RigState& parent);

}  // namespace valo

// Mirrors src/scene/clip.ts: what one animation stack moves, as curves on valo's objects.
// Node transforms take their Lcl translation, rotation and scaling from curves and the rest
// from the rig the file stores; blend shapes take weights, lights intensity and colour,
// cameras their field of view. sampleClip() evaluates a clip at a time into a pose;
// poseScene() and applyPoseValues() put it on the scene. Rotation is interpolated as the
// FBX SDK does, per Euler channel (the TS core's default; its quaternion option is not here).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scene/curve.h"
#include "scene/node.h"

namespace valo {

/** X, Y and Z curves, any of which may be missing (that axis keeps its stored value). */
using CurveTriple = std::array<std::optional<AnimationCurve>, 3>;

struct TransformTrack {
  Node* node;
  /** Translation, rotation (degrees) and scale; a missing triple keeps the rig's values. */
  std::optional<CurveTriple> translation, rotation, scale;
};

struct WeightTrack {
  Mesh* mesh;
  /** Index into mesh->morphTargets. */
  size_t target;
  /** Percent, as FBX's DeformPercent. */
  AnimationCurve curve;
};

struct LightTrack {
  /** The node whose light it animates. */
  Node* node;
  /** FBX's Intensity (percent). */
  std::optional<AnimationCurve> intensity;
  /** sRGB colour channels, turned linear as stored ones are. */
  std::optional<CurveTriple> color;
};

struct CameraTrack {
  Node* node;
  /** Vertical field of view, degrees. */
  AnimationCurve fov;
};

struct Clip {
  std::string name;
  /** Seconds on the file's time line where the clip starts; clip time 0 is this. */
  double start = 0;
  double duration = 0;
  double frameRate = 30;
  std::vector<TransformTrack> transforms;
  std::vector<WeightTrack> weights;
  std::vector<LightTrack> lights;
  std::vector<CameraTrack> cameras;

  /** Animated properties, counted as FBX counts curve nodes: one per vector or number. */
  size_t channels() const;
};

/** A clip evaluated at one time: each track's values, in the clip's track order. */
struct ClipPose {
  const Clip* clip = nullptr;
  double time = 0;
  /** Per transform track: translation, rotation (Euler degrees), scale. */
  std::vector<double> trs;
  std::vector<double> weights;
  /** Per light track: intensity, then R, G, B; NaN where not animated. */
  std::vector<double> lights;
  std::vector<double> fovs;
};

/** The clip's values at `time` seconds from its start. */
ClipPose sampleClip(const Clip& clip, double time);

/**
 * Recomposes every node under `root` that has a rig, parents first: animated ones from the
 * pose's channels (null: none), the others from their stored rig. Sets their matrices.
 */
void poseScene(Node& root, const ClipPose* pose);

/** The pose's weights, light values and fields of view on their meshes, lights and cameras. */
void applyPoseValues(const ClipPose& pose);

}  // namespace valo

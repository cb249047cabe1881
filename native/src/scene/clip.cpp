#include "scene/clip.h"

#include <cmath>
#include <limits>
#include <map>

#include "image/mipmaps.h"
#include "scene/math.h"

namespace valo {

size_t Clip::channels() const {
  size_t n = 0;
  for (const auto& t : transforms) n += (t.translation ? 1 : 0) + (t.rotation ? 1 : 0) + (t.scale ? 1 : 0);
  for (const auto& l : lights) n += (l.intensity ? 1 : 0) + (l.color ? 1 : 0);
  return n + weights.size() + cameras.size();
}

namespace {

void triple(const std::optional<CurveTriple>& c, double t, const std::optional<glm::dvec3>& stored, double fallback, std::vector<double>& out, size_t at) {
  for (int i = 0; i < 3; ++i) {
    const auto* curve = c && (*c)[i] ? &*(*c)[i] : nullptr;
    out[at + i] = curve ? curve->evaluate(t) : stored ? (*stored)[i] : fallback;
  }
}

/** The world matrix above `node`, from the local matrices as they are now. */
glm::mat4 worldAbove(const Node& node) {
  std::vector<const Node*> chain;
  for (const Node* p = node.parent(); p; p = p->parent()) chain.push_back(p);
  glm::mat4 m(1.0f);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Node& p = **it;
    m = math::multiply(m, p.matrix ? *p.matrix : math::fromRotationTranslationScale(p.rotation, p.position, p.scale));
  }
  return m;
}

}  // namespace

ClipPose sampleClip(const Clip& clip, double time) {
  const double t = clip.start + time;
  ClipPose pose;
  pose.clip = &clip;
  pose.time = time;
  pose.trs.resize(clip.transforms.size() * 9);
  for (size_t i = 0; i < clip.transforms.size(); ++i) {
    const TransformTrack& track = clip.transforms[i];
    static const TransformRig kNone;
    const TransformRig& r = track.node->rig ? *track.node->rig : kNone;
    triple(track.translation, t, r.translation, 0, pose.trs, i * 9);
    triple(track.rotation, t, r.rotation, 0, pose.trs, i * 9 + 3);
    triple(track.scale, t, r.scale, 1, pose.trs, i * 9 + 6);
  }
  for (const auto& w : clip.weights) pose.weights.push_back(w.curve.evaluate(t));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& l : clip.lights) {
    pose.lights.push_back(l.intensity ? l.intensity->evaluate(t) : nan);
    for (int c = 0; c < 3; ++c) pose.lights.push_back(l.color && (*l.color)[c] ? (*l.color)[c]->evaluate(t) : nan);
  }
  for (const auto& c : clip.cameras) pose.fovs.push_back(c.fov.evaluate(t));
  return pose;
}

void poseScene(Node& root, const ClipPose* pose) {
  std::map<const Node*, size_t> tracks;
  if (pose)
    for (size_t i = 0; i < pose->clip->transforms.size(); ++i) tracks.emplace(pose->clip->transforms[i].node, i);
  const std::function<void(Node&, const RigState&)> walk = [&](Node& node, const RigState& parent) {
    RigState state;
    const auto it = tracks.find(&node);
    if (node.rig || it != tracks.end()) {
      TransformRig rig = node.rig.value_or(TransformRig{});
      if (it != tracks.end()) {
        const double* v = &pose->trs[it->second * 9];
        rig.translation = glm::dvec3(v[0], v[1], v[2]);
        rig.rotation = glm::dvec3(v[3], v[4], v[5]);
        rig.scale = glm::dvec3(v[6], v[7], v[8]);
      }
      const ComposedRig r = composeRig(rig, parent);
      node.matrix = r.local;
      state = r.state;
    } else {
      state = plainState(node.matrix ? *node.matrix : math::fromRotationTranslationScale(node.rotation, node.position, node.scale), parent);
    }
    for (const auto& c : node.children()) walk(*c, state);
  };
  RigState top;
  top.world = worldAbove(root);
  top.unscaled = top.world;
  walk(root, top);
}

void applyPoseValues(const ClipPose& pose) {
  const Clip& clip = *pose.clip;
  for (size_t i = 0; i < clip.weights.size(); ++i) {
    const WeightTrack& w = clip.weights[i];
    Mesh& mesh = *w.mesh;
    if (w.target >= mesh.morphTargets.size()) continue;
    if (mesh.morphWeights.size() != mesh.morphTargets.size()) {
      mesh.morphWeights.clear();
      for (const auto& t : mesh.morphTargets) mesh.morphWeights.push_back(static_cast<float>(t.weight));
    }
    mesh.morphWeights[w.target] = static_cast<float>(pose.weights[i] / 100);
  }
  for (size_t i = 0; i < clip.lights.size(); ++i) {
    if (!clip.lights[i].node->light) continue;
    Light& light = *clip.lights[i].node->light;
    const double* v = &pose.lights[i * 4];
    if (!std::isnan(v[0])) light.intensity = v[0] / 100;
    for (int c = 0; c < 3; ++c)
      if (!std::isnan(v[1 + c])) light.color[c] = srgbToLinear(v[1 + c]);
  }
  for (size_t i = 0; i < clip.cameras.size(); ++i) {
    const double fov = pose.fovs[i];
    auto& camera = clip.cameras[i].node->camera;
    if (camera && fov > 0 && fov < 180) camera->fov = static_cast<float>(fov);
  }
}

}  // namespace valo

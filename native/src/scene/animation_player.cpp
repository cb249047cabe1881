#include "scene/animation_player.h"

#include <algorithm>
#include <cmath>

#include "scene/deform.h"

namespace valo {

AnimationPlayer::AnimationPlayer(Node& root, std::vector<std::shared_ptr<const Clip>> clips) : root_(root), clips_(std::move(clips)) {
  // The first clip that moves anything (Mixamo files lead with an empty "Take 001").
  for (const auto& c : clips_)
    if (c->channels() > 0) {
      clip_ = c.get();
      break;
    }
  if (!clip_ && !clips_.empty()) clip_ = clips_.front().get();
  for (const auto& c : clips_)
    for (const auto& w : c->weights) restWeights_.emplace(w.mesh, w.mesh->morphWeights);
}

const Clip* AnimationPlayer::find(const std::string& name) const {
  for (const auto& c : clips_)
    if (c->name == name) return c.get();
  for (const auto& c : clips_)
    if (c->name.find(name) != std::string::npos) return c.get();
  return nullptr;
}

void AnimationPlayer::play(const Clip* clip) {
  if (clip && clip != clip_) {
    clip_ = clip;
    cursor_ = 0;
  }
  if (loop == LoopMode::Once && clip_ && cursor_ >= clip_->duration) cursor_ = 0;
  playing = clip_ != nullptr;
}

void AnimationPlayer::stop() {
  playing = false;
  cursor_ = 0;
  restore();
  poseScene(root_, nullptr);
  root_.updateWorldMatrix();
  deformAll(root_);
}

double AnimationPlayer::time() const { return fold(cursor_); }

void AnimationPlayer::setTime(double t) { cursor_ = std::isfinite(t) ? t : 0; }

void AnimationPlayer::update(double dt) {
  if (playing && clip_ && std::isfinite(dt)) {
    cursor_ += dt * speed;
    if (loop == LoopMode::Once && (cursor_ >= clip_->duration || cursor_ <= 0)) {
      cursor_ = std::min(std::max(cursor_, 0.0), clip_->duration);
      playing = false;
    }
  }
  apply();
}

void AnimationPlayer::apply() {
  restore();
  if (clip_) {
    const ClipPose pose = sampleClip(*clip_, time());
    poseScene(root_, &pose);
    applyPoseValues(pose);
  } else {
    poseScene(root_, nullptr);
  }
  root_.updateWorldMatrix();
  deformAll(root_);
}

double AnimationPlayer::fold(double cursor) const {
  const double d = clip_ ? clip_->duration : 0;
  if (!(d > 0)) return 0;
  if (loop == LoopMode::Once) return std::min(std::max(cursor, 0.0), d);
  if (loop == LoopMode::PingPong) {
    const double p = std::fmod(std::fmod(cursor, 2 * d) + 2 * d, 2 * d);
    return p <= d ? p : 2 * d - p;
  }
  const double r = std::fmod(std::fmod(cursor, d) + d, d);
  // The end of a repeating clip is its start, except exactly at the end of a first run.
  return r == 0 && cursor > 0 ? (cursor == d ? d : 0) : r;
}

void AnimationPlayer::restore() {
  for (auto& [mesh, weights] : restWeights_) mesh->morphWeights = weights;
}

}  // namespace valo

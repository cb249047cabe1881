// Mirrors src/scene/animation-player.ts: playback of a scene's clips. The caller calls
// update(dt) once a frame; the pose is a pure function of the clip and its time, so a clip
// at time t gives the same frame whatever path led there. The twin deforms skinned and
// blend-shaped meshes on the CPU after each pose (scene/deform.h), the TS core's reference
// path. Cross-fades are the TS core's only.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/clip.h"

namespace valo {

enum class LoopMode { Repeat, Once, PingPong };

class AnimationPlayer {
 public:
  AnimationPlayer(Node& root, std::vector<std::shared_ptr<const Clip>> clips);

  const std::vector<std::shared_ptr<const Clip>>& clips() const { return clips_; }
  const Clip* clip() const { return clip_; }
  /** A clip by its exact name, else the first whose name contains `name`; null where none. */
  const Clip* find(const std::string& name) const;
  /** Makes `clip` current (from its start when it changes) and plays it. */
  void play(const Clip* clip = nullptr);
  void pause() { playing = false; }
  /** Stops and puts the scene back in the pose the file stores. */
  void stop();
  /** Seconds from the clip's start, folded into [0, duration] by the loop mode. */
  double time() const;
  void setTime(double t);
  /** Advances by `dt` seconds (when playing) and poses the scene. */
  void update(double dt);
  /** Poses the scene for the current clip and time: node matrices, weights, lights, deformed meshes. */
  void apply();

  bool playing = false;
  /** Clip seconds per second of update(dt); negative plays backwards. */
  double speed = 1;
  LoopMode loop = LoopMode::Repeat;

 private:
  double fold(double cursor) const;
  void restore();

  Node& root_;
  std::vector<std::shared_ptr<const Clip>> clips_;
  const Clip* clip_ = nullptr;
  double cursor_ = 0;
  /** Each animated mesh's stored weights. */
  std::map<Mesh*, std::vector<float>> restWeights_;
};

}  // namespace valo

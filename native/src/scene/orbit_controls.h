// Mirrors src/scene/orbit-controls.ts: orbit, pan and zoom around the camera's target.
// Input accumulates; update() applies it, easing out with damping. The window code feeds
// it pointer, wheel and key events in window pixels (valo-native's SDL2 loop does).
#pragma once
#include <algorithm>
#include <optional>

#include <glm/glm.hpp>

#include "scene/camera.h"

namespace valo {

enum class PointerButton { Left, Middle, Right };

class OrbitControls {
 public:
  explicit OrbitControls(Camera& camera) : camera_(camera) {}

  /** Fraction of the remaining motion carried into the next update: 0 stops at once. */
  double damping = 0.8;
  /** Radians per pixel of drag. */
  double rotateSpeed = 0.005;
  /** Log-scale per wheel pixel. */
  double zoomSpeed = 0.001;
  double minDistance = 1e-3;
  double maxDistance = 1e30;
  bool zoomToCursor = true;
  bool enabled = true;

  /** Queue a rotation: azimuth about the up axis and elevation, in radians. */
  void rotate(double theta, double phi);
  /** Queue a pan by pixels of a view `viewHeight` high: what is under the cursor follows it. */
  void panPixels(double dx, double dy, double viewHeight);
  /** Queue a zoom: positive `amount` moves closer (log scale), towards `anchor` if given. */
  void zoom(double amount, std::optional<glm::vec3> anchor = std::nullopt);
  /** Applies queued motion; returns true if the camera moved. */
  bool update();

  // Events, in pixels of a `width` × `height` view with y down. Left drag rotates, right or
  // shift drag pans, middle drag zooms; the wheel zooms to the cursor; arrows rotate,
  // shift+arrows pan, +/- zoom.
  void pointerDown(PointerButton button, bool shift, double x, double y);
  void pointerMove(double x, double y, double viewHeight);
  void pointerUp();
  void wheel(double deltaPixels, double x, double y, double width, double height);
  /** `key` is "ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "+" or "-"; returns whether it was used. */
  bool key(const char* key, bool shift, double viewHeight);

 private:
  Camera& camera_;
  double pendingTheta_ = 0, pendingPhi_ = 0, pendingZoom_ = 0;
  glm::dvec3 pendingPan_{0.0};
  std::optional<glm::vec3> zoomAnchor_;
  enum class Drag { None, Rotate, Pan, Zoom } drag_ = Drag::None;
  double lastX_ = 0, lastY_ = 0;
};

/** Mirrors src/scene/fly-controls.ts: WASD or arrows move, Q/E down and up, Shift is faster, drag looks. */
class FlyControls {
 public:
  explicit FlyControls(Camera& camera) : speed(std::max(camera.distance(), 1.0)), camera_(camera) {}
  /** World units per second. */
  double speed;
  /** Radians per pixel of drag. */
  double lookSpeed = 0.004;
  bool enabled = false;

  /** `code` as KeyboardEvent.code names it: "KeyW", "ArrowUp", "PageDown", ... */
  void keyDown(const char* code, bool shift);
  void keyUp(const char* code, bool shift);
  void look(double dx, double dy);
  /** Moves by held keys over `dt` seconds and applies looking; returns true if the camera moved. */
  bool update(double dt);

 private:
  Camera& camera_;
  int held_[6] = {0, 0, 0, 0, 0, 0};  // forward, back, left, right, up, down
  bool boost_ = false;
  double pendingYaw_ = 0, pendingPitch_ = 0;
};

}  // namespace valo

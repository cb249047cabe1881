#include "scene/orbit_controls.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "scene/math.h"

namespace valo {

namespace {
constexpr double kEps = 1e-4;

glm::dvec3 d3(const glm::vec3& v) { return {v.x, v.y, v.z}; }
glm::vec3 f3(const glm::dvec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

/** The plane through the target facing the camera, hit by the ray; the target when parallel. */
glm::vec3 pointOnTargetPlane(const Camera& c, const glm::dvec3& origin, const glm::dvec3& direction) {
  const glm::dvec3 n = d3(c.forward());
  const double denom = glm::dot(direction, n);
  if (std::abs(denom) < 1e-9) return c.target;
  const double t = glm::dot(d3(c.target) - origin, n) / denom;
  return f3(origin + direction * t);
}
}  // namespace

void OrbitControls::rotate(double theta, double phi) {
  pendingTheta_ += theta;
  pendingPhi_ += phi;
}

void OrbitControls::panPixels(double dx, double dy, double viewHeight) {
  const Camera& c = camera_;
  const double height = viewHeight > 0 ? viewHeight : 1;
  const double worldPerPixel = c.projection == Projection::Perspective ? 2 * c.distance() * std::tan(c.fov * M_PI / 360) / height : c.orthoHeight / height;
  const glm::dvec3 forward = d3(c.forward());
  const glm::dvec3 right = glm::normalize(glm::cross(forward, d3(c.up)));
  const glm::dvec3 up = glm::cross(right, forward);
  pendingPan_ += right * (-dx * worldPerPixel) + up * (dy * worldPerPixel);
}

void OrbitControls::zoom(double amount, std::optional<glm::vec3> anchor) {
  pendingZoom_ += amount;
  if (anchor) zoomAnchor_ = anchor;
}

bool OrbitControls::update() {
  const double k = 1 - std::min(std::max(damping, 0.0), 0.99);
  Camera& c = camera_;
  const double theta = pendingTheta_ * k, phi = pendingPhi_ * k, zoomStep = pendingZoom_ * k;
  const glm::dvec3 pan = pendingPan_ * k;
  const bool moved = std::abs(theta) > 1e-7 || std::abs(phi) > 1e-7 || glm::length(pan) > 1e-9 || std::abs(zoomStep) > 1e-7;
  pendingTheta_ -= theta;
  pendingPhi_ -= phi;
  pendingPan_ -= pan;
  pendingZoom_ -= zoomStep;
  if (!moved) {
    pendingTheta_ = pendingPhi_ = pendingZoom_ = 0;
    pendingPan_ = glm::dvec3(0.0);
    zoomAnchor_.reset();
    return false;
  }
  glm::dvec3 offset = d3(c.position) - d3(c.target);
  double radius = glm::length(offset);
  double az = std::atan2(offset.x, offset.z);
  double el = std::acos(std::min(1.0, std::max(-1.0, offset.y / (radius > 0 ? radius : 1))));
  az -= theta;
  el = std::min(M_PI - kEps, std::max(kEps, el - phi));
  offset = {radius * std::sin(el) * std::sin(az), radius * std::cos(el), radius * std::sin(el) * std::cos(az)};
  c.position = f3(d3(c.target) + offset);
  c.target = f3(d3(c.target) + pan);
  c.position = f3(d3(c.position) + pan);
  if (zoomStep != 0 && radius > 0) {
    const double clamped = std::min(maxDistance, std::max(minDistance, radius * std::exp(-zoomStep))) / radius;
    const glm::dvec3 anchor = d3(zoomToCursor && zoomAnchor_ ? *zoomAnchor_ : c.target);
    c.position = f3(anchor + (d3(c.position) - anchor) * clamped);
    c.target = f3(anchor + (d3(c.target) - anchor) * clamped);
    if (c.projection == Projection::Orthographic) c.orthoHeight *= clamped;
  }
  c.update();
  return true;
}

void OrbitControls::pointerDown(PointerButton button, bool shift, double x, double y) {
  if (!enabled) return;
  lastX_ = x;
  lastY_ = y;
  drag_ = button == PointerButton::Right || shift ? Drag::Pan : button == PointerButton::Middle ? Drag::Zoom : Drag::Rotate;
}

void OrbitControls::pointerMove(double x, double y, double viewHeight) {
  if (!enabled || drag_ == Drag::None) return;
  const double dx = x - lastX_, dy = y - lastY_;
  lastX_ = x;
  lastY_ = y;
  if (drag_ == Drag::Rotate) rotate(dx * rotateSpeed, dy * rotateSpeed);
  else if (drag_ == Drag::Pan) panPixels(dx, dy, viewHeight);
  else zoom(-dy * zoomSpeed * 5);
}

void OrbitControls::pointerUp() { drag_ = Drag::None; }

void OrbitControls::wheel(double delta, double x, double y, double width, double height) {
  if (!enabled) return;
  // The ray through the cursor, from the inverse view-projection.
  const glm::dmat4 inv = glm::inverse(glm::dmat4(camera_.viewProjection));
  const double nx = x / width * 2 - 1, ny = 1 - y / height * 2;
  const glm::dvec4 a = inv * glm::dvec4(nx, ny, -1, 1), b = inv * glm::dvec4(nx, ny, 1, 1);
  const glm::dvec3 origin = glm::dvec3(a) / a.w;
  const glm::dvec3 direction = glm::normalize(glm::dvec3(b) / b.w - origin);
  zoom(-delta * zoomSpeed, pointOnTargetPlane(camera_, origin, direction));
}

bool OrbitControls::key(const char* k, bool shift, double viewHeight) {
  if (!enabled) return false;
  const double step = 5 * M_PI / 180, px = 20;
  const std::string key = k;
  if (key == "ArrowLeft") shift ? panPixels(-px, 0, viewHeight) : rotate(-step, 0);
  else if (key == "ArrowRight") shift ? panPixels(px, 0, viewHeight) : rotate(step, 0);
  else if (key == "ArrowUp") shift ? panPixels(0, -px, viewHeight) : rotate(0, -step);
  else if (key == "ArrowDown") shift ? panPixels(0, px, viewHeight) : rotate(0, step);
  else if (key == "+" || key == "=") zoom(0.2);
  else if (key == "-" || key == "_") zoom(-0.2);
  else return false;
  return true;
}

namespace {
int moveIndex(const std::string& code) {
  if (code == "KeyW" || code == "ArrowUp") return 0;
  if (code == "KeyS" || code == "ArrowDown") return 1;
  if (code == "KeyA" || code == "ArrowLeft") return 2;
  if (code == "KeyD" || code == "ArrowRight") return 3;
  if (code == "KeyE" || code == "PageUp") return 4;
  if (code == "KeyQ" || code == "PageDown") return 5;
  return -1;
}
}  // namespace

void FlyControls::keyDown(const char* code, bool shift) {
  if (!enabled) return;
  boost_ = shift;
  const int i = moveIndex(code);
  if (i >= 0) held_[i] = 1;
}

void FlyControls::keyUp(const char* code, bool shift) {
  boost_ = shift;
  const int i = moveIndex(code);
  if (i >= 0) held_[i] = 0;
}

void FlyControls::look(double dx, double dy) {
  if (!enabled) return;
  pendingYaw_ += dx * lookSpeed;
  pendingPitch_ += dy * lookSpeed;
}

bool FlyControls::update(double dt) {
  Camera& c = camera_;
  const double dist = std::max(c.distance(), 1e-3);
  glm::dvec3 forward = d3(c.forward());
  bool moved = false;
  if (pendingYaw_ != 0 || pendingPitch_ != 0) {
    const double az = std::atan2(forward.x, forward.z) - pendingYaw_;
    double el = std::asin(std::max(-1.0, std::min(1.0, forward.y))) - pendingPitch_;
    el = std::max(-M_PI / 2 + 1e-3, std::min(M_PI / 2 - 1e-3, el));
    forward = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    pendingYaw_ = pendingPitch_ = 0;
    moved = true;
  }
  const double f = held_[0] - held_[1], r = held_[3] - held_[2], u = held_[4] - held_[5];
  const glm::dvec3 right = glm::normalize(glm::cross(forward, d3(c.up)));
  const double step = speed * dt * (boost_ ? 4 : 1);
  if (step > 0 && (f != 0 || r != 0 || u != 0)) {
    c.position = f3(d3(c.position) + forward * (f * step) + right * (r * step) + d3(c.up) * (u * step));
    moved = true;
  }
  if (moved) {
    c.target = f3(d3(c.position) + forward * dist);
    c.update();
  }
  return moved;
}

}  // namespace valo

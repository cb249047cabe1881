#include "app/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "scene/math.h"
#include "scene/staging.h"

namespace valo {

std::optional<FixedView> parseCamera(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    const double x = std::strtod(part.c_str(), &end);
    if (part.empty() || *end || !std::isfinite(x)) return std::nullopt;
    v.push_back(x);
  }
  if (v.size() != 7) return std::nullopt;
  return FixedView{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]};
}

Viewer::Viewer() {
  auto ambient = std::make_unique<Node>("viewer ambient");
  ambient->light = Light{LightKind::Ambient, glm::dvec3(1.0), 0.15};
  ambient_ = &world.add(std::move(ambient));
  auto key = std::make_unique<Node>("viewer key light");
  key->light = Light{LightKind::Directional, glm::dvec3(1.0), 0.9};
  // The key light casts the shadows a renderer with `shadows` draws.
  key->light->castShadow = true;
  key_ = &world.add(std::move(key));
  setKeyLight(40, 45);
  camera.fov = 45;
  camera.update();
}

void Viewer::setContent(std::unique_ptr<Scene> content, int width, int height, Renderer* renderer) {
  if (content_) {
    fileLights_.clear();  // they point into the old content
    const std::unique_ptr<Node> old = world.remove(*content_);
    if (renderer && old) renderer->release(*old);
  }
  content_ = &world.add(std::move(content));
  fileLights_.clear();
  content_->traverse([&](Node& n) {
    if (n.light) fileLights_.emplace_back(&n, *n.light);
    return true;
  });
  setFileLights(fileLightsOn_);
  // The ground for the key light's shadows, drawn while the renderer draws shadows.
  if (catcher_) {
    const std::unique_ptr<Node> old = world.remove(*catcher_);
    if (renderer && old) renderer->release(*old);
  }
  world.updateWorldMatrix();
  catcher_ = &world.add(createShadowCatcher(content_->worldBounds()));
  home(width, height);
}

void Viewer::home(int width, int height) {
  camera.aspect = static_cast<double>(width) / std::max(height, 1);
  Bounds b;
  if (content_) {
    world.updateWorldMatrix();
    b = content_->worldBounds();
  }
  if (fixed) {
    camera.fov = fixed->fov;
    camera.lookAt(glm::vec3(fixed->position), glm::vec3(fixed->target), {0, 1, 0});
    const double r = !b.empty() ? boundsRadius(b) : 10;
    const double d = glm::distance(fixed->position, fixed->target);
    camera.near = std::max((d + r) * 1e-4, std::max(d - r * 2, r * 0.01));
    camera.far = d + r * 4;
    camera.update();
    return;
  }
  camera.fov = 45;
  camera.up = {0, 1, 0};
  if (!b.empty()) camera.fitToBounds(b, glm::dvec3(0.6, 0.45, 1.0), 1.05);
}

void Viewer::setAmbient(double level) { ambient_->light->intensity = level; }

void Viewer::setKeyLight(double azimuth, double elevation) { key_->setEuler(-elevation, azimuth, 0); }

void Viewer::setFileLights(bool on) {
  fileLightsOn_ = on;
  // Lights are values here: one switched off is kept as it was then, a clip may have moved it.
  for (auto& [node, light] : fileLights_) {
    if (on && !node->light) node->light = light;
    else if (!on && node->light) {
      light = *node->light;
      node->light.reset();
    }
  }
}

}  // namespace valo

// valo-native-info FILE… : what the twin makes of each file, one JSON line per file, as the
// corpus runner (`npm run corpus -- --native`) compares it with the TS bridge's scene:
// triangles, world bounds, materials, lights and cameras, in valo's Y-up world, and which
// meshes cast or receive no shadows. No GL context
// is needed; a file that fails gives its error code and message, and the next file goes on.
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "app/options.h"
#include "errors.h"

namespace {

using nlohmann::json;

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

const char* kindName(valo::LightKind k) {
  switch (k) {
    case valo::LightKind::Ambient: return "ambient";
    case valo::LightKind::Directional: return "directional";
    case valo::LightKind::Point: return "point";
    case valo::LightKind::Spot: return "spot";
  }
  return "point";
}

json describe(valo::Scene& scene) {
  std::int64_t triangles = 0, meshes = 0;
  std::set<const valo::Material*> seen;
  json materials = json::array(), lights = json::array(), cameras = json::array(), castNone = json::array(), receiveNone = json::array();
  scene.updateWorldMatrix();
  scene.traverse([&](valo::Node& n) {
    if (n.mesh) {
      ++meshes;
      if (!n.castShadow) castNone.push_back(n.name);
      if (!n.receiveShadow) receiveNone.push_back(n.name);
      for (const auto& s : n.mesh->submeshes) triangles += s.count / 3;
      for (const auto& m : n.mesh->materials) {
        if (!m || !seen.insert(m.get()).second) continue;
        json maps = json::array();
        static const char* names[] = {"diffuse", "normal", "specular", "emissive", "opacity", "bump"};
        for (const auto& [slot, t] : m->maps) maps.push_back(names[static_cast<int>(slot)]);
        materials.push_back({{"name", m->name}, {"diffuse", vec(m->diffuse)}, {"specular", vec(m->specular)}, {"emissive", vec(m->emissive)}, {"shininess", m->shininess}, {"opacity", m->opacity}, {"shadowCatcher", m->shadowCatcher}, {"maps", maps}});
      }
    }
    if (n.light) {
      const auto& l = *n.light;
      lights.push_back({{"name", n.name}, {"kind", kindName(l.kind)}, {"color", vec(glm::vec3(l.color))}, {"intensity", l.intensity}, {"direction", vec(glm::normalize(glm::mat3(n.worldMatrix) * l.direction))}, {"attenuation", vec(l.attenuation)}, {"position", vec(glm::vec3(n.worldMatrix[3]))}, {"cone", json::array({l.innerAngle, l.outerAngle})}, {"castShadow", l.castShadow}});
    }
    if (n.camera) {
      const auto& c = *n.camera;
      cameras.push_back({{"name", n.name}, {"fov", c.fov}, {"near", c.near}, {"far", c.far}, {"position", vec(glm::vec3(n.worldMatrix[3]))}});
    }
    return true;
  });
  const valo::Bounds b = scene.worldBounds();
  json out = {{"ok", true}, {"triangles", triangles}, {"meshes", meshes}, {"materials", materials}, {"lights", lights}, {"cameras", cameras}, {"castNone", castNone}, {"receiveNone", receiveNone}};
  out["bounds"] = b.empty() ? json(nullptr) : json{{"min", vec(b.min)}, {"max", vec(b.max)}};
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: valo-native-info FILE…   (one JSON line per file)\n";
    return 2;
  }
  for (int i = 1; i < argc; ++i) {
    json line;
    try {
      auto scene = valo::loadSceneFile(argv[i]);
      line = describe(*scene);
    } catch (const valo::ValoError& e) {
      line = {{"ok", false}, {"code", e.code()}, {"error", e.what()}};
    } catch (const std::exception& e) {
      line = {{"ok", false}, {"code", "EXCEPTION"}, {"error", e.what()}};
    }
    line["file"] = argv[i];
    std::cout << line.dump() << "\n" << std::flush;
  }
  return 0;
}

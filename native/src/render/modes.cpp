#include "render/modes.h"

#include "errors.h"

namespace valo {

const char* modeName(LightingMode m) {
  switch (m) {
    case LightingMode::Phong: return "phong";
    case LightingMode::Gouraud: return "gouraud";
    case LightingMode::Blinn: return "blinn";
    case LightingMode::Unlit: return "unlit";
    case LightingMode::Normals: return "normals";
    case LightingMode::Uv: return "uv";
    case LightingMode::Three: return "three";
  }
  return "phong";
}

LightingMode lightingModeFromName(const std::string& name) {
  for (auto m : {LightingMode::Three, LightingMode::Phong, LightingMode::Gouraud, LightingMode::Blinn, LightingMode::Unlit, LightingMode::Normals, LightingMode::Uv})
    if (name == modeName(m)) return m;
  throw ValoError("MODE", "unknown render mode " + name + "; the modes are three, phong, gouraud, blinn, unlit, normals and uv (and wireframe, an overlay).");
}

}  // namespace valo

#include "render/programs.h"

#include <algorithm>
#include <cctype>
#include <tuple>

#include "errors.h"
#include "render/frame_uniforms.h"

namespace valo {

const std::map<std::string, GLuint> ATTRIBUTE_LOCATIONS = {
    {"aPosition", 0}, {"aNormal", 1}, {"aUv", 2}, {"aUv2", 3}, {"aColor", 4}, {"aBarycentric", 5},
};

const std::array<MapSlotInfo, 6> MAP_SLOTS = {{
    {MapSlot::Diffuse, "uDiffuseMap", 1},
    {MapSlot::Normal, "uNormalMap", 2},
    {MapSlot::Specular, "uSpecularMap", 4},
    {MapSlot::Emissive, "uEmissiveMap", 8},
    {MapSlot::Opacity, "uOpacityMap", 16},
    {MapSlot::Bump, "uBumpMap", 32},
}};

int mapBits(const Material& m) {
  int bits = 0;
  for (const auto& s : MAP_SLOTS)
    if (m.maps.count(s.slot)) bits |= s.bit;
  return bits;
}

namespace {

/** Renderer strings of rasterisers that run on the CPU, as SOFTWARE_RENDERERS in src/gl/context.ts. */
bool softwareRasterizer() {
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  std::string s = r ? r : "";
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* name : {"swiftshader", "llvmpipe", "softpipe", "software", "basic render"}) {
    if (s.find(name) != std::string::npos) return true;
  }
  return false;
}

/** The largest submesh, in triangles, whose program carries the lights flat (as in src/render/programs.ts). */
constexpr int FLAT_LIGHTS_MAX_TRIANGLES = 32768;

/**
 * As lightVaryings in src/render/programs.ts: Phong and Blinn, a few lights, a submesh of
 * not too many (so mostly not tiny) triangles, room among the varyings (each a row of four).
 */
bool lightVaryings(const ProgramVariant& v, int triangles, int maxRows) {
  const auto& l = v.lights;
  if ((v.mode != LightingMode::Phong && v.mode != LightingMode::Blinn && v.mode != LightingMode::Three) || l[0] > 2 || l[1] > 2 || l[2] > 1 || triangles > FLAT_LIGHTS_MAX_TRIANGLES) return false;
  const int rows = 2 + (v.maps != 0 ? 1 : 0) + (v.colors ? 1 : 0) + (v.wire ? 1 : 0) + 4 + l[0] * 2 + l[1] * 3 + l[2] * 5 + 2;
  return rows <= maxRows;
}

}  // namespace

bool perFragment(LightingMode m) { return m == LightingMode::Three || m == LightingMode::Phong || m == LightingMode::Blinn; }

bool ProgramVariants::Key::operator<(const Key& o) const {
  const auto t = [](const Key& k) {
    return std::tie(k.stages, k.mode, k.wire, k.lights, k.maps, k.colors, k.doubleSided, k.orthographic, k.flatLights, k.shadows, k.catcher, k.depth, k.anisotropic, k.srgbOutput, k.flatMaterial);
  };
  return t(*this) < t(o);
}

std::string ProgramVariants::Key::describe() const {
  const std::string flags = std::string(anisotropic ? "+aniso" : "") + (doubleSided ? "+2sided" : "") + (orthographic ? "+ortho" : "") + (srgbOutput ? "" : "+linear") + (flatMaterial ? "+flat" : "") +
                            (flatLights ? "+flatlights" : "");
  const std::string counts = std::to_string(lights[0]) + "," + std::to_string(lights[1]) + "," + std::to_string(lights[2]);
  if (stages >= 0) return "stages" + std::to_string(stages) + ":" + modeName(mode) + "/" + counts + "/maps" + std::to_string(maps) + flags;
  if (depth) return "depth/single";
  return std::string(modeName(mode)) + (wire ? "+wire" : "") + (shadows ? "+shadow" + std::to_string(shadows) : "") + (catcher ? "+catcher" : "") + "/" + counts + "/maps" + std::to_string(maps) + flags + (colors ? "" : "+nocol");
}

ProgramVariants::ProgramVariants(std::string shaderDir, StateCache& state) : state_(state) {
  includes_ = loadIncludes(shaderDir);
  files_ = {{"mesh.vert", readTextFile(shaderDir + "/mesh.vert")}, {"mesh.frag", readTextFile(shaderDir + "/mesh.frag")}};
  depthFiles_ = {files_[0], {"depth.frag", readTextFile(shaderDir + "/depth.frag")}};
  glGetIntegerv(GL_MAX_VARYING_VECTORS, &maxVaryingVectors_);
  flatVaryings_ = softwareRasterizer();
}

ProgramVariant ProgramVariants::variant(LightingMode mode, bool wire, const LightCounts& lights, int maps) const {
  ProgramVariant v{mode, wire, lights, maps};
  v.flatLights = lightsFlat(v, 0);
  return v;
}

bool ProgramVariants::lightsFlat(const ProgramVariant& v, int triangles) const {
  return stages_.empty() && flatVaryings_ && lightVaryings(v, triangles, maxVaryingVectors_);
}

ProgramVariants::Key ProgramVariants::key(const ProgramVariant& v, const ProgramSettings& s) const {
  const bool staged = !stages_.empty() && !v.depth;
  // User stages may read aColor whatever the mesh has.
  return {staged ? stageSet_ : -1, v.mode,           v.wire && !staged, v.lights,         v.maps,       v.colors || staged, v.doubleSided, v.orthographic, v.flatLights && !staged,
          v.shadows,                v.catcher,        v.depth,           s.anisotropy > 1, s.srgbOutput, flatVaryings_};
}

void ProgramVariants::setStages(std::vector<ShaderFile> files, LightingMode mode, const ProgramSettings& s) {
  auto previous = std::move(stages_);
  const int previousSet = stageSet_;
  stages_ = std::move(files);
  ++stageSet_;
  // Link now, with no lights or maps, so errors reach the caller rather than a frame; until
  // the new files link, the old ones stay in use (as in the TS core).
  if (!stages_.empty()) {
    try {
      get({mode, false, {0, 0, 0}, 0}, s);
    } catch (...) {
      stages_ = std::move(previous);
      stageSet_ = previousSet;
      throw;
    }
  }
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->first.stages >= 0 && it->first.stages != stageSet_) it = entries_.erase(it);
    else ++it;
  }
}

ProgramVariants::Entry& ProgramVariants::get(const ProgramVariant& v, const ProgramSettings& s) {
  const Key k = key(v, s);
  auto it = entries_.find(k);
  if (it != entries_.end()) return it->second;
  const bool staged = k.stages >= 0;
  const auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
  ProgramOptions o;
  o.defines = {{"MODE", std::to_string(static_cast<int>(k.mode))}, {"WIREFRAME", flag(k.wire)}, {"NUM_DIRECTIONAL", std::to_string(k.lights[0])},
               {"NUM_POINT", std::to_string(k.lights[1])}, {"NUM_SPOT", std::to_string(k.lights[2])}, {"MAPS", std::to_string(k.maps)}, {"HARDWARE_LOD", flag(k.anisotropic)}, {"INSTANCED", "0"},
               {"VERTEX_COLORS", flag(k.colors)}, {"DOUBLE_SIDED", flag(k.doubleSided)}, {"ORTHOGRAPHIC", flag(k.orthographic)}, {"SRGB_OUTPUT", flag(k.srgbOutput)},
               // The normal and UV views use no material; other stages need not write the varyings.
               {"MATERIAL_VARYINGS", flag(!staged && k.flatMaterial && k.mode != LightingMode::Normals && k.mode != LightingMode::Uv)},
               {"LIGHT_VARYINGS", flag(!staged && k.flatLights)}, {"SHADOWS", std::to_string(k.shadows)}, {"SHADOW_CATCHER", flag(k.catcher)}};
  o.includes = includes_;
  o.label = (staged ? "stages (" : "mesh (") + k.describe() + ")";
  o.attributeLocations = ATTRIBUTE_LOCATIONS;
  o.blockBindings = {{"Frame", FRAME_BINDING}};
  auto p = std::make_unique<Program>(k.depth ? depthFiles_ : staged ? stages_ : files_, o);
  const GLint size = p->uniformBlockSize("Frame");
  if (size >= 0 && size != FRAME_BYTES) {
    throw ValoError("FRAME_LAYOUT", "shaders/frame.glsl's Frame block is " + std::to_string(size) + " bytes but the renderer packs " + std::to_string(FRAME_BYTES) + "; keep them in step.");
  }
  state_.reset();  // linking and setting sampler units bound the program behind the cache
  return entries_[k] = {std::move(p), nextId_++};
}

ProgramVariants::Entry& ProgramVariants::forDraw(const Geometry& g, const Material& m, int triangles, const DrawSettings& d, const ProgramSettings& s) {
  // Meshes without vertex colours do not carry the (white) colour to the fragments.
  ProgramVariant v{d.mode, d.wireframe, d.lights, mapBits(m), g.hasAttribute("aColor"), m.doubleSided, d.orthographic};
  // Shadows darken the lights of the per-fragment modes, for the mode's own shaders.
  v.shadows = stages_.empty() && !d.depth && perFragment(d.mode) ? d.shadows : 0;
  v.catcher = !d.depth && m.shadowCatcher;
  v.depth = d.depth;
  if (v.depth) {
    v.mode = LightingMode::Unlit;
    v.wire = false;
    v.lights = {0, 0, 0};
    v.maps = 0;
    v.colors = false;
  }
  v.flatLights = lightsFlat(v, triangles);
  return get(v, s);
}

}  // namespace valo

// Mirrors src/render/programs.ts: which #defines a draw's program is compiled with, and the
// cache of linked programs under that structured key. The user's stage files replace the
// mode's mesh.vert + mesh.frag here.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/program.h"
#include "gl/state.h"
#include "render/modes.h"
#include "scene/material.h"
#include "scene/mesh.h"

namespace valo {

/** Directional, point and spot lights in a frame. */
using LightCounts = std::array<int, 3>;

/** The binding point of the Frame uniform block (shaders/frame.glsl). */
constexpr GLuint FRAME_BINDING = 0;

/** Fixed attribute locations, as ATTRIBUTE_LOCATIONS in src/scene/geometry.ts. */
extern const std::map<std::string, GLuint> ATTRIBUTE_LOCATIONS;

/** Material maps: the slot, the sampler that reads it, and its bit in the MAPS define. */
struct MapSlotInfo {
  MapSlot slot;
  const char* sampler;
  int bit;
};
extern const std::array<MapSlotInfo, 6> MAP_SLOTS;

/** Which maps a material has, as the MAPS bits the shader is compiled with. */
int mapBits(const Material& m);

/** What picks a mesh program, each field a #define. */
struct ProgramVariant {
  LightingMode mode;
  bool wire;
  LightCounts lights;
  int maps;
  bool colors = true;
  bool doubleSided = false;
  bool orthographic = false;
  /** LIGHT_VARYINGS: the frame's lights go to the fragments flat (see lightVaryings in programs.cpp). */
  bool flatLights = false;
  /** The shadow map the fragments read (SHADOWS): 0 none, 1 of directional light 0, 2 of spot light 0. */
  int shadows = 0;
  /** The material shows only the shadow on it (SHADOW_CATCHER). */
  bool catcher = false;
  /** The shadow pass's depth-only program: mesh.vert with depth.frag (render/shadows.h). */
  bool depth = false;
};

/** The modes that light each fragment, which shadows darken. */
bool perFragment(LightingMode m);

/** How the frame draws a submesh, beside its geometry and material (forDraw). */
struct DrawSettings {
  LightingMode mode;
  bool wireframe;
  LightCounts lights;
  bool orthographic;
  /** The frame's shadow map, for a mesh that receives shadows (0: none). */
  int shadows = 0;
  /** The shadow pass's depth program. */
  bool depth = false;
};

/** The renderer-wide settings a program is compiled under. */
struct ProgramSettings {
  float anisotropy = 1;
  bool srgbOutput = true;
};

class ProgramVariants {
 public:
  struct Entry {
    std::unique_ptr<Program> program;
    /** Draws sort by it, so those of one program go together. */
    int id;
  };

  ProgramVariants(std::string shaderDir, StateCache& state);

  const std::vector<ShaderFile>& stages() const { return stages_; }
  /** Links the stage files at once; a ShaderError leaves the previous ones in use. */
  void setStages(std::vector<ShaderFile> files, LightingMode mode, const ProgramSettings& s);
  /** The variant a small, single-sided mesh with colours gets. */
  ProgramVariant variant(LightingMode mode, bool wire, const LightCounts& lights, int maps) const;
  /** Whether a draw of `triangles` with this variant carries the lights flat. */
  bool lightsFlat(const ProgramVariant& v, int triangles) const;
  /** The program for a variant, linked on first use. */
  Entry& get(const ProgramVariant& v, const ProgramSettings& s);
  /** The program for a draw of `triangles` of a geometry with a material. */
  Entry& forDraw(const Geometry& g, const Material& m, int triangles, const DrawSettings& d, const ProgramSettings& s);

  const std::map<std::string, std::string>& includes() const { return includes_; }
  /** mesh.vert and mesh.frag. */
  const std::vector<ShaderFile>& meshFiles() const { return files_; }

 private:
  /** A variant with the settings it was made under: the cache's key, compared field by field. */
  struct Key {
    int stages;  // the stage set, or -1 for the mode's shaders
    LightingMode mode;
    bool wire;
    LightCounts lights;
    int maps;
    bool colors, doubleSided, orthographic, flatLights;
    int shadows;
    bool catcher, depth, anisotropic, srgbOutput, flatMaterial;
    bool operator<(const Key& o) const;
    /** A short name for the program's label and its errors. */
    std::string describe() const;
  };
  Key key(const ProgramVariant& v, const ProgramSettings& s) const;

  StateCache& state_;
  std::map<std::string, std::string> includes_;
  std::vector<ShaderFile> files_;
  /** mesh.vert and depth.frag: the shadow pass's program. */
  std::vector<ShaderFile> depthFiles_;
  std::vector<ShaderFile> stages_;
  /** Bumped by setStages: part of the stage programs' keys. */
  int stageSet_ = 0;
  int nextId_ = 1;
  GLint maxVaryingVectors_ = 15;
  /** Material and lights go flat to the fragments on software rasterisers (flatVaryings in the TS core). */
  bool flatVaryings_ = false;
  std::map<Key, Entry> entries_;
};

}  // namespace valo

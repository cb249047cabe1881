// The flags valo-native and valo-native-render share with `npx valo render`.
#pragma once
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/viewer.h"
#include "fbx/limits.h"
#include "scene/animation_player.h"

namespace valo {

struct RenderOptions {
  std::vector<std::string> files;
  std::string out;
  int width = 800;
  int height = 600;
  std::optional<FixedView> camera;
  std::string mode = "three";  // as valo render: three.js's MeshPhongMaterial look
  std::optional<std::array<float, 4>> background;
  bool grid = false;
  /** --no-antialias: frames without multisample antialiasing (on by default, as in valo render). */
  bool antialias = true;
  /** --shadows / --no-shadows: the key light's shadow map, and the ground that catches it (off by default in valo-native-render, as in valo render; on in valo-native, as on the viewer page). */
  std::optional<bool> shadows;
  /** --compress-textures: colour maps block-compressed (Renderer::compressTextures). */
  bool compressTextures = false;
  /** --shaders a.vert,a.tesc,…: stage files that replace the render mode's mesh.vert + mesh.frag. */
  std::vector<std::string> shaders;
  /** valo-native-render: also write the coverage pass here. */
  std::string triangleIds;
  /** --clip NAME: the clip to pose or play (exact name, else the first whose name contains it). */
  std::optional<std::string> clip;
  /** --time SECONDS from the clip's start: render (or start playing at) that pose. */
  std::optional<double> time;
  /** --limit name=value,…: budgets on what the files may ask for (fbx/limits.h). */
  Limits limits;
};

/** Thrown for bad flags: the programs print it with the usage and exit with status 2. */
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

RenderOptions parseRenderArgs(int argc, char** argv, bool needOutput);
/** Applies the mode name (`wireframe` is Phong with the overlay) to a renderer. */
void applyMode(Renderer& renderer, const std::string& mode);
/**
 * Reads stage files from disk, each named by its base name (the extension picks the stage;
 * `#include "x"` resolves from the shaders directory). Throws ValoError naming the file.
 */
std::vector<ShaderFile> loadStageFiles(const std::vector<std::string>& paths);
/** Sets the options' stage files, if any, on a renderer. */
void applyStages(Renderer& renderer, const RenderOptions& options);
/** Loads `.valo` directly, FBX through ufbx (fbx/convert.h), and what else Assimp reads through Assimp. */
std::unique_ptr<Scene> loadSceneFile(const std::string& path, const Limits& limits = {});
/** The files overlaid at their own origins, as in the viewer, with all their clips. */
std::unique_ptr<Scene> loadContent(const std::vector<std::string>& files, const Limits& limits = {});
/**
 * The clip the options name (else the first that moves anything), from `content`'s clips;
 * null where the content has none. Throws ValoError naming the clips where --clip matches none.
 */
const Clip* chooseClip(const AnimationPlayer& player, const RenderOptions& o);

}  // namespace valo

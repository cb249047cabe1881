// Mirrors src/render/draw-list.ts: the frame's draw list, the submeshes in view (collect),
// each with its program, ordered to change program, material and vertex array as rarely as
// possible (sort).
#pragma once
#include <vector>

#include "render/frame_uniforms.h"
#include "render/modes.h"
#include "render/programs.h"
#include "render/resources.h"
#include "render/shadows.h"
#include "scene/camera.h"
#include "scene/node.h"

namespace valo {

struct DrawItem {
  Node* node;
  const Mesh* mesh;
  const Submesh* submesh;
  const Material* material;
  GpuGeometry* gpu;
  Program* program;
  int programId;
  double depth;
};

struct DrawList {
  std::vector<DrawItem> items, transparent;
  std::vector<SceneLight> lights;
  /** Submeshes outside the view. */
  int culled = 0;
  /** The frame's shadow map, where a light casts onto something in view. */
  std::optional<ShadowPlan> shadow;
  /** What the shadow pass draws: every casting submesh, in view or not, with its depth program. */
  std::vector<DrawItem> casters;
};

struct CollectOptions {
  bool frustumCulling;
  LightingMode mode;
  bool wireframe;
  /** The wireframe overlay is drawn: wireframe on and no stage files. */
  bool overlay;
  GpuResources& resources;
  ProgramVariants& programs;
  ProgramSettings programSettings;
  TextureSettings textureSettings;
  /** Draw the shadows of a casting light, with a map of this many texels a side; 0 for none. */
  int shadowMapSize = 0;
};

/** The draws of a frame of `width` × `height`, each with its program; their buffers and textures are uploaded here, before the draws. */
DrawList collectDraws(Scene& scene, Camera& camera, int width, int height, const CollectOptions& o);
/** Opaque draws by program, material and vertex array; transparent ones back to front. */
void sortDraws(DrawList& list);

}  // namespace valo

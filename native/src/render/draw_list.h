// Mirrors src/render/draw-list.ts: the frame's draw list, the submeshes in view (collect),
// each with its program, ordered to change program, material and vertex array as rarely as
// possible (sort).
#pragma once
#include <vector>

#include "render/frame_uniforms.h"
#include "render/modes.h"
#include "render/programs.h"
#include "render/resources.h"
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
};

/** The draws of a frame of `width` × `height`, each with its program; their buffers and textures are uploaded here, before the draws. */
DrawList collectDraws(Scene& scene, Camera& camera, int width, int height, const CollectOptions& o);
/** Opaque draws by program, material and vertex array; transparent ones back to front. */
void sortDraws(DrawList& list);

}  // namespace valo

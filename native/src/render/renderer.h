// Mirrors src/render/renderer.ts: draws a Scene with a Camera into a Framebuffer (or the
// window's default framebuffer). An orchestrator, as in the TS core: the draw list
// (draw_list.h) picks and orders the draws, the program variants (programs.h) link what
// they need, the GPU resources (resources.h) hold their buffers and textures, and the
// draw paths (draw_paths.h) issue them, all through the state cache.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "gl/buffer.h"
#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/state.h"
#include "render/draw_list.h"
#include "render/frame_uniforms.h"
#include "render/modes.h"
#include "render/programs.h"
#include "render/resources.h"
#include "scene/camera.h"
#include "scene/node.h"

namespace valo {

struct RenderStats : GLStats {
  int objects = 0;
  int culled = 0;
};

/** Samples a pixel of an antialiased frame, as MSAA_SAMPLES in the TS core. */
constexpr int MSAA_SAMPLES = 4;

class Renderer {
 public:
  explicit Renderer(std::string shaderDir = VALO_SHADER_DIR);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  LightingMode mode = LightingMode::Phong;
  /** Barycentric wireframe drawn over the shaded surface. */
  bool wireframe = false;
  /** Clear colour, RGBA 0..1. */
  std::array<float, 4> background{0.08f, 0.09f, 0.11f, 1.0f};
  bool srgbOutput = true;
  bool frustumCulling = true;
  /** Anisotropic filtering for textures uploaded from now on; 1 (off) by default, as in the TS core. */
  float anisotropy = 1;
  /** sRGB colour maps uploaded from now on block-compressed, S3TC or ETC2 as the device has them (compressTextures in the TS core); lossy, off by default. */
  bool compressTextures = false;
  glm::vec3 wireframeColor{0.05f};
  /** Edge width in pixels. */
  float wireframeWidth = 1.2f;
  /** Multisample antialiasing (MSAA_SAMPLES a pixel): the frame drawn into a multisampled target and resolved into its own, as `antialias` in the TS core. */
  bool antialias = false;
  /**
   * Shadow maps for the first casting light (a directional light with castShadow, else a spot
   * light), on meshes that receive them, in the per-fragment modes and without stage files,
   * as `shadows` in the TS core (render/shadows.h).
   */
  bool shadows = false;
  /** Texels a side of the shadow map. */
  int shadowMapSize = SHADOW_MAP_SIZE;
  /** Counters of the last rendered frame. */
  RenderStats stats;
  StateCache state;

  /** Draws into `target`, or into the bound default framebuffer of `width` × `height` without one. */
  void render(Scene& scene, Camera& camera, Framebuffer* target, int width = 0, int height = 0);
  /**
   * Links every draw's program from these stage files (.vert, .tesc, .tese, .geom, .frag; the
   * extension picks the stage) instead of mesh.vert + mesh.frag, with the mesh program's
   * defines, includes, attribute locations and Frame binding, as setStages in the TS core.
   * Empty: the built-in pair again. It links at once: a ShaderError is thrown here, and the
   * previous stages stay in use; on success the previous set's programs are dropped. With stages
   * the wireframe overlay is off, tessellated programs draw GL_PATCHES of three vertices
   * (the submesh's triangles), and a sampler `uHeightMap` gets the height texture
   * (render/height_map.h). Needs the context current.
   */
  void setStages(std::vector<ShaderFile> files);
  /** The stage files set, or none for the built-in mesh.vert + mesh.frag. */
  const std::vector<ShaderFile>& stages() const { return programs_.stages(); }
  /** Links (or returns) the program for a mode, overlay, light counts and material maps (the stage files' program when set). */
  Program& program(LightingMode mode, bool wire, const LightCounts& lights, int maps);
#ifndef VALO_GLES
  /**
   * The coverage pass: every pixel gets the id of the draw and triangle that cover it (0
   * for none), from the same vertex shader and draw list as render(). The parity suite
   * finds triangle edges in it.
   */
  void renderTriangleIds(Scene& scene, Camera& camera, Framebuffer& target);
#endif
  /** Bytes of the buffers and textures this renderer holds now: what it allocated less what release() freed. */
  std::size_t gpuBytes() const;
  /**
   * Deletes the buffers, vertex arrays and textures this renderer made for an object, as
   * renderer.release() in the TS core: for a node (or scene) those of its subtree's meshes,
   * for a mesh its geometry's and its materials' textures. An object still in use is simply
   * uploaded again when it is next drawn. Needs the context current.
   */
  void release(const Node& node);
  void release(const Mesh& mesh);
  void release(const Geometry& geometry);
  void release(const TextureSource& texture);

 private:
  ProgramSettings programSettings() const { return {anisotropy, srgbOutput}; }
  TextureSettings textureSettings() const { return {anisotropy, compressTextures}; }
  /** Collects and sorts the frame's draw list, draws its shadow map, uploads the Frame block, and binds and clears the target. */
  DrawList startFrame(Scene& scene, Camera& camera, Framebuffer* target, int width, int height);
  /** The casters' depth into the shadow map, where the list has one. */
  void drawShadows(const DrawList& list);

  ProgramVariants programs_;
  GpuResources resources_;
  std::unique_ptr<Program> idProgram_;
  std::unique_ptr<Buffer> frameBuffer_;
  std::array<float, FRAME_FLOATS> frameData_{};
  std::array<float, FRAME_FLOATS> frameUploaded_{};
  bool frameValid_ = false;
  bool warnedLights_ = false;
  /** Where antialiased frames are drawn before their resolve. */
  std::unique_ptr<Framebuffer> msaa_;
  /** The shadow map, and the Frame block of the light's view it is drawn with. */
  std::unique_ptr<Framebuffer> shadowTarget_;
  std::unique_ptr<Buffer> shadowBlock_;
};

}  // namespace valo

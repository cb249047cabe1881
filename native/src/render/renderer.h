// Mirrors src/render/renderer.ts: draws a Scene with a Camera into a Framebuffer (or the
// window's default framebuffer). The draw list is sorted to change program, then
// material, then vertex array as rarely as possible; transparent submeshes follow, back
// to front. Everything goes through the state cache, which counts real GL calls.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/buffer.h"
#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/state.h"
#include "gl/texture.h"
#include "gl/vertex_array.h"
#include "render/frame_uniforms.h"
#include "scene/camera.h"
#include "scene/node.h"

namespace valo {

/** How surfaces are shaded, as src/render/modes.ts; the value is MODE in shaders/modes.glsl. */
enum class LightingMode { Phong = 0, Gouraud = 1, Blinn = 2, Unlit = 3, Normals = 4, Uv = 5 };

/** `phong`, `gouraud`, …, as the TS core names them; throws ValoError for other names. */
LightingMode lightingModeFromName(const std::string& name);

struct RenderStats : GLStats {
  int objects = 0;
  int culled = 0;
};

/** Directional, point and spot lights in a frame. */
using LightCounts = std::array<int, 3>;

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
  const std::vector<ShaderFile>& stages() const { return stages_; }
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
  struct GpuGeometry;
  struct DrawItem;
  /** What picks a mesh program, each field a #define (as ProgramVariant in src/render/renderer.ts). */
  struct ProgramVariant {
    LightingMode mode;
    bool wire;
    LightCounts lights;
    int maps;
    bool colors = true;
    bool doubleSided = false;
    bool orthographic = false;
    bool flatLights = false;  // LIGHT_VARYINGS; see lightVaryings in renderer.cpp
  };
  GpuGeometry& gpuGeometry(const std::shared_ptr<Geometry>& geometry);
  Texture& texture(const std::shared_ptr<TextureSource>& source);
  /** After GL objects are deleted: GL unbinds them and may hand their names out again, so the cache must forget what it knew. */
  void forgetBindings();
  void draw(const DrawItem& item);
  /** The overlay is drawn: wireframe is on and no stage files replace the mesh program. */
  bool overlay() const { return wireframe && stages_.empty(); }
  Texture& heightMap();
  /** The program for a key and its creation order (the draw list sorts by it), linked on first use. */
  std::pair<std::unique_ptr<Program>, int>& programEntry(const ProgramVariant& v);
  /** Whether a draw of `triangles` with this variant carries the lights flat (lightVaryings in renderer.cpp). */
  bool lightsFlat(const ProgramVariant& v, int triangles) const;
  /** Culls, sorts and binds the frame; returns the opaque and the transparent draws. */
  std::pair<std::vector<DrawItem>, std::vector<DrawItem>> prepare(Scene& scene, Camera& camera, Framebuffer* target, int width, int height);
  std::unique_ptr<Program> idProgram_;

  std::string shaderDir_;
  std::map<std::string, std::string> includes_;
  std::vector<ShaderFile> files_;
  std::vector<ShaderFile> stages_;
  /** Bumped by setStages: part of the stage programs' cache keys. */
  int stageSet_ = 0;
  int nextProgramId_ = 1;
  GLint maxVaryingVectors_ = 15;
  /** Material and lights go flat to the fragments on software rasterisers (flatVaryings in the TS core). */
  bool flatVaryings_ = false;
  std::unique_ptr<Texture> heightMap_;
  std::map<std::string, std::pair<std::unique_ptr<Program>, int>> programs_;
  // By the object's address; each entry also holds a weak_ptr to it, so an entry left by a
  // freed object is not taken for a new one that got its address.
  std::map<const Geometry*, std::unique_ptr<GpuGeometry>> geometries_;
  struct GpuTexture;
  std::map<const TextureSource*, std::unique_ptr<GpuTexture>> textures_;
  std::unique_ptr<Buffer> frameBuffer_;
  std::array<float, FRAME_FLOATS> frameData_{};
  std::array<float, FRAME_FLOATS> frameUploaded_{};
  bool frameValid_ = false;
  int nextGeometryId_ = 1;
  bool warnedLights_ = false;
};

}  // namespace valo

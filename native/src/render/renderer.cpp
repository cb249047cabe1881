#include "render/renderer.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>

#include "errors.h"
#include "render/height_map.h"
#include "scene/math.h"

namespace valo {

namespace {

constexpr GLuint FRAME_BINDING = 0;

// Fixed attribute locations, as ATTRIBUTE_LOCATIONS in src/scene/geometry.ts.
const std::map<std::string, GLuint> ATTRIBUTE_LOCATIONS = {
    {"aPosition", 0}, {"aNormal", 1}, {"aUv", 2}, {"aUv2", 3}, {"aColor", 4}, {"aBarycentric", 5},
};

struct MapSlotInfo {
  MapSlot slot;
  const char* sampler;
  int bit;
};
const MapSlotInfo MAP_SLOTS[] = {
    {MapSlot::Diffuse, "uDiffuseMap", 1}, {MapSlot::Normal, "uNormalMap", 2},   {MapSlot::Specular, "uSpecularMap", 4},
    {MapSlot::Emissive, "uEmissiveMap", 8}, {MapSlot::Opacity, "uOpacityMap", 16}, {MapSlot::Bump, "uBumpMap", 32},
};

int mapBits(const Material& m) {
  int bits = 0;
  for (const auto& s : MAP_SLOTS)
    if (m.maps.count(s.slot)) bits |= s.bit;
  return bits;
}

const char* modeName(LightingMode m) {
  switch (m) {
    case LightingMode::Phong: return "phong";
    case LightingMode::Gouraud: return "gouraud";
    case LightingMode::Blinn: return "blinn";
    case LightingMode::Unlit: return "unlit";
    case LightingMode::Normals: return "normals";
    case LightingMode::Uv: return "uv";
  }
  return "phong";
}

std::string programKey(LightingMode mode, bool wire, const LightCounts& l, int maps, bool aniso, bool colors, bool doubleSided, bool orthographic, bool srgb, bool flat, bool flatLights) {
  return std::string(modeName(mode)) + (wire ? "+wire" : "") + "/" + std::to_string(l[0]) + "," + std::to_string(l[1]) + "," + std::to_string(l[2]) + "/maps" + std::to_string(maps) + (aniso ? "+aniso" : "") +
         (doubleSided ? "+2sided" : "") + (orthographic ? "+ortho" : "") + (srgb ? "" : "+linear") + (flat ? "+flat" : "") + (flatLights ? "+flatlights" : "") + (colors ? "" : "+nocol");
}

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

/** The largest submesh, in triangles, whose program carries the lights flat (as in src/render/renderer.ts). */
constexpr int FLAT_LIGHTS_MAX_TRIANGLES = 32768;

/**
 * As lightVaryings in src/render/renderer.ts: Phong and Blinn, a few lights, a submesh of
 * not too many (so mostly not tiny) triangles, room among the varyings (each a row of four).
 */
bool lightVaryings(LightingMode mode, bool wire, const LightCounts& l, int maps, bool colors, int triangles, int maxRows) {
  if ((mode != LightingMode::Phong && mode != LightingMode::Blinn) || l[0] > 2 || l[1] > 2 || l[2] > 1 || triangles > FLAT_LIGHTS_MAX_TRIANGLES) return false;
  const int rows = 2 + (maps != 0 ? 1 : 0) + (colors ? 1 : 0) + (wire ? 1 : 0) + 4 + l[0] * 2 + l[1] * 3 + l[2] * 5 + 2;
  return rows <= maxRows;
}

/** Six inward planes from a view-projection matrix (Gribb & Hartmann), as src/render/frustum.ts. */
std::array<double, 24> frustumFromMatrix(const glm::mat4& m) {
  std::array<double, 24> out{};
  for (int p = 0; p < 6; ++p) {
    const int axis = p >> 1;
    const double sign = (p & 1) ? -1 : 1;
    double len = 0;
    for (int i = 0; i < 4; ++i) {
      out[p * 4 + i] = static_cast<double>(m[i][3]) + sign * m[i][axis];
      if (i < 3) len += out[p * 4 + i] * out[p * 4 + i];
    }
    len = std::sqrt(len);
    if (len == 0) len = 1;
    for (int i = 0; i < 4; ++i) out[p * 4 + i] /= len;
  }
  return out;
}

bool boundsInFrustum(const std::array<double, 24>& f, const Bounds& b) {
  for (int p = 0; p < 6; ++p) {
    const double a = f[p * 4], bb = f[p * 4 + 1], c = f[p * 4 + 2], d = f[p * 4 + 3];
    const double x = a >= 0 ? b.max.x : b.min.x, y = bb >= 0 ? b.max.y : b.min.y, z = c >= 0 ? b.max.z : b.min.z;
    if (a * x + bb * y + c * z + d < 0) return false;
  }
  return true;
}

/** One vertex per triangle corner with a barycentric coordinate, as src/render/wireframe.ts. */
std::vector<std::uint8_t> expandForWireframe(const Geometry& g, VertexLayout& layout) {
  const size_t inStride = static_cast<size_t>(g.layout.stride), stride = inStride + 12;
  const auto count = static_cast<size_t>(g.indexCount);
  std::vector<std::uint8_t> out(count * stride);
  for (size_t i = 0; i < count; ++i) {
    std::uint32_t v;
    if (g.indexType == GL_UNSIGNED_INT) std::memcpy(&v, &g.indices[i * 4], 4);
    else {
      std::uint16_t s;
      std::memcpy(&s, &g.indices[i * 2], 2);
      v = s;
    }
    std::memcpy(&out[i * stride], &g.vertices[static_cast<size_t>(v) * inStride], inStride);
    float bary[3] = {i % 3 == 0 ? 1.f : 0.f, i % 3 == 1 ? 1.f : 0.f, i % 3 == 2 ? 1.f : 0.f};
    std::memcpy(&out[i * stride + inStride], bary, 12);
  }
  layout = g.layout;
  layout.stride = static_cast<GLsizei>(stride);
  layout.attributes.push_back({"aBarycentric", 3, GL_FLOAT, false, static_cast<GLuint>(g.layout.stride)});
  return out;
}

}  // namespace

LightingMode lightingModeFromName(const std::string& name) {
  for (auto m : {LightingMode::Phong, LightingMode::Gouraud, LightingMode::Blinn, LightingMode::Unlit, LightingMode::Normals, LightingMode::Uv})
    if (name == modeName(m)) return m;
  throw ValoError("MODE", "unknown render mode " + name + "; the modes are phong, gouraud, blinn, unlit, normals and uv (and wireframe, an overlay).");
}

struct Renderer::GpuGeometry {
  int id;
  std::weak_ptr<const Geometry> source;
  std::unique_ptr<Buffer> vertices, indices;
  std::unique_ptr<VertexArray> vao;
  std::unique_ptr<Buffer> wireVertices;
  std::unique_ptr<VertexArray> wireVao;
};

struct Renderer::GpuTexture {
  GpuTexture(const std::shared_ptr<TextureSource>& s, const TextureOptions& o) : source(s), texture(s->pixels.data(), s->width, s->height, s->mipLevels, o) {}
  std::weak_ptr<const TextureSource> source;
  Texture texture;
};

struct Renderer::DrawItem {
  Node* node;
  const Mesh* mesh;
  const Submesh* submesh;
  const Material* material;
  GpuGeometry* gpu;
  Program* program;
  int programId;
  double depth;
};

Renderer::Renderer(std::string shaderDir) : shaderDir_(std::move(shaderDir)) {
  includes_ = loadIncludes(shaderDir_);
  files_ = {{"mesh.vert", readTextFile(shaderDir_ + "/mesh.vert")}, {"mesh.frag", readTextFile(shaderDir_ + "/mesh.frag")}};
  glGetIntegerv(GL_MAX_VARYING_VECTORS, &maxVaryingVectors_);
  flatVaryings_ = softwareRasterizer();
  frameBuffer_ = std::make_unique<Buffer>(BufferKind::Uniform, nullptr, FRAME_BYTES);
  // What attributes read when a mesh lacks them: white colour, +Z normal, no edges.
  glVertexAttrib4f(ATTRIBUTE_LOCATIONS.at("aColor"), 1, 1, 1, 1);
  glVertexAttrib3f(ATTRIBUTE_LOCATIONS.at("aNormal"), 0, 0, 1);
  glVertexAttrib2f(ATTRIBUTE_LOCATIONS.at("aUv"), 0, 0);
  glVertexAttrib2f(ATTRIBUTE_LOCATIONS.at("aUv2"), 0, 0);
  glVertexAttrib3f(ATTRIBUTE_LOCATIONS.at("aBarycentric"), 1, 1, 1);
}

Renderer::~Renderer() = default;

Program& Renderer::program(LightingMode m, bool wire, const LightCounts& lights, int maps) {
  // The variant a small, single-sided mesh with colours gets, as variant() in the TS core.
  ProgramVariant v{m, wire, lights, maps};
  v.flatLights = lightsFlat(v, 0);
  return *programEntry(v).first;
}

bool Renderer::lightsFlat(const ProgramVariant& v, int triangles) const {
  return stages_.empty() && flatVaryings_ && lightVaryings(v.mode, v.wire, v.lights, v.maps, v.colors, triangles, maxVaryingVectors_);
}

void Renderer::setStages(std::vector<ShaderFile> files) {
  auto previous = std::move(stages_);
  const int previousSet = stageSet_;
  stages_ = std::move(files);
  ++stageSet_;
  // Link now, with no lights or maps, so errors reach the caller rather than a frame; until
  // the new files link, the old ones stay in use (as in the TS core).
  if (!stages_.empty()) {
    try {
      programEntry({mode, false, {0, 0, 0}, 0});
    } catch (...) {
      stages_ = std::move(previous);
      stageSet_ = previousSet;
      throw;
    }
  }
  const std::string current = "stages" + std::to_string(stageSet_) + ":";
  for (auto it = programs_.begin(); it != programs_.end();) {
    if (it->first.rfind("stages", 0) == 0 && it->first.rfind(current, 0) != 0) it = programs_.erase(it);
    else ++it;
  }
#ifndef VALO_GLES
  if (stages_.empty()) state.enable(Capability::ProgramPointSize, false);
#endif
}

Texture& Renderer::heightMap() {
  if (!heightMap_) {
    TextureOptions o;
    o.colorSpace = ColorSpace::Linear;
    o.wrapS = o.wrapT = Wrap::Repeat;
    o.mipmaps = false;
    o.name = "height map";
    const auto pixels = heightMapPixels();
    heightMap_ = std::make_unique<Texture>(pixels.data(), HEIGHT_MAP_SIZE, HEIGHT_MAP_SIZE, o);
    state.reset();  // the upload bound a texture behind the cache
  }
  return *heightMap_;
}

std::pair<std::unique_ptr<Program>, int>& Renderer::programEntry(const ProgramVariant& v) {
  const bool staged = !stages_.empty();
  const bool wire = v.wire && !staged;
  // User stages may read aColor whatever the mesh has.
  const bool colors = v.colors || staged;
  const LightCounts& lights = v.lights;
  const int maps = v.maps;
  const std::string key = (staged ? "stages" + std::to_string(stageSet_) + ":" : "") + programKey(v.mode, wire, lights, maps, anisotropy > 1, colors, v.doubleSided, v.orthographic, srgbOutput, flatVaryings_, v.flatLights && !staged);
  auto it = programs_.find(key);
  if (it != programs_.end()) return it->second;
  ProgramOptions o;
  o.defines = {{"MODE", std::to_string(static_cast<int>(v.mode))}, {"WIREFRAME", wire ? "1" : "0"}, {"NUM_DIRECTIONAL", std::to_string(lights[0])},
               {"NUM_POINT", std::to_string(lights[1])}, {"NUM_SPOT", std::to_string(lights[2])}, {"MAPS", std::to_string(maps)}, {"HARDWARE_LOD", anisotropy > 1 ? "1" : "0"}, {"INSTANCED", "0"},
               {"VERTEX_COLORS", colors ? "1" : "0"}, {"DOUBLE_SIDED", v.doubleSided ? "1" : "0"}, {"ORTHOGRAPHIC", v.orthographic ? "1" : "0"},
               {"SRGB_OUTPUT", srgbOutput ? "1" : "0"},
               // The normal and UV views use no material; other stages need not write the varyings.
               {"MATERIAL_VARYINGS", !staged && flatVaryings_ && v.mode != LightingMode::Normals && v.mode != LightingMode::Uv ? "1" : "0"},
               {"LIGHT_VARYINGS", !staged && v.flatLights ? "1" : "0"}};
  o.includes = includes_;
  o.label = (staged ? "stages (" : "mesh (") + key + ")";
  o.attributeLocations = ATTRIBUTE_LOCATIONS;
  o.blockBindings = {{"Frame", FRAME_BINDING}};
  auto p = std::make_unique<Program>(staged ? stages_ : files_, o);
  const GLint size = p->uniformBlockSize("Frame");
  if (size >= 0 && size != FRAME_BYTES) {
    throw ValoError("FRAME_LAYOUT", "shaders/frame.glsl's Frame block is " + std::to_string(size) + " bytes but the renderer packs " + std::to_string(FRAME_BYTES) + "; keep them in step.");
  }
  state.reset();  // linking and setting sampler units bound the program behind the cache
  return programs_[key] = {std::move(p), nextProgramId_++};
}

Renderer::GpuGeometry& Renderer::gpuGeometry(const std::shared_ptr<Geometry>& geometry) {
  auto& slot = geometries_[geometry.get()];
  if (slot && slot->source.expired()) {
    // Left by a geometry that was freed without release(): its GL objects go now.
    slot.reset();
    forgetBindings();
  }
  const Geometry& g = *geometry;
  if (!slot) {
    slot = std::make_unique<GpuGeometry>();
    slot->id = nextGeometryId_++;
    slot->source = geometry;
    slot->vertices = std::make_unique<Buffer>(BufferKind::Vertex, g.vertices.data(), g.vertices.size());
    slot->indices = std::make_unique<Buffer>(BufferKind::Index, g.indices.data(), g.indices.size(), g.indexType);
    std::map<std::string, GLint> locations;
    for (const auto& [name, loc] : ATTRIBUTE_LOCATIONS) locations[name] = static_cast<GLint>(loc);
    slot->vao = std::make_unique<VertexArray>(g.layout, *slot->vertices, slot->indices.get(), locations);
    state.reset();  // uploads bound buffers and vertex arrays behind the cache
  }
  if (overlay() && !slot->wireVao) {
    VertexLayout layout{0, {}};
    const auto data = expandForWireframe(g, layout);
    slot->wireVertices = std::make_unique<Buffer>(BufferKind::Vertex, data.data(), data.size());
    std::map<std::string, GLint> locations;
    for (const auto& [name, loc] : ATTRIBUTE_LOCATIONS) locations[name] = static_cast<GLint>(loc);
    slot->wireVao = std::make_unique<VertexArray>(layout, *slot->wireVertices, nullptr, locations);
    state.reset();
  }
  return *slot;
}

Texture& Renderer::texture(const std::shared_ptr<TextureSource>& source) {
  auto& slot = textures_[source.get()];
  if (slot && slot->source.expired()) {
    slot.reset();
    forgetBindings();
  }
  if (!slot) {
    const TextureSource& s = *source;
    TextureOptions o;
    o.colorSpace = s.colorSpace;
    o.wrapS = s.wrapS;
    o.wrapT = s.wrapT;
    o.name = s.name;
    o.anisotropy = anisotropy;
    o.compress = compressTextures && s.colorSpace == ColorSpace::Srgb;
    slot = std::make_unique<GpuTexture>(source, o);
    state.reset();
  }
  return slot->texture;
}

std::size_t Renderer::gpuBytes() const {
  std::size_t n = frameBuffer_->byteLength();
  for (const auto& [geometry, g] : geometries_) {
    n += g->vertices->byteLength() + g->indices->byteLength();
    if (g->wireVertices) n += g->wireVertices->byteLength();
  }
  for (const auto& [source, t] : textures_) n += t->texture.byteLength();
  if (heightMap_) n += heightMap_->byteLength();
  return n;
}

void Renderer::forgetBindings() {
  // The cache assumes unit 0 is active after a reset, as it is after a texture upload.
  glActiveTexture(GL_TEXTURE0);
  state.reset();
}

void Renderer::release(const Geometry& geometry) {
  if (geometries_.erase(&geometry)) forgetBindings();
}

void Renderer::release(const TextureSource& texture) {
  if (textures_.erase(&texture)) forgetBindings();
}

void Renderer::release(const Mesh& mesh) {
  if (mesh.geometry) release(*mesh.geometry);
  for (const auto& material : mesh.materials) {
    if (!material) continue;
    for (const auto& [slot, source] : material->maps)
      if (source) release(*source);
  }
}

void Renderer::release(const Node& node) {
  // A stack rather than recursion: subtrees may be deep.
  std::vector<const Node*> pending{&node};
  while (!pending.empty()) {
    const Node* n = pending.back();
    pending.pop_back();
    if (n->mesh) release(*n->mesh);
    for (const auto& child : n->children()) pending.push_back(child.get());
  }
}

std::pair<std::vector<Renderer::DrawItem>, std::vector<Renderer::DrawItem>> Renderer::prepare(Scene& scene, Camera& camera, Framebuffer* target, int width, int height) {
  if (target) {
    width = target->width();
    height = target->height();
  }
  camera.aspect = static_cast<double>(width) / std::max(height, 1);
  camera.update();
  scene.updateWorldMatrix();

  std::vector<SceneLight> lights;
  std::vector<DrawItem> items, transparent;
  const auto frustum = frustumFromMatrix(camera.viewProjection);
  int culled = 0;
  stats.culled = 0;
  scene.traverse([&](Node& node) {
    if (!node.visible) return false;
    if (node.light) lights.push_back({&*node.light, &node});
    if (!node.mesh || !node.mesh->geometry) return true;
    const Mesh& mesh = *node.mesh;
    const Bounds world = transformBounds(mesh.geometry->bounds, node.worldMatrix);
    if (frustumCulling && !boundsInFrustum(frustum, world)) {
      culled += static_cast<int>(mesh.submeshes.size());
      return true;
    }
    GpuGeometry& gpu = gpuGeometry(mesh.geometry);
    const glm::vec3 eye = math::transformPoint(boundsCenter(world), camera.viewMatrix);
    for (const auto& sub : mesh.submeshes) {
      const Material* m = mesh.materials.at(static_cast<size_t>(sub.materialIndex)).get();
      DrawItem item{&node, &mesh, &sub, m, &gpu, nullptr, 0, eye.z};
      (m->transparent() ? transparent : items).push_back(item);
    }
    return true;
  });
  // One program per light count: the shaders loop over exactly the lights there are.
  LightCounts counts{0, 0, 0};
  for (const auto& l : lights) {
    if (l.light->kind == LightKind::Ambient) continue;
    const int k = l.light->kind == LightKind::Directional ? 0 : l.light->kind == LightKind::Point ? 1 : 2;
    counts[k] = std::min(counts[k] + 1, MAX_LIGHTS);
  }
  for (auto* list : {&items, &transparent}) {
    for (auto& item : *list) {
      // Meshes without vertex colours do not carry the (white) colour to the fragments.
      ProgramVariant v{mode, wireframe, counts, mapBits(*item.material), item.mesh->geometry->hasAttribute("aColor"), item.material->doubleSided,
                       camera.projection == Projection::Orthographic};
      v.flatLights = lightsFlat(v, static_cast<int>(std::min<std::int64_t>(item.submesh->count / 3, std::numeric_limits<int>::max())));
      auto& entry = programEntry(v);
      item.program = entry.first.get();
      item.programId = entry.second;
      // Uploads happen here, before the draws: creating a texture binds behind the cache.
      for (const auto& [slot, source] : item.material->maps) texture(source);
      if (!stages_.empty() && item.program->samplerUnit("uHeightMap") >= 0) heightMap();
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) {
    if (a.programId != b.programId) return a.programId < b.programId;
    if (a.material->id != b.material->id) return a.material->id < b.material->id;
    return a.gpu->id < b.gpu->id;
  });
  // View space looks down -Z: most negative is furthest.
  std::stable_sort(transparent.begin(), transparent.end(), [](const DrawItem& a, const DrawItem& b) { return a.depth < b.depth; });

  FrameSettings fs;
  fs.srgbOutput = srgbOutput;
  fs.wireframeColor = wireframeColor;
  fs.wireframeWidth = wireframeWidth;
  fs.viewport[0] = width;
  fs.viewport[1] = height;
  const int dropped = packFrame(frameData_, camera, lights, fs);
  if (dropped && !warnedLights_) {
    warnedLights_ = true;
    std::cerr << "valo: the scene has more lights of one kind than the " << MAX_LIGHTS << " the shaders take; " << dropped << " were left out.\n";
  }
  if (!frameValid_ || frameData_ != frameUploaded_) {
    frameBuffer_->update(frameData_.data(), FRAME_BYTES);
    frameUploaded_ = frameData_;
    frameValid_ = true;
    ++state.stats.bufferUploads;
    ++state.stats.glCalls;
    state.reset();  // the upload bound the uniform buffer target
  }
  state.bindBufferBase(GL_UNIFORM_BUFFER, FRAME_BINDING, frameBuffer_->handle());

  if (target) {
    state.bindFramebuffer(GL_FRAMEBUFFER, target->handle());
  } else {
    state.bindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  state.viewport(0, 0, width, height);
  state.enable(Capability::ScissorTest, false);
  state.enable(Capability::StencilTest, false);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state.depthMask(true);
  glStencilMask(0xff);
  state.clearColor(background[0], background[1], background[2], background[3]);
  glClearDepthf(1);
  glClearStencil(0);
  state.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  state.enable(Capability::DepthTest, true);
  state.depthFunc(GL_LEQUAL);

  stats.culled = culled;
  return {std::move(items), std::move(transparent)};
}

void Renderer::render(Scene& scene, Camera& camera, Framebuffer* target, int width, int height) {
  const GLStats before = state.stats;
  auto [items, transparent] = prepare(scene, camera, target, width, height);
  state.enable(Capability::Blend, false);
  for (const auto& item : items) draw(item);
  if (!transparent.empty()) {
    state.enable(Capability::Blend, true);
    state.blendEquation(GL_FUNC_ADD);
    state.blendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    state.depthMask(false);
    for (const auto& item : transparent) draw(item);
    state.depthMask(true);
  }

  GLStats frame;
  const GLStats& now = state.stats;
#define VALO_DELTA(f) frame.f = now.f - before.f
  VALO_DELTA(drawCalls); VALO_DELTA(triangles); VALO_DELTA(programBinds); VALO_DELTA(vertexArrayBinds); VALO_DELTA(bufferBinds);
  VALO_DELTA(textureBinds); VALO_DELTA(framebufferBinds); VALO_DELTA(uniformUploads); VALO_DELTA(bufferUploads); VALO_DELTA(stateChanges);
  VALO_DELTA(glCalls); VALO_DELTA(skipped);
#undef VALO_DELTA
  static_cast<GLStats&>(stats) = frame;
  stats.objects = static_cast<int>(items.size() + transparent.size());
}

#ifndef VALO_GLES
void Renderer::renderTriangleIds(Scene& scene, Camera& camera, Framebuffer& target) {
  if (!idProgram_) {
    ProgramOptions o;
    o.defines = {{"MODE", "3"}, {"WIREFRAME", "0"}};
    o.includes = includes_;
    o.label = "triangle ids";
    o.attributeLocations = ATTRIBUTE_LOCATIONS;
    o.blockBindings = {{"Frame", FRAME_BINDING}};
    idProgram_ = std::make_unique<Program>(std::vector<ShaderFile>{files_[0], {"triangle_id.frag", readTextFile(VALO_NATIVE_SHADER_DIR "/triangle_id.frag")}}, o);
    state.reset();
  }
  const auto background = this->background;
  this->background = {0, 0, 0, 0};
  auto [items, transparent] = prepare(scene, camera, &target, 0, 0);
  this->background = background;
  items.insert(items.end(), transparent.begin(), transparent.end());
  state.enable(Capability::Blend, false);
  state.useProgram(idProgram_->handle());
  int id = 0;
  for (const auto& item : items) {
    state.enable(Capability::CullFace, !item.material->doubleSided);
    if (!item.material->doubleSided) state.cullFace(GL_BACK);
    state.frontFace(math::determinant(item.node->normalMatrix) < 0 ? GL_CW : GL_CCW);
    idProgram_->setUniform("uModel", &item.node->worldMatrix[0][0], 16);
    idProgram_->setUniform("uNormalMatrix", &item.node->normalMatrix[0][0], 9);
    idProgram_->setUniform("uDrawId", ++id);
    state.bindVertexArray(item.gpu->vao->handle());
    const int bytes = item.gpu->indices->indexType() == GL_UNSIGNED_INT ? 4 : 2;
    state.drawElements(GL_TRIANGLES, static_cast<GLsizei>(item.submesh->count), item.gpu->indices->indexType(), static_cast<std::size_t>(item.submesh->start) * bytes);
  }
}
#endif

void Renderer::draw(const DrawItem& item) {
  Program& p = *item.program;
  const Material& m = *item.material;
  const Node& node = *item.node;
  state.useProgram(p.handle());
  state.enable(Capability::CullFace, !m.doubleSided);
  if (!m.doubleSided) state.cullFace(GL_BACK);
  // A mirroring transform flips the winding of every triangle.
  state.frontFace(math::determinant(node.normalMatrix) < 0 ? GL_CW : GL_CCW);
  int uploads = 0;
  uploads += p.setUniform("uModel", &node.worldMatrix[0][0], 16);
  uploads += p.setUniform("uNormalMatrix", &node.normalMatrix[0][0], 9);
  uploads += p.setUniform("uAmbientColor", &m.ambient[0], 3);
  uploads += p.setUniform("uDiffuseColor", &m.diffuse[0], 3);
  uploads += p.setUniform("uSpecularColor", &m.specular[0], 3);
  uploads += p.setUniform("uEmissiveColor", &m.emissive[0], 3);
  uploads += p.setUniform("uShininess", std::max(m.shininess, 1e-3f));
  uploads += p.setUniform("uOpacity", m.opacity);
  uploads += p.setUniform("uDoubleSided", m.doubleSided ? 1 : 0);
  state.stats.uniformUploads += uploads;
  state.stats.glCalls += uploads;
  for (const auto& s : MAP_SLOTS) {
    const auto it = m.maps.find(s.slot);
    const int unit = p.samplerUnit(s.sampler);
    // Samplers the program compiled out are not bound at all.
    if (it == m.maps.end() || unit < 0) continue;
    state.bindTexture(static_cast<GLuint>(unit), GL_TEXTURE_2D, texture(it->second).handle());
  }
  GLenum primitive = GL_TRIANGLES;
  if (!stages_.empty()) {
    const int unit = p.samplerUnit("uHeightMap");
    if (unit >= 0) state.bindTexture(static_cast<GLuint>(unit), GL_TEXTURE_2D, heightMap().handle());
#ifndef VALO_GLES
    // A geometry shader's gl_PointSize counts, as it always does in WebGL2.
    state.enable(Capability::ProgramPointSize, true);
    const auto& st = p.stages();
    if (std::find(st.begin(), st.end(), ShaderStage::TessControl) != st.end() || std::find(st.begin(), st.end(), ShaderStage::TessEvaluation) != st.end()) {
      state.patchVertices(3);
      primitive = GL_PATCHES;
    }
#endif
  }
  if (overlay()) {
    state.bindVertexArray(item.gpu->wireVao->handle());
    state.drawArrays(GL_TRIANGLES, static_cast<GLint>(item.submesh->start), static_cast<GLsizei>(item.submesh->count));
  } else {
    state.bindVertexArray(item.gpu->vao->handle());
    const int bytes = item.gpu->indices->indexType() == GL_UNSIGNED_INT ? 4 : 2;
    state.drawElements(primitive, static_cast<GLsizei>(item.submesh->count), item.gpu->indices->indexType(), static_cast<std::size_t>(item.submesh->start) * bytes);
  }
}

}  // namespace valo

#include "render/resources.h"

#include <vector>

#include "image/compress.h"
#include "render/height_map.h"
#include "render/programs.h"
#include "render/wireframe.h"

namespace valo {

struct GpuResources::GpuTexture {
  GpuTexture(const std::shared_ptr<TextureSource>& s, const TextureOptions& o) : source(s), texture(s->pixels.data(), s->width, s->height, s->mipLevels, o) {}
  std::weak_ptr<const TextureSource> source;
  Texture texture;
};

GpuResources::GpuResources(StateCache& state) : state_(state) {}
GpuResources::~GpuResources() = default;

namespace {
std::map<std::string, GLint> locations() {
  std::map<std::string, GLint> out;
  for (const auto& [name, loc] : ATTRIBUTE_LOCATIONS) out[name] = static_cast<GLint>(loc);
  return out;
}
}  // namespace

GpuGeometry& GpuResources::geometry(const std::shared_ptr<Geometry>& geometry, bool wire) {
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
    slot->vao = std::make_unique<VertexArray>(g.layout, *slot->vertices, slot->indices.get(), locations());
    slot->version = g.version;
    state_.reset();  // uploads bound buffers and vertex arrays behind the cache
  } else if (slot->version != g.version) {
    // A deformed mesh's new pose: the same layout and size, new contents.
    slot->vertices->update(g.vertices.data(), g.vertices.size());
    slot->version = g.version;
    slot->wireVertices.reset();
    slot->wireVao.reset();
    state_.reset();
  }
  if (wire && !slot->wireVao) {
    VertexLayout layout{0, {}};
    const auto data = expandForWireframe(g, layout);
    slot->wireVertices = std::make_unique<Buffer>(BufferKind::Vertex, data.data(), data.size());
    slot->wireVao = std::make_unique<VertexArray>(layout, *slot->wireVertices, nullptr, locations());
    state_.reset();
  }
  return *slot;
}

Texture& GpuResources::texture(const std::shared_ptr<TextureSource>& source, const TextureSettings& settings) {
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
    o.anisotropy = settings.anisotropy;
    o.compress = settings.compressTextures && s.colorSpace == ColorSpace::Srgb;
    o.encoder = encodeTextureSync;
    slot = std::make_unique<GpuTexture>(source, o);
    state_.reset();
  }
  return slot->texture;
}

Texture& GpuResources::heightMap() {
  if (!heightMap_) {
    TextureOptions o;
    o.colorSpace = ColorSpace::Linear;
    o.wrapS = o.wrapT = Wrap::Repeat;
    o.mipmaps = false;
    o.name = "height map";
    const auto pixels = heightMapPixels();
    heightMap_ = std::make_unique<Texture>(pixels.data(), HEIGHT_MAP_SIZE, HEIGHT_MAP_SIZE, o);
    state_.reset();  // the upload bound a texture behind the cache
  }
  return *heightMap_;
}

std::size_t GpuResources::bytes() const {
  std::size_t n = 0;
  for (const auto& [geometry, g] : geometries_) {
    n += g->vertices->byteLength() + g->indices->byteLength();
    if (g->wireVertices) n += g->wireVertices->byteLength();
  }
  for (const auto& [source, t] : textures_) n += t->texture.byteLength();
  if (heightMap_) n += heightMap_->byteLength();
  return n;
}

void GpuResources::forgetBindings() {
  // The cache assumes unit 0 is active after a reset, as it is after a texture upload.
  glActiveTexture(GL_TEXTURE0);
  state_.reset();
}

void GpuResources::release(const Geometry& geometry) {
  if (geometries_.erase(&geometry)) forgetBindings();
}

void GpuResources::release(const TextureSource& texture) {
  if (textures_.erase(&texture)) forgetBindings();
}

void GpuResources::release(const Mesh& mesh) {
  if (mesh.geometry) release(*mesh.geometry);
  for (const auto& material : mesh.materials) {
    if (!material) continue;
    for (const auto& [slot, source] : material->maps)
      if (source) release(*source);
  }
}

void GpuResources::release(const Node& node) {
  // A stack rather than recursion: subtrees may be deep.
  std::vector<const Node*> pending{&node};
  while (!pending.empty()) {
    const Node* n = pending.back();
    pending.pop_back();
    if (n->mesh) release(*n->mesh);
    for (const auto& child : n->children()) pending.push_back(child.get());
  }
}

}  // namespace valo

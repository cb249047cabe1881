// Mirrors src/render/resources.ts: the GPU side of a scene, one set of buffers and a vertex
// array per Geometry and one texture per TextureSource, the height texture user stages
// sample, live byte counts, and release().
#pragma once
#include <cstddef>
#include <map>
#include <memory>

#include "gl/buffer.h"
#include "gl/state.h"
#include "gl/texture.h"
#include "gl/vertex_array.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/node.h"

namespace valo {

struct GpuGeometry {
  int id;
  std::weak_ptr<const Geometry> source;
  /** The geometry's version its vertex buffer holds (Geometry::changed). */
  int version = 0;
  std::unique_ptr<Buffer> vertices, indices;
  std::unique_ptr<VertexArray> vao;
  /** The wireframe overlay's expanded copy (render/wireframe.h), made when first drawn. */
  std::unique_ptr<Buffer> wireVertices;
  std::unique_ptr<VertexArray> wireVao;
};

/** How textures are uploaded: settings of the renderer's at the time. */
struct TextureSettings {
  float anisotropy = 1;
  bool compressTextures = false;
};

class GpuResources {
 public:
  explicit GpuResources(StateCache& state);
  ~GpuResources();
  GpuResources(const GpuResources&) = delete;
  GpuResources& operator=(const GpuResources&) = delete;

  /** The geometry's buffers, with the wireframe copy too when `wire`. */
  GpuGeometry& geometry(const std::shared_ptr<Geometry>& geometry, bool wire);
  Texture& texture(const std::shared_ptr<TextureSource>& source, const TextureSettings& s);
  /** The height texture user stages sample as uHeightMap (render/height_map.h). */
  Texture& heightMap();
  /** Bytes of every live buffer and texture here. */
  std::size_t bytes() const;

  void release(const Node& node);
  void release(const Mesh& mesh);
  void release(const Geometry& geometry);
  void release(const TextureSource& texture);

 private:
  /** After GL objects are deleted: GL unbinds them and may hand their names out again, so the cache must forget what it knew. */
  void forgetBindings();

  StateCache& state_;
  struct GpuTexture;
  // By the object's address; each entry also holds a weak_ptr to it, so an entry left by a
  // freed object is not taken for a new one that got its address.
  std::map<const Geometry*, std::unique_ptr<GpuGeometry>> geometries_;
  std::map<const TextureSource*, std::unique_ptr<GpuTexture>> textures_;
  std::unique_ptr<Texture> heightMap_;
  int nextGeometryId_ = 1;
};

}  // namespace valo

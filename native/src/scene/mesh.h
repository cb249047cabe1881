// Mirrors src/scene/geometry.ts and mesh.ts: indexed, interleaved triangles in one vertex
// buffer, and one submesh (index range) per material.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gl/vertex_array.h"
#include "scene/bounds.h"
#include "scene/material.h"

namespace valo {

struct Geometry {
  std::vector<std::uint8_t> vertices;
  VertexLayout layout{0, {}};
  std::vector<std::uint8_t> indices;
  GLenum indexType = GL_UNSIGNED_SHORT;
  // 64-bit: a .valo file may hold more than 2^31 of either (FORMAT.md sets no such limit).
  std::int64_t indexCount = 0;
  std::int64_t vertexCount = 0;
  Bounds bounds;
  bool hasAttribute(const std::string& name) const {
    for (const auto& a : layout.attributes)
      if (a.name == name) return true;
    return false;
  }
};

struct Submesh {
  std::int64_t start;  // first index
  std::int64_t count;
  int materialIndex;
};

struct Mesh {
  std::string name = "mesh";
  /** Shared by meshes that draw the same triangles with other materials: one copy, one GPU buffer. Never null. */
  std::shared_ptr<Geometry> geometry = std::make_shared<Geometry>();
  std::vector<std::shared_ptr<Material>> materials;
  std::vector<Submesh> submeshes;
};

}  // namespace valo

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
  int indexCount = 0;
  int vertexCount = 0;
  Bounds bounds;
  bool hasAttribute(const std::string& name) const {
    for (const auto& a : layout.attributes)
      if (a.name == name) return true;
    return false;
  }
};

struct Submesh {
  int start;  // first index
  int count;
  int materialIndex;
};

struct Mesh {
  std::string name = "mesh";
  Geometry geometry;
  std::vector<std::shared_ptr<Material>> materials;
  std::vector<Submesh> submeshes;
};

}  // namespace valo

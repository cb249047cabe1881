// Mirrors src/scene/geometry.ts and mesh.ts: indexed, interleaved triangles in one vertex
// buffer, and one submesh (index range) per material.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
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
  /** Counts rewrites of the vertices in place (a deformed mesh's pose): the GPU copy follows. */
  int version = 0;
  void changed(const Bounds& b) {
    ++version;
    bounds = b;
  }
  const VertexAttribute* attribute(const std::string& name) const {
    for (const auto& a : layout.attributes)
      if (a.name == name) return &a;
    return nullptr;
  }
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

class Node;

enum class SkinningMethod { Linear, DualQuaternion };

/** Bones and what binds the geometry to them (src/scene/mesh.ts, Skin). */
struct Skin {
  /** In the order aSkinIndex counts them; nodes of the same scene. */
  std::vector<Node*> bones;
  /** 16 floats per bone, column-major: the geometry's space to the bone's at bind time. */
  std::vector<float> bindTransforms;
  SkinningMethod method = SkinningMethod::Linear;
};

/** A blend shape: per-vertex position offsets (or absolute positions). */
struct MorphTarget {
  std::string name;
  std::vector<float> position;
  bool relative = true;
  /** The weight the file stores (0..1), already in the base's positions. */
  double weight = 0;
  /** Per-vertex normal offsets at full weight; empty where the file has none. */
  std::vector<float> normal;
};

struct Mesh {
  std::string name = "mesh";
  /** Shared by meshes that draw the same triangles with other materials: one copy, one GPU buffer. Never null. */
  std::shared_ptr<Geometry> geometry = std::make_shared<Geometry>();
  std::vector<std::shared_ptr<Material>> materials;
  std::vector<Submesh> submeshes;
  std::optional<Skin> skin;
  std::vector<MorphTarget> morphTargets;
  /** Each blend shape's weight now; empty until a clip sets one. */
  std::vector<float> morphWeights;
  /** The undeformed geometry of a skinned or blend-shaped mesh; `geometry` is its own copy, posed (scene/deform.h). */
  std::shared_ptr<Geometry> base;
};

}  // namespace valo

// Mirrors src/scene/node.ts: a transform in a hierarchy, optionally carrying a mesh, a light
// or a camera. Nodes own their children; meshes may be shared between nodes.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/bounds.h"
#include "scene/light.h"
#include "scene/mesh.h"
#include "scene/transform_rig.h"

namespace valo {

enum class Projection { Perspective, Orthographic };

/** What a file says about one of its cameras; the node places it (looking down local -Z). */
struct CameraInfo {
  Projection projection = Projection::Perspective;
  float fov = 45;
  float near = 0.1f;
  float far = 1000;
  float orthoHeight = 10;
};

class Node {
 public:
  explicit Node(std::string name = "") : name(std::move(name)) {}
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  std::string name;
  glm::vec3 position{0.0f};
  glm::quat rotation{1, 0, 0, 0};
  glm::vec3 scale{1.0f};
  /** When set, the local matrix instead of position, rotation and scale (keeps shear). */
  std::optional<glm::mat4> matrix;
  bool visible = true;
  /** Its mesh casts shadows into the shadow map (render/shadows.h). */
  bool castShadow = true;
  /** Its mesh is darkened by the shadows on it. */
  bool receiveShadow = true;
  std::shared_ptr<Mesh> mesh;
  std::optional<Light> light;
  std::optional<CameraInfo> camera;
  /** The FBX transform `matrix` was composed from, which clips recompose (scene/clip.h). */
  std::optional<TransformRig> rig;

  glm::mat4 localMatrix{1.0f};
  glm::mat4 worldMatrix{1.0f};
  /** Inverse transpose of the world matrix's 3x3, for normals. */
  glm::mat3 normalMatrix{1.0f};

  Node* parent() const { return parent_; }
  const std::vector<std::unique_ptr<Node>>& children() const { return children_; }
  Node& add(std::unique_ptr<Node> child);
  /** Detaches a child and hands it back; nullptr when `child` is not one of this node's. */
  std::unique_ptr<Node> remove(Node& child);
  /** Depth-first, parents first; return false to skip a subtree. */
  void traverse(const std::function<bool(Node&)>& fn);
  Node* find(const std::string& name);
  /** Sets rotation from Euler angles in degrees, as the TS core's setEuler does. */
  void setEuler(double x, double y, double z);
  void updateWorldMatrix(const glm::mat4* parentWorld = nullptr);
  /** World box around the visible meshes of this subtree, from the current world matrices. */
  Bounds worldBounds();

 private:
  Node* parent_ = nullptr;
  std::vector<std::unique_ptr<Node>> children_;
};

struct Clip;

class Scene : public Node {
 public:
  explicit Scene(std::string name = "scene") : Node(std::move(name)) {}
  /** The animation clips of what was loaded into it (scene/clip.h); their tracks point at nodes below. */
  std::vector<std::shared_ptr<const Clip>> clips;
  /** World box around every visible mesh; updates world matrices first. */
  Bounds bounds() {
    updateWorldMatrix();
    return worldBounds();
  }
};

}  // namespace valo

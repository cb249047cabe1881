#include "scene/node.h"

#include "scene/math.h"

namespace valo {

Node& Node::add(std::unique_ptr<Node> child) {
  child->parent_ = this;
  children_.push_back(std::move(child));
  return *children_.back();
}

std::unique_ptr<Node> Node::remove(Node& child) {
  for (auto it = children_.begin(); it != children_.end(); ++it) {
    if (it->get() != &child) continue;
    std::unique_ptr<Node> out = std::move(*it);
    children_.erase(it);
    out->parent_ = nullptr;
    return out;
  }
  return nullptr;
}

void Node::traverse(const std::function<bool(Node&)>& fn) {
  if (!fn(*this)) return;
  for (auto& c : children_) c->traverse(fn);
}

Node* Node::find(const std::string& wanted) {
  Node* found = nullptr;
  traverse([&](Node& n) {
    if (found) return false;
    if (n.name == wanted) found = &n;
    return true;
  });
  return found;
}

void Node::setEuler(double x, double y, double z) { rotation = math::fromEuler(x, y, z); }

void Node::updateWorldMatrix(const glm::mat4* parentWorld) {
  localMatrix = matrix ? *matrix : math::fromRotationTranslationScale(rotation, position, scale);
  worldMatrix = parentWorld ? math::multiply(*parentWorld, localMatrix) : localMatrix;
  normalMatrix = math::normalFromMat4(worldMatrix);
  for (auto& c : children_) c->updateWorldMatrix(&worldMatrix);
}

Bounds Node::worldBounds() {
  Bounds b;
  traverse([&](Node& n) {
    if (!n.visible) return false;
    if (n.mesh && n.mesh->geometry) b.unite(transformBounds(n.mesh->geometry->bounds, n.worldMatrix));
    return true;
  });
  return b;
}

}  // namespace valo

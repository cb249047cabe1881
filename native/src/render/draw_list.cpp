#include "render/draw_list.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "render/frustum.h"
#include "scene/math.h"

namespace valo {

DrawList collectDraws(Scene& scene, Camera& camera, int width, int height, const CollectOptions& o) {
  camera.aspect = static_cast<double>(width) / std::max(height, 1);
  camera.update();
  scene.updateWorldMatrix();

  DrawList list;
  const auto frustum = frustumFromMatrix(camera.viewProjection);
  scene.traverse([&](Node& node) {
    if (!node.visible) return false;
    if (node.light) list.lights.push_back({&*node.light, &node});
    if (!node.mesh || !node.mesh->geometry) return true;
    const Mesh& mesh = *node.mesh;
    const Bounds world = transformBounds(mesh.geometry->bounds, node.worldMatrix);
    if (o.frustumCulling && !boundsInFrustum(frustum, world)) {
      list.culled += static_cast<int>(mesh.submeshes.size());
      return true;
    }
    GpuGeometry& gpu = o.resources.geometry(mesh.geometry, o.overlay);
    const glm::vec3 eye = math::transformPoint(boundsCenter(world), camera.viewMatrix);
    for (const auto& sub : mesh.submeshes) {
      const Material* m = mesh.materials.at(static_cast<size_t>(sub.materialIndex)).get();
      DrawItem item{&node, &mesh, &sub, m, &gpu, nullptr, 0, eye.z};
      (m->transparent() ? list.transparent : list.items).push_back(item);
    }
    return true;
  });
  // One program per light count: the shaders loop over exactly the lights there are.
  LightCounts counts{0, 0, 0};
  for (const auto& l : list.lights) {
    if (l.light->kind == LightKind::Ambient) continue;
    const int k = l.light->kind == LightKind::Directional ? 0 : l.light->kind == LightKind::Point ? 1 : 2;
    counts[k] = std::min(counts[k] + 1, MAX_LIGHTS);
  }
  const bool orthographic = camera.projection == Projection::Orthographic;
  for (auto* items : {&list.items, &list.transparent}) {
    for (auto& item : *items) {
      const int triangles = static_cast<int>(std::min<std::int64_t>(item.submesh->count / 3, std::numeric_limits<int>::max()));
      auto& entry = o.programs.forDraw(*item.mesh->geometry, *item.material, triangles, o.mode, o.wireframe, counts, orthographic, o.programSettings);
      item.program = entry.program.get();
      item.programId = entry.id;
      // Uploads happen here, before the draws: creating a texture binds behind the cache.
      for (const auto& [slot, source] : item.material->maps) o.resources.texture(source, o.textureSettings);
      if (!o.programs.stages().empty() && item.program->samplerUnit("uHeightMap") >= 0) o.resources.heightMap();
    }
  }
  return list;
}

void sortDraws(DrawList& list) {
  std::stable_sort(list.items.begin(), list.items.end(), [](const DrawItem& a, const DrawItem& b) {
    if (a.programId != b.programId) return a.programId < b.programId;
    if (a.material->id != b.material->id) return a.material->id < b.material->id;
    return a.gpu->id < b.gpu->id;
  });
  // View space looks down -Z: most negative is furthest.
  std::stable_sort(list.transparent.begin(), list.transparent.end(), [](const DrawItem& a, const DrawItem& b) { return a.depth < b.depth; });
}

}  // namespace valo

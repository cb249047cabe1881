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
  const bool shadows = o.shadowMapSize > 0;
  Bounds casterBounds, receiverBounds;
  const auto frustum = frustumFromMatrix(camera.viewProjection);
  scene.traverse([&](Node& node) {
    if (!node.visible) return false;
    if (node.light) list.lights.push_back({&*node.light, &node});
    if (!node.mesh || !node.mesh->geometry) return true;
    const Mesh& mesh = *node.mesh;
    // A shadow catcher shows nothing but shadows: without them it is neither uploaded nor counted.
    if (!shadows && std::all_of(mesh.materials.begin(), mesh.materials.end(), [](const auto& m) { return m->shadowCatcher; })) return true;
    const Bounds world = transformBounds(mesh.geometry->bounds, node.worldMatrix);
    const auto material = [&](const Submesh& sub) { return mesh.materials.at(static_cast<size_t>(sub.materialIndex)).get(); };
    // Casters outside the view still cast into it.
    if (shadows && node.castShadow) {
      bool casts = false;
      for (const auto& sub : mesh.submeshes) {
        if (material(sub)->shadowCatcher) continue;
        list.casters.push_back({&node, &mesh, &sub, material(sub), &o.resources.geometry(mesh.geometry, o.overlay), nullptr, 0, 0});
        casts = true;
      }
      if (casts) casterBounds.unite(world);
    }
    if (o.frustumCulling && !boundsInFrustum(frustum, world)) {
      list.culled += static_cast<int>(mesh.submeshes.size());
      return true;
    }
    if (shadows && node.receiveShadow) receiverBounds.unite(world);
    GpuGeometry& gpu = o.resources.geometry(mesh.geometry, o.overlay);
    const glm::vec3 eye = math::transformPoint(boundsCenter(world), camera.viewMatrix);
    for (const auto& sub : mesh.submeshes) {
      const Material* m = material(sub);
      // A shadow catcher shows nothing but shadows.
      if (m->shadowCatcher && !shadows) continue;
      DrawItem item{&node, &mesh, &sub, m, &gpu, nullptr, 0, eye.z};
      (m->transparent() ? list.transparent : list.items).push_back(item);
    }
    return true;
  });
  // The casting light becomes light 0 of its kind, before the programs count the lights.
  if (shadows) list.shadow = planShadow(list.lights, receiverBounds, casterBounds, o.shadowMapSize);
  if (!list.shadow) list.casters.clear();
  // One program per light count: the shaders loop over exactly the lights there are.
  LightCounts counts{0, 0, 0};
  for (const auto& l : list.lights) {
    if (l.light->kind == LightKind::Ambient) continue;
    const int k = l.light->kind == LightKind::Directional ? 0 : l.light->kind == LightKind::Point ? 1 : 2;
    counts[k] = std::min(counts[k] + 1, MAX_LIGHTS);
  }
  const DrawSettings settings{o.mode, o.wireframe, counts, camera.projection == Projection::Orthographic};
  DrawSettings receiving = settings, depth = settings;
  receiving.shadows = list.shadow ? list.shadow->kind : 0;
  depth.depth = true;
  const auto assign = [&](DrawItem& item, const DrawSettings& how) {
    const int triangles = static_cast<int>(std::min<std::int64_t>(item.submesh->count / 3, std::numeric_limits<int>::max()));
    auto& entry = o.programs.forDraw(*item.mesh->geometry, *item.material, triangles, how, o.programSettings);
    item.program = entry.program.get();
    item.programId = entry.id;
  };
  for (auto* items : {&list.items, &list.transparent}) {
    for (auto& item : *items) {
      assign(item, item.node->receiveShadow ? receiving : settings);
      // Uploads happen here, before the draws: creating a texture binds behind the cache.
      for (const auto& [slot, source] : item.material->maps) o.resources.texture(source, o.textureSettings);
      if (!o.programs.stages().empty() && item.program->samplerUnit("uHeightMap") >= 0) o.resources.heightMap();
    }
  }
  for (auto& item : list.casters) assign(item, depth);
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

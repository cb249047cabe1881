// Mirrors src/scene/deform.ts: a deformed mesh's vertices on the CPU, its blend shapes at
// their weights now, then its skin, as the FBX SDK and ufbx evaluate them. Each vertex moves
// by Σ wᵢ · Bᵢ · Tᵢ (Bᵢ its bone's world matrix now, Tᵢ the cluster's bind transform),
// weights normalised; a vertex no bone holds stays put. Both cores round each step to float
// where gl-matrix does, so they pose a clip to the same vertices.
#pragma once
#include <glm/glm.hpp>

#include "scene/mesh.h"
#include "scene/node.h"

namespace valo {

/** Whether the mesh changes with its bones or its blend-shape weights. */
bool isDeformable(const Mesh& mesh);

/**
 * Rewrites the mesh's geometry from its base: blend shapes at mesh.morphWeights, then the
 * skin from its bones' world matrices, in the space of the node that draws it (world matrix
 * `meshWorld`). Returns false where the mesh is not deformable.
 */
bool deformMesh(Mesh& mesh, const glm::mat4& meshWorld);

/** Every deformable mesh under `root` rewritten for the current world matrices (update them first); how many. */
int deformAll(Node& root);

}  // namespace valo

// Mirrors src/render/draw-paths.ts: a material's state applied in one place (setMaterial),
// then one of the draw paths, a table with an entry for each way a submesh is drawn.
#pragma once
#include "gl/state.h"
#include "render/draw_list.h"
#include "render/resources.h"

namespace valo {

enum class DrawPath { Stages, Wireframe, Single };

/** The user's stages draw whole meshes (patches where they tessellate); the overlay its expanded copy. */
DrawPath drawPathOf(bool stages, bool overlay);

struct DrawContext {
  StateCache& state;
  GpuResources& resources;
  TextureSettings textures;
  /** This frame's shadow map (render/shadows.h), which receiving programs sample as uShadowMap; 0 for none. */
  GLuint shadowMap = 0;
};

/** The program in use, faces culled and their winding, the material's colours and maps. */
void setMaterial(DrawContext& c, const DrawItem& item);
/** Its material, its node's matrices, then its path. */
void drawItem(DrawContext& c, const DrawItem& item, DrawPath path);
/** Draws a caster's depth in the shadow pass (render/shadows.h): its depth program, placed, the faces the light sees (both of a double-sided material's). */
void drawDepth(DrawContext& c, const DrawItem& item);

}  // namespace valo

#include "render/draw_paths.h"

#include <algorithm>
#include <array>

#include "scene/math.h"

namespace valo {

DrawPath drawPathOf(bool stages, bool overlay) {
  if (stages) return DrawPath::Stages;
  return overlay ? DrawPath::Wireframe : DrawPath::Single;
}

namespace {

/** Back faces culled unless the material is double-sided, and which winding is in front. */
void setFaces(StateCache& state, const DrawItem& item) {
  state.enable(Capability::CullFace, !item.material->doubleSided);
  if (!item.material->doubleSided) state.cullFace(GL_BACK);
  // A mirroring transform flips the winding of every triangle.
  state.frontFace(math::determinant(item.node->normalMatrix) < 0 ? GL_CW : GL_CCW);
}

}  // namespace

void setMaterial(DrawContext& c, const DrawItem& item) {
  Program& p = *item.program;
  const Material& m = *item.material;
  auto& state = c.state;
  state.useProgram(p.handle());
  setFaces(state, item);
  int uploads = 0;
  uploads += p.setUniform("uAmbientColor", &m.ambient[0], 3);
  uploads += p.setUniform("uDiffuseColor", &m.diffuse[0], 3);
  uploads += p.setUniform("uSpecularColor", &m.specular[0], 3);
  uploads += p.setUniform("uEmissiveColor", &m.emissive[0], 3);
  uploads += p.setUniform("uShininess", std::max(m.shininess, 1e-3f));
  uploads += p.setUniform("uOpacity", m.opacity);
  uploads += p.setUniform("uDoubleSided", m.doubleSided ? 1 : 0);
  state.stats.uniformUploads += uploads;
  state.stats.glCalls += uploads;
  for (const auto& s : MAP_SLOTS) {
    const auto it = m.maps.find(s.slot);
    const int unit = p.samplerUnit(s.sampler);
    // Samplers the program compiled out are not bound at all.
    if (it == m.maps.end() || unit < 0) continue;
    state.bindTexture(static_cast<GLuint>(unit), GL_TEXTURE_2D, c.resources.texture(it->second, c.textures).handle());
  }
  const int shadowUnit = p.samplerUnit("uShadowMap");
  if (c.shadowMap && shadowUnit >= 0) state.bindTexture(static_cast<GLuint>(shadowUnit), GL_TEXTURE_2D, c.shadowMap);
}

namespace {

void drawElements(StateCache& state, const DrawItem& item, GLenum primitive) {
  state.bindVertexArray(item.gpu->vao->handle());
  const int bytes = item.gpu->indices->indexType() == GL_UNSIGNED_INT ? 4 : 2;
  state.drawElements(primitive, static_cast<GLsizei>(item.submesh->count), item.gpu->indices->indexType(), static_cast<std::size_t>(item.submesh->start) * bytes);
}

using PathFn = void (*)(DrawContext&, const DrawItem&);

// One entry per DrawPath, in its order.
const std::array<PathFn, 3> DRAW_PATHS = {
    // The user's stages: the height texture they may sample, and patches of three where they tessellate.
    [](DrawContext& c, const DrawItem& item) {
      Program& p = *item.program;
      const int unit = p.samplerUnit("uHeightMap");
      if (unit >= 0) c.state.bindTexture(static_cast<GLuint>(unit), GL_TEXTURE_2D, c.resources.heightMap().handle());
      GLenum primitive = GL_TRIANGLES;
#ifndef VALO_GLES
      // A geometry shader's gl_PointSize counts, as it always does in WebGL2.
      c.state.enable(Capability::ProgramPointSize, true);
      const auto& st = p.stages();
      if (std::find(st.begin(), st.end(), ShaderStage::TessControl) != st.end() || std::find(st.begin(), st.end(), ShaderStage::TessEvaluation) != st.end()) {
        c.state.patchVertices(3);
        primitive = GL_PATCHES;
      }
#endif
      drawElements(c.state, item, primitive);
    },
    // Expanded, unindexed copies with barycentrics (render/wireframe.h).
    [](DrawContext& c, const DrawItem& item) {
      c.state.bindVertexArray(item.gpu->wireVao->handle());
      c.state.drawArrays(GL_TRIANGLES, static_cast<GLint>(item.submesh->start), static_cast<GLsizei>(item.submesh->count));
    },
    [](DrawContext& c, const DrawItem& item) { drawElements(c.state, item, GL_TRIANGLES); },
};

}  // namespace

namespace {

/** The node's matrices. */
void setPlacement(StateCache& state, const DrawItem& item) {
  Program& p = *item.program;
  int uploads = 0;
  uploads += p.setUniform("uModel", &item.node->worldMatrix[0][0], 16);
  uploads += p.setUniform("uNormalMatrix", &item.node->normalMatrix[0][0], 9);
  state.stats.uniformUploads += uploads;
  state.stats.glCalls += uploads;
}

}  // namespace

void drawItem(DrawContext& c, const DrawItem& item, DrawPath path) {
  setMaterial(c, item);
  setPlacement(c.state, item);
  DRAW_PATHS[static_cast<std::size_t>(path)](c, item);
}

void drawDepth(DrawContext& c, const DrawItem& item) {
  c.state.useProgram(item.program->handle());
  setFaces(c.state, item);
  setPlacement(c.state, item);
  drawElements(c.state, item, GL_TRIANGLES);
}

}  // namespace valo

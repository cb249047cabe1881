#include "render/renderer.h"

#include <iostream>

#include "render/draw_paths.h"
#include "scene/math.h"

namespace valo {

Renderer::Renderer(std::string shaderDir) : programs_(std::move(shaderDir), state), resources_(state) {
  frameBuffer_ = std::make_unique<Buffer>(BufferKind::Uniform, nullptr, FRAME_BYTES);
  shadowBlock_ = std::make_unique<Buffer>(BufferKind::Uniform, nullptr, FRAME_BYTES);
  // What attributes read when a mesh lacks them: white colour, +Z normal, no edges.
  glVertexAttrib4f(ATTRIBUTE_LOCATIONS.at("aColor"), 1, 1, 1, 1);
  glVertexAttrib3f(ATTRIBUTE_LOCATIONS.at("aNormal"), 0, 0, 1);
  glVertexAttrib2f(ATTRIBUTE_LOCATIONS.at("aUv"), 0, 0);
  glVertexAttrib2f(ATTRIBUTE_LOCATIONS.at("aUv2"), 0, 0);
  glVertexAttrib3f(ATTRIBUTE_LOCATIONS.at("aBarycentric"), 1, 1, 1);
}

Renderer::~Renderer() = default;

Program& Renderer::program(LightingMode m, bool wire, const LightCounts& lights, int maps) {
  return *programs_.get(programs_.variant(m, wire, lights, maps), programSettings()).program;
}

void Renderer::setStages(std::vector<ShaderFile> files) {
  programs_.setStages(std::move(files), mode, programSettings());
#ifndef VALO_GLES
  if (programs_.stages().empty()) state.enable(Capability::ProgramPointSize, false);
#endif
}

std::size_t Renderer::gpuBytes() const {
  // The two Frame blocks and the resources, as the TS core's resources count them.
  return frameBuffer_->byteLength() + shadowBlock_->byteLength() + resources_.bytes();
}

void Renderer::release(const Node& node) { resources_.release(node); }
void Renderer::release(const Mesh& mesh) { resources_.release(mesh); }
void Renderer::release(const Geometry& geometry) { resources_.release(geometry); }
void Renderer::release(const TextureSource& texture) { resources_.release(texture); }

DrawList Renderer::startFrame(Scene& scene, Camera& camera, Framebuffer* target, int width, int height) {
  if (target) {
    width = target->width();
    height = target->height();
  }
  stats.culled = 0;
  const bool overlay = wireframe && programs_.stages().empty();
  // Shadows darken the per-fragment modes' lights, drawn with the mode's own shaders.
  const int shadowSize = shadows && perFragment(mode) && programs_.stages().empty() ? shadowMapSize : 0;
  DrawList list = collectDraws(scene, camera, width, height, {frustumCulling, mode, wireframe, overlay, resources_, programs_, programSettings(), textureSettings(), shadowSize});
  sortDraws(list);
  drawShadows(list);

  FrameSettings fs;
  fs.srgbOutput = srgbOutput;
  fs.wireframeColor = wireframeColor;
  fs.wireframeWidth = wireframeWidth;
  fs.viewport[0] = width;
  fs.viewport[1] = height;
  if (list.shadow) {
    fs.shadowMatrix = &list.shadow->matrix;
    fs.shadowParams = &list.shadow->params;
  }
  const int dropped = packFrame(frameData_, camera, list.lights, fs);
  if (dropped && !warnedLights_) {
    warnedLights_ = true;
    std::cerr << "valo: the scene has more lights of one kind than the " << MAX_LIGHTS << " the shaders take; " << dropped << " were left out.\n";
  }
  if (!frameValid_ || frameData_ != frameUploaded_) {
    frameBuffer_->update(frameData_.data(), FRAME_BYTES);
    frameUploaded_ = frameData_;
    frameValid_ = true;
    ++state.stats.bufferUploads;
    ++state.stats.glCalls;
    state.reset();  // the upload bound the uniform buffer target
  }
  beginFrame(state, *frameBuffer_, FRAME_BINDING, target, width, height, background);
  stats.culled = list.culled;
  return list;
}

void Renderer::drawShadows(const DrawList& list) {
  if (!list.shadow) return;
  shadowMap(shadowTarget_, shadowMapSize);
  state.reset();  // a new map bound its own objects
  DrawContext c{state, resources_, textureSettings()};
  drawShadowPass(state, *shadowTarget_, *shadowBlock_, FRAME_BINDING, *list.shadow, [&] {
    for (const auto& item : list.casters) drawDepth(c, item);
  });
}

void Renderer::render(Scene& scene, Camera& camera, Framebuffer* target, int width, int height) {
  const GLStats before = state.stats;
  const int w = target ? target->width() : width, h = target ? target->height() : height;
  Framebuffer* drawTarget = target;
  if (antialias && (!target || target->samples() == 1)) {
    if (!msaa_ || msaa_->width() != w || msaa_->height() != h) {
      msaa_.reset();
      msaa_ = std::make_unique<Framebuffer>(w, h, true, MSAA_SAMPLES);
      state.reset();  // the constructor bound its own objects
    }
    if (msaa_->samples() > 1) drawTarget = msaa_.get();
  }
  DrawList list = startFrame(scene, camera, drawTarget, w, h);
  DrawContext c{state, resources_, textureSettings(), list.shadow ? shadowTarget_->depthMap() : 0u};
  const DrawPath path = drawPathOf(!programs_.stages().empty(), wireframe && programs_.stages().empty());
  state.enable(Capability::Blend, false);
  for (const auto& item : list.items) drawItem(c, item, path);
  if (!list.transparent.empty()) transparentDraws(state, [&] {
      for (const auto& item : list.transparent) drawItem(c, item, path);
    });
  if (drawTarget != target) {
    drawTarget->resolve(target ? target->handle() : 0);
    state.reset();  // the blit bound both framebuffers and changed the scissor and colour mask
  }

  GLStats frame;
  const GLStats& now = state.stats;
#define VALO_DELTA(f) frame.f = now.f - before.f
  VALO_DELTA(drawCalls); VALO_DELTA(triangles); VALO_DELTA(programBinds); VALO_DELTA(vertexArrayBinds); VALO_DELTA(bufferBinds);
  VALO_DELTA(textureBinds); VALO_DELTA(framebufferBinds); VALO_DELTA(uniformUploads); VALO_DELTA(bufferUploads); VALO_DELTA(stateChanges);
  VALO_DELTA(glCalls); VALO_DELTA(skipped);
#undef VALO_DELTA
  static_cast<GLStats&>(stats) = frame;
  stats.objects = static_cast<int>(list.items.size() + list.transparent.size());
}

#ifndef VALO_GLES
void Renderer::renderTriangleIds(Scene& scene, Camera& camera, Framebuffer& target) {
  if (!idProgram_) {
    ProgramOptions o;
    o.defines = {{"MODE", "3"}, {"WIREFRAME", "0"}};
    o.includes = programs_.includes();
    o.label = "triangle ids";
    o.attributeLocations = ATTRIBUTE_LOCATIONS;
    o.blockBindings = {{"Frame", FRAME_BINDING}};
    idProgram_ = std::make_unique<Program>(std::vector<ShaderFile>{programs_.meshFiles()[0], {"triangle_id.frag", readTextFile(VALO_NATIVE_SHADER_DIR "/triangle_id.frag")}}, o);
    state.reset();
  }
  const auto background = this->background;
  this->background = {0, 0, 0, 0};
  DrawList list = startFrame(scene, camera, &target, 0, 0);
  this->background = background;
  auto& items = list.items;
  items.insert(items.end(), list.transparent.begin(), list.transparent.end());
  state.enable(Capability::Blend, false);
  state.useProgram(idProgram_->handle());
  int id = 0;
  for (const auto& item : items) {
    state.enable(Capability::CullFace, !item.material->doubleSided);
    if (!item.material->doubleSided) state.cullFace(GL_BACK);
    state.frontFace(math::determinant(item.node->normalMatrix) < 0 ? GL_CW : GL_CCW);
    idProgram_->setUniform("uModel", &item.node->worldMatrix[0][0], 16);
    idProgram_->setUniform("uNormalMatrix", &item.node->normalMatrix[0][0], 9);
    idProgram_->setUniform("uDrawId", ++id);
    state.bindVertexArray(item.gpu->vao->handle());
    const int bytes = item.gpu->indices->indexType() == GL_UNSIGNED_INT ? 4 : 2;
    state.drawElements(GL_TRIANGLES, static_cast<GLsizei>(item.submesh->count), item.gpu->indices->indexType(), static_cast<std::size_t>(item.submesh->start) * bytes);
  }
}
#endif

}  // namespace valo

#include "gl/state.h"

namespace valo {

namespace {

GLenum capEnum(Capability c) {
  switch (c) {
    case Capability::DepthTest: return GL_DEPTH_TEST;
    case Capability::Blend: return GL_BLEND;
    case Capability::CullFace: return GL_CULL_FACE;
    case Capability::ScissorTest: return GL_SCISSOR_TEST;
    case Capability::StencilTest: return GL_STENCIL_TEST;
    case Capability::PolygonOffsetFill: return GL_POLYGON_OFFSET_FILL;
#ifndef VALO_GLES
    case Capability::ProgramPointSize: return GL_PROGRAM_POINT_SIZE;
#endif
  }
  return GL_DEPTH_TEST;
}

// Keys for the plain-value state, like the TS cache's string keys.
enum ValueKey { kDepthFunc, kDepthMask, kCullFace, kFrontFace, kViewport, kClearColor, kBlendFunc, kBlendEquation, kPatchVertices, kPolygonOffset };

}  // namespace

void StateCache::reset() {
  program_.clear();
  vertexArray_.clear();
  buffers_.clear();
  framebuffers_.clear();
  bufferBases_.clear();
  activeUnit_ = 0;
  textures_.clear();
  caps_.clear();
  values_.clear();
}

template <typename T>
bool StateCache::changed(std::map<int, T>& known, int key, const T& value) {
  const auto it = known.find(key);
  if (it != known.end() && it->second == value) {
    ++stats.skipped;
    return false;
  }
  known[key] = value;
  return true;
}

void StateCache::real(int& counter) {
  ++counter;
  ++stats.glCalls;
}

void StateCache::useProgram(GLuint p) {
  if (changed(program_, 0, p)) glUseProgram(p), real(stats.programBinds);
}

void StateCache::bindVertexArray(GLuint vao) {
  if (changed(vertexArray_, 0, vao)) glBindVertexArray(vao), real(stats.vertexArrayBinds);
}

void StateCache::bindBuffer(GLenum target, GLuint buffer) {
  // The element array binding belongs to the bound vertex array, so it is never cached.
  if (target == GL_ELEMENT_ARRAY_BUFFER || changed(buffers_, static_cast<int>(target), buffer)) glBindBuffer(target, buffer), real(stats.bufferBinds);
}

void StateCache::bindTexture(GLuint unit, GLenum target, GLuint texture) {
  if (!changed(textures_, static_cast<int>(unit * 0x10000 + target), texture)) return;
  if (activeUnit_ != unit) {
    activeUnit_ = unit;
    glActiveTexture(GL_TEXTURE0 + unit);
    real(stats.stateChanges);
  }
  glBindTexture(target, texture);
  real(stats.textureBinds);
}

void StateCache::bindFramebuffer(GLenum target, GLuint fb) {
  if (changed(framebuffers_, static_cast<int>(target), fb)) glBindFramebuffer(target, fb), real(stats.framebufferBinds);
}

void StateCache::enable(Capability cap, bool on) {
  if (!changed(caps_, static_cast<int>(cap), on)) return;
  on ? glEnable(capEnum(cap)) : glDisable(capEnum(cap));
  real(stats.stateChanges);
}

void StateCache::depthFunc(GLenum f) {
  if (changed(values_, kDepthFunc, {static_cast<float>(f), 0, 0, 0})) glDepthFunc(f), real(stats.stateChanges);
}

void StateCache::depthMask(bool on) {
  if (changed(values_, kDepthMask, {on ? 1.f : 0.f, 0, 0, 0})) glDepthMask(on ? GL_TRUE : GL_FALSE), real(stats.stateChanges);
}

void StateCache::cullFace(GLenum mode) {
  if (changed(values_, kCullFace, {static_cast<float>(mode), 0, 0, 0})) glCullFace(mode), real(stats.stateChanges);
}

void StateCache::frontFace(GLenum mode) {
  if (changed(values_, kFrontFace, {static_cast<float>(mode), 0, 0, 0})) glFrontFace(mode), real(stats.stateChanges);
}

void StateCache::viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  if (changed(values_, kViewport, {static_cast<float>(x), static_cast<float>(y), static_cast<float>(w), static_cast<float>(h)})) glViewport(x, y, w, h), real(stats.stateChanges);
}

void StateCache::polygonOffset(float factor, float units) {
  if (changed(values_, kPolygonOffset, {factor, units, 0, 0})) glPolygonOffset(factor, units), real(stats.stateChanges);
}

void StateCache::clearColor(float r, float g, float b, float a) {
  if (changed(values_, kClearColor, {r, g, b, a})) glClearColor(r, g, b, a), real(stats.stateChanges);
}

void StateCache::blendFunc(GLenum srcRGB, GLenum dstRGB, GLenum srcA, GLenum dstA) {
  if (changed(values_, kBlendFunc, {static_cast<float>(srcRGB), static_cast<float>(dstRGB), static_cast<float>(srcA), static_cast<float>(dstA)})) {
    glBlendFuncSeparate(srcRGB, dstRGB, srcA, dstA);
    real(stats.stateChanges);
  }
}

void StateCache::blendEquation(GLenum mode) {
  if (changed(values_, kBlendEquation, {static_cast<float>(mode), 0, 0, 0})) glBlendEquation(mode), real(stats.stateChanges);
}

void StateCache::bindBufferBase(GLenum target, GLuint index, GLuint buffer) {
  if (changed(bufferBases_, static_cast<int>(target * 64 + index), buffer)) glBindBufferBase(target, index, buffer), real(stats.bufferBinds);
}

#ifndef VALO_GLES
void StateCache::patchVertices(GLint n) {
  if (changed(values_, kPatchVertices, {static_cast<float>(n), 0, 0, 0})) glPatchParameteri(GL_PATCH_VERTICES, n), real(stats.stateChanges);
}
#endif

void StateCache::clear(GLbitfield mask) {
  glClear(mask);
  ++stats.glCalls;
}

void StateCache::drawArrays(GLenum mode, GLint first, GLsizei count) {
  glDrawArrays(mode, first, count);
  real(stats.drawCalls);
  if (mode == GL_TRIANGLES) stats.triangles += count / 3;
}

void StateCache::drawElements(GLenum mode, GLsizei count, GLenum type, std::size_t offsetBytes) {
  glDrawElements(mode, count, type, reinterpret_cast<const void*>(offsetBytes));
  real(stats.drawCalls);
#ifndef VALO_GLES
  if (mode == GL_PATCHES) stats.triangles += count / 3;
#endif
  if (mode == GL_TRIANGLES) stats.triangles += count / 3;
}

}  // namespace valo

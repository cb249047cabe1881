// Mirrors src/gl/state.ts: every bind and state change goes through one cache that compares
// with what GL already has, calls GL only on a change, and counts each real call.
#pragma once
#include "gl/gl.h"

#include <array>
#include <map>
#include <utility>

#include "gl/stats.h"

namespace valo {

enum class Capability {
  DepthTest, Blend, CullFace, ScissorTest, StencilTest, PolygonOffsetFill,
#ifndef VALO_GLES
  /** gl_PointSize from the shaders (always on in WebGL2); desktop GL only. */
  ProgramPointSize,
#endif
};

class StateCache {
 public:
  GLStats stats;

  /** Forget everything: GL is back at its defaults (a new context, or foreign GL use). */
  void reset();

  void useProgram(GLuint program);
  void bindVertexArray(GLuint vao);
  void bindBuffer(GLenum target, GLuint buffer);
  void bindTexture(GLuint unit, GLenum target, GLuint texture);
  void bindFramebuffer(GLenum target, GLuint framebuffer);
  void enable(Capability cap, bool on);
  void depthFunc(GLenum func);
  void depthMask(bool on);
  void cullFace(GLenum mode);
  void frontFace(GLenum mode);
  void viewport(GLint x, GLint y, GLsizei w, GLsizei h);
  void clearColor(float r, float g, float b, float a);
  void polygonOffset(float factor, float units);
  void blendFunc(GLenum srcRGB, GLenum dstRGB, GLenum srcA, GLenum dstA);
  void blendEquation(GLenum mode);
  void bindBufferBase(GLenum target, GLuint index, GLuint buffer);
#ifndef VALO_GLES
  /** GL_PATCH_VERTICES; desktop GL only. */
  void patchVertices(GLint n);
#endif
  void clear(GLbitfield mask);
  /** GL_PATCHES count as triangles too: the renderer's patches are its triangles, three vertices each. */
  void drawElements(GLenum mode, GLsizei count, GLenum type, std::size_t offsetBytes);
  void drawArrays(GLenum mode, GLint first, GLsizei count);

 private:
  template <typename T>
  bool changed(std::map<int, T>& known, int key, const T& value);
  void real(int& counter);

  std::map<int, GLuint> program_, vertexArray_, buffers_, framebuffers_, bufferBases_;
  // GL starts on unit 0; switching units is bookkeeping, not counted as a skip (as in TS).
  GLuint activeUnit_ = 0;
  std::map<int, GLuint> textures_;
  std::map<int, bool> caps_;
  std::map<int, std::array<float, 4>> values_;
};

}  // namespace valo

// Mirrors src/gl/framebuffer.ts: an RGBA8 colour texture (or, multisampled, a renderbuffer)
// and a depth-stencil renderbuffer; or, for a shadow map, a depth texture alone.
#pragma once
#include "gl/gl.h"

#include <cstdint>
#include <vector>

namespace valo {

/** Picks the depth-only constructor: a DEPTH_COMPONENT24 texture and no colour (the TS core's `depthTexture`). */
struct DepthTexture {};

class Framebuffer {
 public:
  /** A depth texture that shaders read as a sampler2DShadow (compared with GL_LEQUAL, the four texels about a lookup filtered): a shadow map. */
  Framebuffer(int width, int height, DepthTexture);
  /** `samples` above 1 makes the colour a multisampled renderbuffer (at most GL_MAX_SAMPLES), reached through resolve(). */
  Framebuffer(int width, int height, bool depthStencil = true, int samples = 1);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind() const;
  GLuint handle() const { return handle_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  /** The depth texture of a DepthTexture target, else 0. */
  GLuint depthMap() const { return depthMap_; }
  /** RGBA8, top row first (as PNG files and the TS core's readPixels give it); a multisampled one resolved first. */
  std::vector<std::uint8_t> readPixels() const;
  /** Copies the colour into the framebuffer `target` (0: the default one) of the same size; multisampled, each pixel the mean of its samples. */
  void resolve(GLuint target) const;

 private:
  /** A texture of the target's size, clamped at its edges, attached to the bound framebuffer. */
  GLuint attachTexture(GLenum format, GLenum attachment, GLenum filter);
  void checkComplete() const;

  GLuint handle_ = 0, color_ = 0, colorBuffer_ = 0, depth_ = 0, depthMap_ = 0;
  int width_, height_, samples_ = 1;
};

}  // namespace valo

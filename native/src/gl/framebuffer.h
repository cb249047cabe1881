// Mirrors src/gl/framebuffer.ts: an RGBA8 colour texture (or, multisampled, a renderbuffer)
// and a depth-stencil renderbuffer.
#pragma once
#include "gl/gl.h"

#include <cstdint>
#include <vector>

namespace valo {

class Framebuffer {
 public:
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
  /** RGBA8, top row first (as PNG files and the TS core's readPixels give it); a multisampled one resolved first. */
  std::vector<std::uint8_t> readPixels() const;
  /** Copies the colour into the framebuffer `target` (0: the default one) of the same size; multisampled, each pixel the mean of its samples. */
  void resolve(GLuint target) const;

 private:
  GLuint handle_ = 0, color_ = 0, colorBuffer_ = 0, depth_ = 0;
  int width_, height_, samples_ = 1;
};

}  // namespace valo

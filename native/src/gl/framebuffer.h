// Mirrors src/gl/framebuffer.ts: an RGBA8 colour texture and a depth-stencil renderbuffer.
#pragma once
#include "gl/gl.h"

#include <cstdint>
#include <vector>

namespace valo {

class Framebuffer {
 public:
  Framebuffer(int width, int height, bool depthStencil = true);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind() const;
  GLuint handle() const { return handle_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /** RGBA8, top row first (as PNG files and the TS core's readPixels give it). */
  std::vector<std::uint8_t> readPixels() const;

 private:
  GLuint handle_ = 0, color_ = 0, depth_ = 0;
  int width_, height_;
};

}  // namespace valo

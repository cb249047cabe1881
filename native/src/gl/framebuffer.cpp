#include "gl/framebuffer.h"

#include <algorithm>
#include <string>

#include "errors.h"

namespace valo {

Framebuffer::Framebuffer(int width, int height, bool depthStencil) : width_(width), height_(height) {
  glGenTextures(1, &color_);
  glBindTexture(GL_TEXTURE_2D, color_);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width, height);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &handle_);
  glBindFramebuffer(GL_FRAMEBUFFER, handle_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  if (depthStencil) {
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw ValoError("FRAMEBUFFER_INCOMPLETE", "offscreen framebuffer " + std::to_string(width) + "x" + std::to_string(height) + " is incomplete.");
  }
}

Framebuffer::~Framebuffer() {
  if (handle_) glDeleteFramebuffers(1, &handle_);
  if (color_) glDeleteTextures(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, handle_);
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> Framebuffer::readPixels() const {
  std::vector<std::uint8_t> raw(static_cast<size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, handle_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  // GL's rows run bottom-up.
  std::vector<std::uint8_t> out(raw.size());
  const size_t row = static_cast<size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y) std::copy_n(raw.begin() + static_cast<long>(y * row), row, out.begin() + static_cast<long>((height_ - 1 - y) * row));
  return out;
}

}  // namespace valo

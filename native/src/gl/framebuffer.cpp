#include "gl/framebuffer.h"

#include <algorithm>
#include <string>

#include "errors.h"

namespace valo {

Framebuffer::Framebuffer(int width, int height, bool depthStencil) : width_(width), height_(height) {
  glCreateTextures(GL_TEXTURE_2D, 1, &color_);
  glTextureStorage2D(color_, 1, GL_RGBA8, width, height);
  glCreateFramebuffers(1, &handle_);
  glNamedFramebufferTexture(handle_, GL_COLOR_ATTACHMENT0, color_, 0);
  if (depthStencil) {
    glCreateRenderbuffers(1, &depth_);
    glNamedRenderbufferStorage(depth_, GL_DEPTH24_STENCIL8, width, height);
    glNamedFramebufferRenderbuffer(handle_, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  }
  if (glCheckNamedFramebufferStatus(handle_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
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

#include "gl/framebuffer.h"

#include <algorithm>
#include <string>

#include "errors.h"

namespace valo {

Framebuffer::Framebuffer(int width, int height, bool depthStencil, int samples) : width_(width), height_(height) {
  GLint most = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &most);
  samples_ = std::max(1, std::min(samples, static_cast<int>(most)));
  glGenFramebuffers(1, &handle_);
  if (samples_ > 1) {
    glGenRenderbuffers(1, &colorBuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, handle_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
  } else {
    color_ = attachTexture(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_LINEAR);
  }
  if (depthStencil) {
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    if (samples_ > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width, height);
    else glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  }
  checkComplete();
}

Framebuffer::Framebuffer(int width, int height, DepthTexture) : width_(width), height_(height) {
  glGenFramebuffers(1, &handle_);
  depthMap_ = attachTexture(GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, depthMap_);
  // Read as a sampler2DShadow: the four texels about a lookup compared with the reference, and filtered.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  const GLenum none = GL_NONE;
  glDrawBuffers(1, &none);
  glReadBuffer(GL_NONE);
  checkComplete();
}

GLuint Framebuffer::attachTexture(GLenum format, GLenum attachment, GLenum filter) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, format, width_, height_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
  if (filter == GL_NEAREST) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, handle_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture, 0);
  return texture;
}

void Framebuffer::checkComplete() const {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw ValoError("FRAMEBUFFER_INCOMPLETE", "offscreen framebuffer " + std::to_string(width_) + "x" + std::to_string(height_) + " is incomplete.");
  }
}

Framebuffer::~Framebuffer() {
  if (handle_) glDeleteFramebuffers(1, &handle_);
  if (color_) glDeleteTextures(1, &color_);
  if (colorBuffer_) glDeleteRenderbuffers(1, &colorBuffer_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  if (depthMap_) glDeleteTextures(1, &depthMap_);
}

void Framebuffer::resolve(GLuint target) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, handle_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // The resolved frame is the one bound afterwards, for reading and drawing alike.
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, handle_);
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> Framebuffer::readPixels() const {
  if (samples_ > 1) {
    const Framebuffer single(width_, height_, false);
    resolve(single.handle());
    return single.readPixels();
  }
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

// A headless desktop OpenGL 4.5 core context: EGL on Mesa's surfaceless platform
// (llvmpipe without a GPU). Render into framebuffer objects; there is no window.
#pragma once
#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace valo {

class EglContext {
 public:
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace valo

#include <gtest/gtest.h>

#include "gl/egl_context.h"
#include "gl/state.h"

using namespace valo;

TEST(StateCache, SkipsRedundantCallsAndCountsRealOnes) {
  EglContext context;
  StateCache s;
  s.enable(Capability::Blend, true);
  s.enable(Capability::Blend, true);
  s.depthFunc(GL_GREATER);
  s.depthFunc(GL_GREATER);
  s.viewport(0, 0, 8, 8);
  s.viewport(0, 0, 8, 8);
  EXPECT_EQ(s.stats.stateChanges, 3);
  EXPECT_EQ(s.stats.skipped, 3);
  GLint func = 0;
  glGetIntegerv(GL_DEPTH_FUNC, &func);
  EXPECT_EQ(func, GL_GREATER);
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
  s.reset();
  s.depthFunc(GL_GREATER);
  EXPECT_EQ(s.stats.stateChanges, 4);  // after a reset nothing is assumed
}

TEST(StateCache, TextureBindsSwitchUnitsOnlyWhenNeeded) {
  EglContext context;
  StateCache s;
  GLuint t[2];
  glGenTextures(2, t);
  s.bindTexture(0, GL_TEXTURE_2D, t[0]);
  s.bindTexture(0, GL_TEXTURE_2D, t[0]);
  s.bindTexture(1, GL_TEXTURE_2D, t[1]);
  s.bindTexture(1, GL_TEXTURE_2D, t[1]);
  EXPECT_EQ(s.stats.textureBinds, 2);
  EXPECT_EQ(s.stats.skipped, 2);       // the two repeated binds
  EXPECT_EQ(s.stats.stateChanges, 1);  // one switch to unit 1; unit 0 is GL's default
  glDeleteTextures(2, t);
}

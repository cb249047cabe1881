// The same draws as tests/gl/draw.test.ts, on desktop GL: the twin must agree.
#include <gtest/gtest.h>

#include <array>

#include "gl/buffer.h"
#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/vertex_array.h"

using namespace valo;

namespace {
ShaderFile fixture(const std::string& name) { return {name, readTextFile(std::string(VALO_FIXTURES) + "/" + name)}; }

/** x, y, z, r, g, b, a per corner: a quad from (x0, y0) to (x1, y1). */
std::array<float, 28> quad(float x0, float y0, float x1, float y1, float z, std::array<float, 4> c) {
  return {x0, y0, z, c[0], c[1], c[2], c[3], x1, y0, z, c[0], c[1], c[2], c[3], x1, y1, z, c[0], c[1], c[2], c[3], x0, y1, z, c[0], c[1], c[2], c[3]};
}

std::array<int, 4> pixel(const std::vector<std::uint8_t>& img, int width, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * width + x) * 4;
  return {img[i], img[i + 1], img[i + 2], img[i + 3]};
}
/** The flat fixture program bound to a cleared offscreen target, as in the browser suite's setup(). */
struct FlatTarget {
  EglContext context;
  Program program{{fixture("flat.vert"), fixture("flat.frag")}};
  Framebuffer fb;
  VertexLayout layout{28, {{"aPosition", 3, GL_FLOAT, false, 0}, {"aColor", 4, GL_FLOAT, false, 12}}};
  explicit FlatTarget(int size) : fb(size, size) {
    fb.bind();
    glClearColor(0, 0, 0, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    program.use();
    glUniform4f(program.uniforms().at("uTint").location, 1, 1, 1, 1);
    glUniform2f(program.uniforms().at("uOffset").location, 0, 0);
  }
};
}  // namespace

TEST(Draw, Uint16AndUint32IndicesBothDrawAndReadPixelsIsTopDown) {
  FlatTarget t(32);
  const auto& p = t.program;
  const auto& layout = t.layout;
  auto& fb = t.fb;

  const auto left = quad(-1, -1, 0, 1, 0, {1, 0, 0, 1});
  const std::array<std::uint16_t, 6> i16{0, 1, 2, 0, 2, 3};
  Buffer lv(BufferKind::Vertex, left.data(), sizeof left);
  Buffer li(BufferKind::Index, i16.data(), sizeof i16, GL_UNSIGNED_SHORT);
  VertexArray la(layout, lv, &li, p.attributes());
  la.bind();
  glDrawElements(GL_TRIANGLES, 6, li.indexType(), nullptr);

  const auto right = quad(0, -1, 1, 0, 0, {0, 0, 1, 1});  // bottom-right quarter only
  const std::array<std::uint32_t, 6> i32{0, 1, 2, 0, 2, 3};
  Buffer rv(BufferKind::Vertex, right.data(), sizeof right);
  Buffer ri(BufferKind::Index, i32.data(), sizeof i32, GL_UNSIGNED_INT);
  VertexArray ra(layout, rv, &ri, p.attributes());
  ra.bind();
  glDrawElements(GL_TRIANGLES, 6, ri.indexType(), nullptr);

  const auto img = fb.readPixels();
  EXPECT_EQ(pixel(img, 32, 8, 16), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixel(img, 32, 24, 28), (std::array<int, 4>{0, 0, 255, 255}));  // near the bottom
  EXPECT_EQ(pixel(img, 32, 24, 4), (std::array<int, 4>{0, 0, 0, 255}));     // top-right untouched
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Draw, DepthTestKeepsTheNearerSurface) {
  FlatTarget t(16);
  const auto& p = t.program;
  const auto& layout = t.layout;
  auto& fb = t.fb;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const std::array<std::uint16_t, 6> idx{0, 1, 2, 0, 2, 3};
  Buffer ib(BufferKind::Index, idx.data(), sizeof idx, GL_UNSIGNED_SHORT);
  for (const auto& [z, c] : {std::pair{-0.5f, std::array<float, 4>{0, 1, 0, 1}}, std::pair{0.5f, std::array<float, 4>{1, 0, 0, 1}}}) {
    const auto q = quad(-1, -1, 1, 1, z, c);
    Buffer vb(BufferKind::Vertex, q.data(), sizeof q);
    VertexArray va(layout, vb, &ib, p.attributes());
    va.bind();
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, nullptr);
  }
  EXPECT_EQ(pixel(fb.readPixels(), 16, 8, 8), (std::array<int, 4>{0, 255, 0, 255}));
}

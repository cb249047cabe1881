// Tessellation and geometry stages run for real on OpenGL 4.5; GL_PRIMITIVES_GENERATED
// counts what they produce.
#include <gtest/gtest.h>

#include "gl/egl_context.h"
#include "gl/program.h"

using namespace valo;

namespace {

GLuint primitivesGenerated(const Program& p, GLenum mode, GLsizei count) {
  // A surfaceless context has no default framebuffer; draws need one of their own.
  GLuint fbo = 0, color = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  GLuint vao = 0, query = 0, result = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenQueries(1, &query);
  glEnable(GL_RASTERIZER_DISCARD);
  p.use();
  glBeginQuery(GL_PRIMITIVES_GENERATED, query);
  glDrawArrays(mode, 0, count);
  glEndQuery(GL_PRIMITIVES_GENERATED);
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &result);
  glDisable(GL_RASTERIZER_DISCARD);
  glDeleteQueries(1, &query);
  glDeleteVertexArrays(1, &vao);
  glDeleteRenderbuffers(1, &color);
  glDeleteFramebuffers(1, &fbo);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  return result;
}

const char* kVert = "void main() { gl_Position = vec4(float(gl_VertexID), 0.0, 0.0, 1.0); }\n";
const char* kFrag = "out vec4 o;\nvoid main() { o = vec4(1.0); }\n";

}  // namespace

TEST(Stages, ATessellatedQuadPatchMakesTheExpectedTriangles) {
  EglContext context;
  const std::string tesc =
      "layout(vertices = 4) out;\n"
      "uniform float uLevel;\n"
      "void main() {\n"
      "  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
      "  if (gl_InvocationID == 0) {\n"
      "    gl_TessLevelOuter[0] = uLevel; gl_TessLevelOuter[1] = uLevel;\n"
      "    gl_TessLevelOuter[2] = uLevel; gl_TessLevelOuter[3] = uLevel;\n"
      "    gl_TessLevelInner[0] = uLevel; gl_TessLevelInner[1] = uLevel;\n"
      "  }\n"
      "}\n";
  const std::string tese =
      "layout(quads, equal_spacing, ccw) in;\n"
      "void main() { gl_Position = vec4(gl_TessCoord.xy, 0.0, 1.0); }\n";
  Program p({{"p.vert", kVert}, {"p.tesc", tesc}, {"p.tese", tese}, {"p.frag", kFrag}});
  ASSERT_EQ(p.stages().size(), 4u);
  glPatchParameteri(GL_PATCH_VERTICES, 4);
  for (int level : {1, 2, 3, 7}) {
    p.use();
    glUniform1f(p.uniforms().at("uLevel").location, static_cast<float>(level));
    // Equal spacing with every level n: an n × n grid of quads, two triangles each.
    EXPECT_EQ(primitivesGenerated(p, GL_PATCHES, 4), static_cast<GLuint>(2 * level * level)) << "level " << level;
  }
}

TEST(Stages, AGeometryShaderEmitsTwoTrianglesPerPoint) {
  EglContext context;
  const std::string geom =
      "layout(points) in;\n"
      "layout(triangle_strip, max_vertices = 4) out;\n"
      "void main() {\n"
      "  for (int i = 0; i < 4; i++) { gl_Position = gl_in[0].gl_Position + vec4(i & 1, i >> 1, 0.0, 0.0); EmitVertex(); }\n"
      "  EndPrimitive();\n"
      "}\n";
  Program p({{"g.vert", kVert}, {"g.geom", geom}, {"g.frag", kFrag}});
  EXPECT_EQ(primitivesGenerated(p, GL_POINTS, 5), 10u);
}

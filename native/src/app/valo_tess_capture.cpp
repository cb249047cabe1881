// valo-tess-capture: what the desktop GL's tessellator makes of a patch, for the WebGL2
// emulation to be checked against (src/stages/tessellator.ts). Reads one case a line,
//   <triangles|quads|isolines> <equal_spacing|fractional_even_spacing|fractional_odd_spacing> <point|lines> inner0 inner1 outer0 outer1 outer2 outer3
// and writes one JSON line a case: GL_PRIMITIVES_GENERATED and every emitted vertex's
// gl_TessCoord, captured with transform feedback on a surfaceless EGL context.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "errors.h"
#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "gl/gl.h"
#include "gl/program.h"

using namespace valo;

namespace {

/** The three stages with gl_TessCoord captured; the tess levels come from uniforms. */
Program captureProgram(const std::string& mode, const std::string& spacing, const std::string& order, bool points) {
  const std::string tesc =
      "layout(vertices = 1) out;\n"
      "uniform float uInner[2];\nuniform float uOuter[4];\n"
      "void main() {\n"
      "  gl_out[gl_InvocationID].gl_Position = vec4(0.0);\n"
      "  gl_TessLevelInner[0] = uInner[0]; gl_TessLevelInner[1] = uInner[1];\n"
      "  for (int i = 0; i < 4; i++) gl_TessLevelOuter[i] = uOuter[i];\n"
      "}\n";
  const std::string tese = "layout(" + mode + ", " + spacing + ", " + order + (points ? ", point_mode" : "") + ") in;\n" +
      "out vec3 vCoord;\nvoid main() { vCoord = gl_TessCoord; gl_Position = vec4(0.0); }\n";
  ProgramOptions o;
  o.label = "tess capture";
  o.transformFeedbackVaryings = {"vCoord"};
  return Program({{"capture.vert", "void main() { gl_Position = vec4(0.0); }\n"}, {"capture.tesc", tesc}, {"capture.tese", tese}}, o);
}

}  // namespace

int main() {
  try {
    EglContext context;
    // A surfaceless context has no default framebuffer; draws need one of their own.
    Framebuffer target(4, 4, false);
    target.bind();
    GLuint vao = 0, buffer = 0, queries[2] = {0, 0};
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer);
    // Room for the largest patch: 64 × 64 quads, two triangles of three vertices each.
    const GLsizeiptr capacity = 64 * 64 * 2 * 3 * 3 * sizeof(float) * 2;
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, capacity, nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    glGenQueries(2, queries);
    glPatchParameteri(GL_PATCH_VERTICES, 1);
    glEnable(GL_RASTERIZER_DISCARD);

    std::string line;
    while (std::getline(std::cin, line)) {
      std::istringstream in(line);
      std::string mode, spacing, kind;
      float inner[2] = {1, 1}, outer[4] = {1, 1, 1, 1};
      if (!(in >> mode >> spacing >> kind >> inner[0] >> inner[1] >> outer[0] >> outer[1] >> outer[2] >> outer[3])) {
        std::cerr << "valo-tess-capture: cannot read the case \"" << line << "\"\n";
        return 2;
      }
      // An optional last word picks the winding; ccw is GL's default.
      std::string order = "ccw";
      if (!(in >> order)) order = "ccw";
      if (order != "cw" && order != "ccw") {
        std::cerr << "valo-tess-capture: the winding must be cw or ccw in \"" << line << "\"\n";
        return 2;
      }
      const bool points = kind == "point";
      const Program program = captureProgram(mode, spacing, order, points);
      program.use();
      glUniform1fv(program.uniforms().at("uInner").location, 2, inner);
      glUniform1fv(program.uniforms().at("uOuter").location, 4, outer);
      const GLenum primitive = points ? GL_POINTS : mode == "isolines" ? GL_LINES : GL_TRIANGLES;
      glBeginQuery(GL_PRIMITIVES_GENERATED, queries[0]);
      glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, queries[1]);
      glBeginTransformFeedback(primitive);
      glDrawArrays(GL_PATCHES, 0, 1);
      glEndTransformFeedback();
      glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
      glEndQuery(GL_PRIMITIVES_GENERATED);
      GLuint generated = 0, written = 0;
      glGetQueryObjectuiv(queries[0], GL_QUERY_RESULT, &generated);
      glGetQueryObjectuiv(queries[1], GL_QUERY_RESULT, &written);
      const int perPrimitive = points ? 1 : mode == "isolines" ? 2 : 3;
      std::vector<float> coords(static_cast<size_t>(written) * perPrimitive * 3);
      if (!coords.empty()) glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(coords.size() * sizeof(float)), coords.data());
      std::printf("{\"primitives\":%u,\"written\":%u,\"coords\":[", generated, written);
      for (size_t i = 0; i < coords.size(); ++i) std::printf(i ? ",%.9g" : "%.9g", coords[i]);
      std::printf("]}\n");
      if (glGetError() != GL_NO_ERROR) {
        std::cerr << "valo-tess-capture: a GL error in case \"" << line << "\"\n";
        return 1;
      }
    }
    std::fflush(stdout);
    return 0;
  } catch (const ValoError& e) {
    std::cerr << "valo-tess-capture: " << e.what() << "\n";
    return 1;
  }
}

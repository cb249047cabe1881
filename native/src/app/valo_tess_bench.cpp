// valo-tess-bench [--patches N] [--level L] [--frames F]: the hardware tessellation
// throughput figure. On a surfaceless EGL context (llvmpipe without a GPU) it draws N
// triangle patches, spread over the unit square, through a control stage that sets every
// level to L and an evaluation stage that places each vertex from gl_TessCoord, with the
// rasterizer discarded, so only primitive generation and evaluation are timed. One warm-up
// draw, then F draws, each timed around the draw and glFinish. Prints one JSON line:
//   {"path":"hardware","device":…,"patches":N,"level":L,"trianglesPerFrame":…,
//    "ms":{"median":…,"min":…,"max":…},"trianglesPerSecond":…}
// Exit codes: 0 ok, 1 GL failed, 2 bad usage.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "errors.h"
#include "gl/buffer.h"
#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "gl/gl.h"
#include "gl/program.h"
#include "gl/vertex_array.h"

using namespace valo;

namespace {

const char* kUsage = "usage: valo-tess-bench [--patches N (4096)] [--level L (16)] [--frames F (12)]\n";

const char* kVert =
    "in vec2 aPosition;\n"
    "void main() { gl_Position = vec4(aPosition * 2.0 - 1.0, 0.0, 1.0); }\n";
const char* kTesc =
    "layout(vertices = 3) out;\n"
    "uniform float uLevel;\n"
    "void main() {\n"
    "  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
    "  if (gl_InvocationID == 0) {\n"
    "    gl_TessLevelOuter[0] = uLevel; gl_TessLevelOuter[1] = uLevel;\n"
    "    gl_TessLevelOuter[2] = uLevel; gl_TessLevelOuter[3] = uLevel;\n"
    "    gl_TessLevelInner[0] = uLevel; gl_TessLevelInner[1] = uLevel;\n"
    "  }\n"
    "}\n";
const char* kTese =
    "layout(triangles, equal_spacing, ccw) in;\n"
    "void main() {\n"
    "  gl_Position = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position + gl_TessCoord.z * gl_in[2].gl_Position;\n"
    "}\n";
const char* kFrag = "out vec4 oColor;\nvoid main() { oColor = vec4(1.0); }\n";

int positiveFlag(const std::string& flag, const char* value) {
  try {
    size_t used = 0;
    const int v = std::stoi(value, &used);
    if (used == std::string(value).size() && v >= 1) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + " is a whole number of at least 1");
}

/** N triangles on a grid over the unit square, three corners each: the lower-left half of each cell. */
std::vector<float> patchCorners(int patches) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(patches))));
  const float cell = 1.0f / static_cast<float>(columns);
  std::vector<float> out;
  out.reserve(static_cast<size_t>(patches) * 6);
  for (int i = 0; i < patches; ++i) {
    const float x = static_cast<float>(i % columns) * cell, y = static_cast<float>(i / columns) * cell;
    const float corners[6] = {x, y, x + cell, y, x, y + cell};
    out.insert(out.end(), corners, corners + 6);
  }
  return out;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  int patches = 4096, level = 16, frames = 12;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a != "--patches" && a != "--level" && a != "--frames") throw std::invalid_argument("unknown flag " + a);
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      const int v = positiveFlag(a, argv[++i]);
      (a == "--patches" ? patches : a == "--level" ? level : frames) = v;
    }
  } catch (const std::exception& e) {
    std::cerr << "valo-tess-bench: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    EglContext context;
    GLint maxLevel = 0;
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &maxLevel);
    if (level > maxLevel) {
      std::cerr << "valo-tess-bench: --level is at most " << maxLevel << " here (GL_MAX_TESS_GEN_LEVEL)\n" << kUsage;
      return 2;
    }
    // A surfaceless context has no default framebuffer; draws need one of their own.
    Framebuffer target(4, 4, false);
    target.bind();
    ProgramOptions o;
    o.label = "tess bench";
    o.attributeLocations = {{"aPosition", 0}};
    Program program({{"bench.vert", kVert}, {"bench.tesc", kTesc}, {"bench.tese", kTese}, {"bench.frag", kFrag}}, o);
    const auto corners = patchCorners(patches);
    Buffer vertices(BufferKind::Vertex, corners.data(), corners.size() * sizeof(float));
    VertexArray vao({8, {{"aPosition", 2, GL_FLOAT, false, 0}}}, vertices, nullptr, {{"aPosition", 0}});
    program.use();
    program.setUniform("uLevel", static_cast<float>(level));
    vao.bind();
    glPatchParameteri(GL_PATCH_VERTICES, 3);
    glEnable(GL_RASTERIZER_DISCARD);
    GLuint query = 0;
    glGenQueries(1, &query);

    GLuint triangles = 0;
    auto frame = [&] {
      glBeginQuery(GL_PRIMITIVES_GENERATED, query);
      glDrawArrays(GL_PATCHES, 0, patches * 3);
      glEndQuery(GL_PRIMITIVES_GENERATED);
      glFinish();
    };
    auto result = [&] {
      GLuint n = 0;
      glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
      return n;
    };
    frame();  // warm-up: shader variants and buffers are made on first use
    triangles = result();
    std::vector<double> ms;
    for (int f = 0; f < frames; ++f) {
      const auto start = std::chrono::steady_clock::now();
      frame();
      const auto end = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
      if (result() != triangles) throw ValoError("GL", "GL_PRIMITIVES_GENERATED changed between frames");
    }
    glDisable(GL_RASTERIZER_DISCARD);
    glDeleteQueries(1, &query);
    if (glGetError() != GL_NO_ERROR) throw ValoError("GL", "a GL error while drawing the patches");

    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::printf("{\"path\":\"hardware\",\"device\":%s,\"patches\":%d,\"level\":%d,\"trianglesPerFrame\":%u,\"ms\":{\"median\":%.4f,\"min\":%.4f,\"max\":%.4f},\"trianglesPerSecond\":%.0f}\n",
                jsonString(renderer ? renderer : "").c_str(), patches, level, triangles, median, sorted.front(), sorted.back(),
                median > 0 ? triangles / (median / 1000) : 0.0);
    std::fflush(stdout);
    return 0;
  } catch (const ValoError& e) {
    std::cerr << "valo-tess-bench: " << e.what() << "\n";
    return 1;
  }
}

// The twin's renderer: the default scene's draw list, and a second frame that makes only
// the binds real changes between draws need; with one object, none at all (as
// tests/browser/renderer.test.ts asks of the TS core).
#include <gtest/gtest.h>

#include <algorithm>

#include "app/viewer.h"
#include "errors.h"
#include "format/valo_file.h"
#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "render/height_map.h"
#include "render/renderer.h"

using namespace valo;

namespace {
/** A pass-through set of all five stages: each triangle tessellated at level 2 (6 triangles), passed on by the geometry stage, drawn in one colour. */
std::vector<ShaderFile> passThroughStages(const std::string& fragmentBody = "oColor = vec4(1.0, 0.0, 1.0, 1.0);") {
  return {
      {"pass.vert", "#include \"frame.glsl\"\nin vec3 aPosition;\nuniform mat4 uModel;\nvoid main() { gl_Position = uProjection * uView * uModel * vec4(aPosition, 1.0); }\n"},
      {"pass.tesc",
       "layout(vertices = 3) out;\n"
       "void main() {\n"
       "  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;\n"
       "  gl_TessLevelOuter[0] = 2.0; gl_TessLevelOuter[1] = 2.0; gl_TessLevelOuter[2] = 2.0; gl_TessLevelInner[0] = 2.0;\n"
       "}\n"},
      {"pass.tese",
       "layout(triangles, equal_spacing, ccw) in;\n"
       "void main() { gl_Position = gl_TessCoord.x * gl_in[0].gl_Position + gl_TessCoord.y * gl_in[1].gl_Position + gl_TessCoord.z * gl_in[2].gl_Position; }\n"},
      {"pass.geom",
       "layout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n"
       "void main() { for (int i = 0; i < 3; i++) { gl_Position = gl_in[i].gl_Position; EmitVertex(); } EndPrimitive(); }\n"},
      {"pass.frag", "uniform sampler2D uHeightMap;\nout vec4 oColor;\nvoid main() { " + fragmentBody + " }\n"},
  };
}

/** Pixels that are neither the background nor `rgba`, and how many are `rgba`. */
std::pair<int, int> otherAndMatching(const std::vector<std::uint8_t>& pixels, const std::array<std::uint8_t, 4>& rgba, const std::array<std::uint8_t, 4>& background) {
  int other = 0, matching = 0;
  for (size_t i = 0; i < pixels.size(); i += 4) {
    const std::array<std::uint8_t, 4> p{pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
    if (p == rgba) ++matching;
    else if (p != background) ++other;
  }
  return {other, matching};
}

int binds(const GLStats& s) { return s.programBinds + s.vertexArrayBinds + s.bufferBinds + s.textureBinds + s.framebufferBinds; }

/** The default scene in the viewer's world, a renderer and a 320 × 240 target, on a fresh context. */
class DefaultScene : public ::testing::Test {
 protected:
  DefaultScene() { viewer.setContent(readValoFile(VALO_PUBLIC "/default/valo-default.valo"), 320, 240); }
  EglContext context;
  Renderer renderer;
  Viewer viewer;
  Framebuffer target{320, 240};
};
}  // namespace

TEST_F(DefaultScene, DrawsTheDefaultSceneAndTheSecondFrameMakesOnlyRealChanges) {
  renderer.render(viewer.world, viewer.camera, &target);
  const RenderStats first = renderer.stats;
  // 7 meshes, the house with two materials: 8 submesh draws, 174 triangles.
  EXPECT_EQ(first.drawCalls, 8);
  EXPECT_EQ(first.triangles, 174);
  EXPECT_EQ(first.bufferUploads, 1);  // the frame's uniform block
  EXPECT_GT(renderer.gpuBytes(), 64u * 64 * 4);
  const auto pixels = target.readPixels();
  renderer.render(viewer.world, viewer.camera, &target);
  const RenderStats second = renderer.stats;
  EXPECT_EQ(second.drawCalls, 8);
  EXPECT_EQ(second.bufferUploads, 0);  // nothing in the frame changed
  EXPECT_LE(binds(second), binds(first));
  EXPECT_LT(second.uniformUploads, first.uniformUploads);
  EXPECT_GT(second.skipped, 0);
  EXPECT_EQ(target.readPixels(), pixels);

  // One object: the second frame needs no GL state call at all.
  Scene one;
  auto ground = std::make_unique<Node>("ground");
  ground->mesh = viewer.world.find("Ground")->mesh;
  one.add(std::move(ground));
  auto light = std::make_unique<Node>("light");
  light->light = Light{LightKind::Point, glm::dvec3(1.0), 1.0};
  light->position = {1, 2, 3};
  one.add(std::move(light));
  renderer.render(one, viewer.camera, &target);
  renderer.render(one, viewer.camera, &target);
  const RenderStats s = renderer.stats;
  EXPECT_EQ(s.drawCalls, 1);
  EXPECT_EQ(binds(s), 0);
  EXPECT_EQ(s.uniformUploads, 0);
  EXPECT_EQ(s.bufferUploads, 0);
  EXPECT_EQ(s.stateChanges, 0);
}

TEST_F(DefaultScene, MeshesOutsideTheViewAreCulled) {
  // Look away from the scene: everything is culled, nothing is drawn.
  viewer.camera.lookAt({0, 1, 50}, {0, 1, 100}, {0, 1, 0});
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_EQ(renderer.stats.drawCalls, 0);
  EXPECT_EQ(renderer.stats.culled, 8);
}

TEST(HeightMap, TriangleWavesMultiplied) {
  const auto p = heightMapPixels();
  ASSERT_EQ(p.size(), static_cast<size_t>(HEIGHT_MAP_SIZE) * HEIGHT_MAP_SIZE * 4);
  auto at = [&](int x, int y) { return p[(static_cast<size_t>(y) * HEIGHT_MAP_SIZE + x) * 4]; };
  EXPECT_EQ(at(0, 0), 255);  // 16 * 16, clamped
  EXPECT_EQ(at(8, 8), 64);
  EXPECT_EQ(at(16, 3), 0);
  EXPECT_EQ(at(1, 40), 15 * 8);
  EXPECT_EQ(at(127, 127), 15 * 15);
  EXPECT_EQ(p[(8 * HEIGHT_MAP_SIZE + 8) * 4 + 1], 64);
  EXPECT_EQ(p[(8 * HEIGHT_MAP_SIZE + 8) * 4 + 3], 255);
}

TEST_F(DefaultScene, StageFilesReplaceTheMeshProgramAndEmptyRestoresIt) {
  renderer.render(viewer.world, viewer.camera, &target);
  const auto meshPixels = target.readPixels();
  const std::array<std::uint8_t, 4> background{meshPixels[0], meshPixels[1], meshPixels[2], meshPixels[3]};

  renderer.setStages(passThroughStages());
  ASSERT_EQ(renderer.stages().size(), 5u);
  renderer.wireframe = true;  // no overlay with stages
  GLuint query = 0, generated = 0;
  glGenQueries(1, &query);
  glBeginQuery(GL_PRIMITIVES_GENERATED, query);
  renderer.render(viewer.world, viewer.camera, &target);
  glEndQuery(GL_PRIMITIVES_GENERATED);
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &generated);
  glDeleteQueries(1, &query);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(renderer.stats.drawCalls, 8);
  EXPECT_EQ(renderer.stats.triangles, 174);  // the submeshes' triangles, drawn as patches
  EXPECT_EQ(generated, 174u * 6);            // level 2: six triangles a patch, passed on by the geometry stage
  const auto [other, magenta] = otherAndMatching(target.readPixels(), {255, 0, 255, 255}, background);
  EXPECT_EQ(other, 0);
  // The same surfaces cover the same pixels, give or take edges (mesh.vert snaps to 1/16 pixel; pass.vert does not).
  const int covered = otherAndMatching(meshPixels, {0, 0, 0, 0}, background).first;
  EXPECT_GT(magenta, 0);
  EXPECT_NEAR(magenta, covered, covered / 50);

  // The height map is bound where the program samples it.
  renderer.setStages(passThroughStages("oColor = texelFetch(uHeightMap, ivec2(8, 8), 0);"));
  renderer.render(viewer.world, viewer.camera, &target);
  const auto [other2, grey] = otherAndMatching(target.readPixels(), {64, 64, 64, 255}, background);
  EXPECT_EQ(other2, 0);
  EXPECT_EQ(grey, magenta);

  renderer.setStages({});
  renderer.wireframe = false;
  EXPECT_TRUE(renderer.stages().empty());
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_EQ(renderer.stats.triangles, 174);
  EXPECT_EQ(target.readPixels(), meshPixels);
}

TEST_F(DefaultScene, AStageCompileErrorNamesTheFileAndLineAndKeepsThePreviousStages) {
  const auto good = passThroughStages();
  renderer.setStages(good);
  renderer.render(viewer.world, viewer.camera, &target);
  const auto before = target.readPixels();
  auto files = passThroughStages();
  files.back().source = "out vec4 oColor;\nvoid main() {\n  oColor = vec4(nope);\n}\n";
  try {
    renderer.setStages(files);
    FAIL() << "expected a ShaderError";
  } catch (const ShaderError& e) {
    EXPECT_EQ(e.file, "pass.frag");
    EXPECT_EQ(e.line, 3);
  }
  // As in the TS core: the stages that linked stay, and so does the picture.
  ASSERT_EQ(renderer.stages().size(), good.size());
  EXPECT_EQ(renderer.stages().back().source, good.back().source);
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_EQ(target.readPixels(), before);
}

TEST_F(DefaultScene, ReleaseGivesTheGpuMemoryBackAndTheSceneDrawsTheSameAgain) {
  const std::size_t baseline = renderer.gpuBytes();  // the frame's uniform blocks, the view's and the shadow map's
  renderer.render(viewer.world, viewer.camera, &target);
  const auto pixels = target.readPixels();
  const std::size_t loaded = renderer.gpuBytes();
  EXPECT_GT(loaded, baseline);

  renderer.release(viewer.world);
  EXPECT_EQ(renderer.gpuBytes(), baseline);
  renderer.render(viewer.world, viewer.camera, &target);  // uploaded again
  EXPECT_EQ(target.readPixels(), pixels);
  EXPECT_EQ(renderer.gpuBytes(), loaded);

  // Geometries are uploaded once however many meshes share them (Crate and Crate_on_top do).
  Node* crate = viewer.world.find("Crate");
  ASSERT_TRUE(crate && crate->mesh);
  std::size_t geometryBytes = 0;
  std::vector<const Geometry*> seen;
  // The content's: the shadow catcher beside it is drawn (and uploaded) only with shadows.
  viewer.content()->traverse([&](Node& n) {
    if (n.mesh && std::find(seen.begin(), seen.end(), n.mesh->geometry.get()) == seen.end()) {
      seen.push_back(n.mesh->geometry.get());
      geometryBytes += n.mesh->geometry->vertices.size() + n.mesh->geometry->indices.size();
    }
    return true;
  });
  EXPECT_EQ(seen.size(), 6u);
  renderer.release(*crate->mesh->materials[0]->maps.at(MapSlot::Diffuse));
  EXPECT_EQ(renderer.gpuBytes(), baseline + geometryBytes);
  renderer.release(*crate->mesh->geometry);
  EXPECT_EQ(renderer.gpuBytes(), baseline + geometryBytes - crate->mesh->geometry->vertices.size() - crate->mesh->geometry->indices.size());
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_EQ(target.readPixels(), pixels);
  EXPECT_EQ(renderer.gpuBytes(), loaded);

  // The overlay's expanded buffers go with their geometry.
  renderer.wireframe = true;
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_GT(renderer.gpuBytes(), loaded);
  renderer.release(*crate->mesh);
  renderer.release(viewer.world);
  EXPECT_EQ(renderer.gpuBytes(), baseline);
  renderer.wireframe = false;
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_EQ(target.readPixels(), pixels);
}

TEST_F(DefaultScene, ANewSceneReplacesTheOldOneAndItsGpuMemory) {
  const std::size_t baseline = renderer.gpuBytes();
  renderer.render(viewer.world, viewer.camera, &target);
  const auto pixels = target.readPixels();
  const std::size_t loaded = renderer.gpuBytes();
  const std::size_t children = viewer.world.children().size();
  viewer.setContent(readValoFile(VALO_PUBLIC "/default/valo-default.valo"), 320, 240, &renderer);
  EXPECT_EQ(viewer.world.children().size(), children);  // in place of the old content, not beside it
  EXPECT_EQ(renderer.gpuBytes(), baseline);
  renderer.render(viewer.world, viewer.camera, &target);
  EXPECT_EQ(target.readPixels(), pixels);
  EXPECT_EQ(renderer.gpuBytes(), loaded);
}

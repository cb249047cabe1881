// The twin's renderer: the default scene's draw list, and a second frame that makes only
// the binds real changes between draws need; with one object, none at all (as
// tests/browser/renderer.test.ts asks of the TS core).
#include <gtest/gtest.h>

#include "app/viewer.h"
#include "format/valo_file.h"
#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "render/renderer.h"

using namespace valo;

namespace {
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

// The twin's scene maths gives the TS core's numbers to the last bit: the expected values
// below are what src/scene/camera.ts and node.ts (gl-matrix) compute for the same inputs,
// the default scene framed as the viewer frames it. Pixel parity starts here.
#include <gtest/gtest.h>

#include "app/viewer.h"
#include "format/valo_file.h"
#include "scene/math.h"
#include "scene/orbit_controls.h"

using namespace valo;

namespace {
void expectBits(const float* actual, std::initializer_list<float> expected, const char* what) {
  int i = 0;
  for (float e : expected) {
    EXPECT_EQ(actual[i], e) << what << "[" << i << "]";
    ++i;
  }
}
}  // namespace

TEST(Scene, FramesTheDefaultSceneAsTheTsCoreDoesToTheLastBit) {
  Viewer viewer;
  viewer.setContent(readValoFile(VALO_PUBLIC "/default/valo-default.valo"), 800, 600);
  Camera& c = viewer.camera;
  expectBits(&c.position[0], {7.577418327e+0f, 6.733064175e+0f, 1.262903118e+1f}, "position");
  expectBits(&c.target[0], {0.0f, 1.049999952e+0f, 0.0f}, "target");
  EXPECT_DOUBLE_EQ(c.near, 4.2793340810174705);
  EXPECT_DOUBLE_EQ(c.far, 38.80019728568128);
  expectBits(&c.viewMatrix[0][0],
             {8.574929237e-1f, -1.852184683e-1f, 4.799999893e-1f, 0.0f, 0.0f, 9.329522848e-1f, 3.600000143e-1f, 0.0f, -5.144957304e-1f, -3.086974621e-1f, 8.000000119e-1f, 0.0f,
              -8.881784197e-16f, -9.795998931e-1f, -1.616428947e+1f, 1.0f},
             "view");
  expectBits(&c.projectionMatrix[0][0],
             {1.810660124e+0f, 0.0f, 0.0f, 0.0f, 0.0f, 2.414213657e+0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.247927427e+0f, -1.0f, 0.0f, 0.0f, -9.619632721e+0f, 0.0f}, "projection");
  Node* house = viewer.world.find("House");
  ASSERT_NE(house, nullptr);
  expectBits(&house->worldMatrix[0][0],
             {9.659258127e-1f, 0.0f, -2.588190436e-1f, 0.0f, -2.588190436e-1f, 0.0f, -9.659258127e-1f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, -1.600000024e+0f, 0.0f, -8.000000119e-1f, 1.0f},
             "House world");
  expectBits(&house->normalMatrix[0][0], {9.659258127e-1f, 0.0f, -2.588190436e-1f, -2.588190436e-1f, 0.0f, -9.659258127e-1f, 0.0f, 1.0f, 0.0f}, "House normal");
}

TEST(Scene, KeyLightFromEulerAnglesMatchesGlMatrix) {
  Node key;
  key.setEuler(-45, 40, 0);
  key.updateWorldMatrix();
  expectBits(&key.worldMatrix[0][0],
             {7.660444379e-1f, -2.256744658e-8f, -6.427875757e-1f, 0.0f, -4.545194805e-1f, 7.071067691e-1f, -5.416752100e-1f, 0.0f, 4.545194507e-1f, 7.071067691e-1f, 5.416752100e-1f,
              0.0f, 0.0f, 0.0f, 0.0f, 1.0f},
             "key light");
}

TEST(Scene, ParseCameraTakesSevenNumbers) {
  EXPECT_TRUE(parseCamera("7.4,5.6,8.8,0,0.4,0,40").has_value());
  EXPECT_FALSE(parseCamera("1,2,3").has_value());
  EXPECT_FALSE(parseCamera("1,2,3,4,5,6,x").has_value());
}

TEST(Controls, OrbitRotatesAboutTheTargetAndKeepsTheDistance) {
  Camera c;
  c.lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  OrbitControls orbit(c);
  orbit.damping = 0;
  orbit.pointerDown(PointerButton::Left, false, 100, 100);
  orbit.pointerMove(100 + M_PI / 2 / orbit.rotateSpeed, 100, 600);
  orbit.pointerUp();
  EXPECT_TRUE(orbit.update());
  // A drag to the right turns the camera to the left of the target, at the same distance.
  EXPECT_NEAR(c.position.x, -5, 1e-4);
  EXPECT_NEAR(c.position.z, 0, 1e-4);
  EXPECT_NEAR(c.distance(), 5, 1e-5);
  EXPECT_FALSE(orbit.update());
}

TEST(Controls, WheelZoomsTowardsThePointUnderTheCursor) {
  Camera c;
  c.aspect = 1;
  c.lookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  OrbitControls orbit(c);
  orbit.damping = 0;
  // The right edge of the view, halfway up: zooming in there moves the target towards +X.
  orbit.wheel(-500, 400, 200, 400, 400);
  orbit.update();
  EXPECT_LT(c.distance(), 10);
  EXPECT_GT(c.target.x, 0.1f);
  EXPECT_NEAR(c.target.y, 0, 1e-5);
}

TEST(Controls, ShiftDragPansTheTargetWithTheCamera) {
  Camera c;
  c.lookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  OrbitControls orbit(c);
  orbit.damping = 0;
  orbit.pointerDown(PointerButton::Left, true, 0, 0);
  orbit.pointerMove(-100, 0, 400);
  orbit.update();
  EXPECT_GT(c.target.x, 0.5f);
  EXPECT_NEAR(c.position.x - c.target.x, 0, 1e-5);
}

TEST(Controls, FlyMovesForwardWhileWIsHeldAndLooksByDragging) {
  Camera c;
  c.lookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  FlyControls fly(c);
  fly.enabled = true;
  fly.speed = 2;
  fly.keyDown("KeyW", false);
  EXPECT_TRUE(fly.update(0.5));
  EXPECT_NEAR(c.position.z, 9, 1e-5);
  fly.keyUp("KeyW", false);
  EXPECT_FALSE(fly.update(0.5));
  fly.look(M_PI / 2 / fly.lookSpeed, 0);
  fly.update(0.016);
  EXPECT_NEAR(c.forward().x, 1, 1e-4);
}

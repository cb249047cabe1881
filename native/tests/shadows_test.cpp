// Shadow maps in the twin against the analytic answer, as tests/browser/shadows.test.ts
// holds the TS core: a square above a plane under a slanted directional light casts the
// square moved along the light onto the plane, which a ray from each pixel tests exactly.
// Then the switches: the renderer's, the light's, the caster's and the receiver's.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

#include "gl/egl_context.h"
#include "gl/framebuffer.h"
#include "render/renderer.h"
#include "scene/primitives.h"
#include "scene/staging.h"

using namespace valo;

namespace {

constexpr int SIZE = 256;
constexpr double HEIGHT = 1.2;
constexpr double SQUARE_X = -0.3, SQUARE_Z = 0.2, SQUARE_HALF = 0.6;
/** The light's direction of travel: down, and slanted so the shadow falls beside the square. */
const glm::dvec3 LIGHT = glm::normalize(glm::dvec3(0.45, -1, 0.3));

struct World {
  Scene scene;
  Camera camera;
};

struct Switches {
  bool castShadow = true, receiveShadow = true, lightCasts = true, catcher = false;
};

std::unique_ptr<Node> flat(const std::string& name, double side, glm::vec3 diffuse, bool doubleSided) {
  auto m = std::make_shared<Material>();
  m->name = name;
  m->diffuse = diffuse;
  m->specular = glm::vec3(0.0f);
  m->doubleSided = doubleSided;
  auto mesh = std::make_shared<Mesh>();
  mesh->geometry = createPlane(side, side);
  mesh->materials = {m};
  mesh->submeshes = {{0, mesh->geometry->indexCount, 0}};
  auto node = std::make_unique<Node>(name);
  node->mesh = std::move(mesh);
  node->setEuler(-90, 0, 0);
  return node;
}

void build(World& w, const Switches& s) {
  auto plane = flat("plane", 12, glm::vec3(0.8f), false);
  plane->receiveShadow = s.receiveShadow;
  if (s.catcher) {
    plane->mesh->materials[0]->shadowCatcher = true;
  }
  w.scene.add(std::move(plane));
  auto square = flat("square", SQUARE_HALF * 2, {0.8f, 0.1f, 0.1f}, true);
  square->position = glm::vec3(static_cast<float>(SQUARE_X), static_cast<float>(HEIGHT), static_cast<float>(SQUARE_Z));
  square->castShadow = s.castShadow;
  w.scene.add(std::move(square));
  auto sun = std::make_unique<Node>("sun");
  sun->light = Light{LightKind::Directional, glm::dvec3(1.0), 1, glm::vec3(LIGHT)};
  sun->light->castShadow = s.lightCasts;
  w.scene.add(std::move(sun));
  auto ambient = std::make_unique<Node>("ambient");
  ambient->light = Light{LightKind::Ambient, glm::dvec3(1.0), 0};
  w.scene.add(std::move(ambient));
  w.camera.fov = 40;
  w.camera.near = 0.5;
  w.camera.far = 40;
  w.camera.lookAt({0.5f, 9, 4}, {0.3f, 0, 0.4f}, {0, 1, 0});
}

std::vector<std::uint8_t> draw(const Switches& s, bool shadows, LightingMode mode = LightingMode::Three, float background = 0) {
  Renderer renderer;
  renderer.mode = mode;
  renderer.shadows = shadows;
  renderer.background = {background, 0, 1, 1};
  World w;
  build(w, s);
  Framebuffer fb(SIZE, SIZE);
  renderer.render(w.scene, w.camera, &fb);
  return fb.readPixels();
}

enum class Seen { Nothing, Square, Shadow, Lit };

/** What the ray through a pixel's centre meets, from the camera of `build`. */
Seen expected(int x, int y) {
  World w;
  build(w, {});
  w.camera.aspect = 1;
  w.camera.update();
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(w.camera.viewProjection));
  const double nx = (x + 0.5) / SIZE * 2 - 1, ny = 1 - (y + 0.5) / SIZE * 2;
  const auto unproject = [&](double z) {
    const glm::dvec4 p = inverse * glm::dvec4(nx, ny, z, 1);
    return glm::dvec3(p) / p.w;
  };
  const glm::dvec3 o = unproject(-1), d = glm::normalize(unproject(1) - o);
  const auto inSquare = [](const glm::dvec3& p) { return std::abs(p.x - SQUARE_X) <= SQUARE_HALF && std::abs(p.z - SQUARE_Z) <= SQUARE_HALF; };
  const double tSquare = (HEIGHT - o.y) / d.y;
  if (tSquare > 0 && inSquare(o + d * tSquare)) return Seen::Square;
  const double tPlane = -o.y / d.y;
  if (!(tPlane > 0)) return Seen::Nothing;
  const glm::dvec3 q = o + d * tPlane;
  if (std::abs(q.x) > 6 || std::abs(q.z) > 6) return Seen::Nothing;
  // Back along the light to the square's height.
  return inSquare(q - LIGHT * (HEIGHT / -LIGHT.y)) ? Seen::Shadow : Seen::Lit;
}

std::array<int, 4> pixel(const std::vector<std::uint8_t>& img, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * SIZE + x) * 4;
  return {img[i], img[i + 1], img[i + 2], img[i + 3]};
}

/** Shadowed plane pixels that are dark. */
int darkInShadow(const std::vector<std::uint8_t>& img) {
  int n = 0;
  for (int y = 0; y < SIZE; ++y)
    for (int x = 0; x < SIZE; ++x)
      if (expected(x, y) == Seen::Shadow && pixel(img, x, y)[1] < 60) ++n;
  return n;
}

class Shadows : public ::testing::Test {
 protected:
  EglContext context;
};

}  // namespace

TEST_F(Shadows, ASquaresShadowOnAPlaneIsWhereTheGeometrySaysOn99PercentOfThePlanesPixels) {
  const auto img = draw({}, true);
  int plane = 0, right = 0, shadowed = 0;
  for (int y = 0; y < SIZE; ++y)
    for (int x = 0; x < SIZE; ++x) {
      const Seen e = expected(x, y);
      if (e != Seen::Shadow && e != Seen::Lit) continue;
      ++plane;
      const bool dark = pixel(img, x, y)[1] < 60;  // lit ground is grey, 150 or more; shadow is black
      if (e == Seen::Shadow) ++shadowed;
      if (dark == (e == Seen::Shadow)) ++right;
    }
  EXPECT_GT(plane, SIZE * SIZE / 2);
  EXPECT_GT(shadowed, 1500);
  std::cout << "shadow of a square on a plane (twin): " << right << " of " << plane << " plane pixels right (" << 100.0 * right / plane << "%), " << shadowed << " in the shadow\n";
  EXPECT_GE(static_cast<double>(right) / plane, 0.99);
  // The same frame twice, the same bytes.
  EXPECT_EQ(draw({}, true), img);
}

TEST_F(Shadows, PhongAndBlinnShadowAsThreeDoesAndGouraudDrawsNone) {
  const int inThree = darkInShadow(draw({}, true));
  EXPECT_GT(inThree, 1000);
  EXPECT_EQ(darkInShadow(draw({}, true, LightingMode::Phong)), inThree);
  EXPECT_EQ(darkInShadow(draw({}, true, LightingMode::Blinn)), inThree);
  EXPECT_EQ(darkInShadow(draw({}, true, LightingMode::Gouraud)), 0);
}

TEST_F(Shadows, NoShadowWithoutTheRendererSwitchACastingLightACastingNodeOrAReceivingOne) {
  const auto plain = draw({}, false);
  EXPECT_NE(draw({}, true), plain);
  Switches s;
  s.lightCasts = false;
  EXPECT_EQ(draw(s, true), plain);
  s = {};
  s.castShadow = false;
  EXPECT_EQ(draw(s, true), plain);
  s = {};
  s.receiveShadow = false;
  EXPECT_EQ(draw(s, true), plain);
}

TEST_F(Shadows, AShadowCatcherShowsTheShadowOverTheBackgroundAndWithoutShadowsNothing) {
  Switches s;
  s.catcher = true;
  const auto img = draw(s, true, LightingMode::Three, 1);
  int shadow = 0, lit = 0;
  for (int y = 0; y < SIZE; y += 2)
    for (int x = 0; x < SIZE; x += 2) {
      const Seen e = expected(x, y);
      const auto p = pixel(img, x, y);
      // Fully shadowed: black over the (red-blue) background; lit: the background itself.
      if (e == Seen::Shadow && p[0] < 20 && p[2] < 20) ++shadow;
      if (e == Seen::Lit && p[0] == 255 && p[1] == 0 && p[2] == 255) ++lit;
    }
  EXPECT_GT(shadow, 300);
  EXPECT_GT(lit, 5000);
  const auto off = draw(s, false, LightingMode::Three, 1);
  for (const auto& [x, y] : {std::pair{20, 20}, std::pair{128, 200}}) {
    const auto p = pixel(off, x, y);
    EXPECT_EQ((std::array<int, 3>{p[0], p[1], p[2]}), (std::array<int, 3>{255, 0, 255}));
  }
}

TEST_F(Shadows, TheViewersCatcherLiesUnderTheModelAndCastsNothing) {
  Bounds b;
  b.expand({-1, 2, -3});
  b.expand({3, 4, 1});
  const auto c = createShadowCatcher(b);
  EXPECT_FALSE(c->castShadow);
  EXPECT_TRUE(c->mesh->materials[0]->shadowCatcher);
  EXPECT_TRUE(c->mesh->materials[0]->transparent());
  // A little below the bounds' lowest point: 0.002 of the radius (3).
  EXPECT_EQ(c->position, glm::vec3(1, static_cast<float>(2 - 3 * CATCHER_DROP), -1));
  // Four times the radius (half the diagonal, 3) across.
  EXPECT_FLOAT_EQ(c->mesh->geometry->bounds.max.x - c->mesh->geometry->bounds.min.x, 12);
}

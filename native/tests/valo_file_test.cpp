// The twin reads the .valo files the TS bridge writes (native/FORMAT.md), and refuses
// damaged ones with the same codes and messages as src/format/valo-file.ts.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "errors.h"
#include "format/valo_file.h"

using namespace valo;

namespace {
std::vector<std::uint8_t> defaultScene() {
  std::ifstream in(VALO_PUBLIC "/default/valo-default.valo", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expectError(const std::vector<std::uint8_t>& bytes, const std::string& code, const std::string& text) {
  try {
    readValo(bytes, "bad.valo");
    FAIL() << "no error for " << code;
  } catch (const ValoError& e) {
    EXPECT_EQ(e.code(), code);
    EXPECT_EQ(std::string(e.what()).rfind("bad.valo: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(ValoFile, ReadsTheDefaultScene) {
  auto scene = readValo(defaultScene(), "valo-default.valo");
  int meshes = 0, triangles = 0, lights = 0;
  scene->traverse([&](Node& n) {
    if (n.mesh) ++meshes, triangles += n.mesh->geometry.indexCount / 3;
    if (n.light) ++lights;
    return true;
  });
  EXPECT_EQ(meshes, 7);
  EXPECT_EQ(triangles, 174);
  EXPECT_EQ(lights, 2);
  Node* house = scene->find("House");
  ASSERT_TRUE(house && house->mesh);
  ASSERT_EQ(house->mesh->materials.size(), 2u);
  EXPECT_EQ(house->mesh->materials[0]->name, "plaster");
  EXPECT_EQ(house->mesh->materials[1]->name, "roof tiles");
  EXPECT_EQ(house->mesh->submeshes.size(), 2u);
  Node* crate = scene->find("Crate");
  ASSERT_TRUE(crate && crate->mesh);
  const auto& map = crate->mesh->materials[0]->maps.at(MapSlot::Diffuse);
  EXPECT_EQ(map->width, 64);
  EXPECT_EQ(map->mipLevels.size(), 6u);  // 32x32 down to 1x1
  EXPECT_EQ(map->mipLevels.back().size(), 4u);
  EXPECT_EQ(crate->parent()->name, "Crate_stack");
}

TEST(ValoFile, DamagedFilesGetTypedErrorsThatNameTheFile) {
  const auto good = defaultScene();
  expectError(std::vector<std::uint8_t>{'K', 'a', 'y', 'd', 'a', 'r', 'a', ' ', 'F', 'B', 'X', ' ', 'B', 'i', 'n', 'a', 'r', 'y', ' ', ' ', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
              "VALO_NOT_VALO", "not a .valo file");
  auto mangled = good;
  mangled.erase(mangled.begin() + 5);  // CR LF became LF
  expectError(mangled, "VALO_DAMAGED", "transferred as text");
  expectError(std::vector<std::uint8_t>(good.begin(), good.end() - 100), "VALO_TRUNCATED", "truncated");
  auto future = good;
  future[8] = 99;
  expectError(future, "VALO_VERSION", "version 99");
  auto json = good;
  json[33] = '{';
  expectError(json, "VALO_JSON", "not valid JSON");
}

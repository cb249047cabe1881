// The twin reads the .valo files the TS bridge writes (native/FORMAT.md), and refuses
// damaged ones with the code of the first rule of "What a reader checks" that fails, as
// src/format/valo-file.ts does. Each case mutates the default scene.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>

#include <nlohmann/json.hpp>

#include "errors.h"
#include "format/valo_file.h"
#include "scene/animation_player.h"

using namespace valo;
using json = nlohmann::json;

namespace {
std::vector<std::uint8_t> defaultScene() {
  std::ifstream in(VALO_PUBLIC "/default/valo-default.valo", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t u32(const std::vector<std::uint8_t>& b, size_t at) { return b[at] | b[at + 1] << 8 | b[at + 2] << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24; }
void put32(std::vector<std::uint8_t>& b, size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

/** The default scene's JSON text and binary chunk. */
std::pair<std::string, std::vector<std::uint8_t>> parts() {
  const auto b = defaultScene();
  const std::uint32_t jo = u32(b, 16), jl = u32(b, 20), bo = u32(b, 24), bl = u32(b, 28);
  return {std::string(b.begin() + jo, b.begin() + jo + jl), std::vector<std::uint8_t>(b.begin() + bo, b.begin() + bo + bl)};
}

/** A .valo file of this JSON text (padded with spaces) and binary chunk, as writeValo lays it out. */
std::vector<std::uint8_t> assemble(std::string text, const std::vector<std::uint8_t>& bin, std::uint32_t version = 1) {
  text.resize((text.size() + 15) / 16 * 16, ' ');
  std::vector<std::uint8_t> out = {0x56, 0x41, 0x4c, 0x4f, 0x00, 0x0d, 0x0a, 0x1a};
  out.resize(32);
  put32(out, 8, version);
  put32(out, 16, 32);
  put32(out, 20, static_cast<std::uint32_t>(text.size()));
  put32(out, 24, static_cast<std::uint32_t>(32 + text.size()));
  put32(out, 28, static_cast<std::uint32_t>(bin.size()));
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

/** The default scene with its description changed. */
std::vector<std::uint8_t> edited(const std::function<void(json&)>& edit) {
  auto [text, bin] = parts();
  json doc = json::parse(text);
  edit(doc);
  return assemble(doc.dump(), bin);
}

/** The default scene with its description's text changed (for what json cannot express). */
std::vector<std::uint8_t> editedText(const std::function<std::string(std::string)>& edit) {
  auto [text, bin] = parts();
  return assemble(edit(text.substr(0, text.find_last_not_of(' ') + 1)), bin);
}

void expectError(const std::vector<std::uint8_t>& bytes, const std::string& code, const std::string& text) {
  try {
    readValo(bytes, "bad.valo");
    ADD_FAILURE() << "no error; expected " << code << " (" << text << ")";
  } catch (const ValoError& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.valo: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

void expectReads(const std::vector<std::uint8_t>& bytes) { EXPECT_NO_THROW(readValo(bytes, "good.valo")); }
}  // namespace

TEST(ValoFile, ReadsTheDefaultScene) {
  auto scene = readValo(defaultScene(), "valo-default.valo");
  int meshes = 0, triangles = 0, lights = 0;
  scene->traverse([&](Node& n) {
    if (n.mesh) ++meshes, triangles += static_cast<int>(n.mesh->geometry->indexCount / 3);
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
  // Crate_on_top names Crate's bytes: one geometry, one copy (rule 6.10).
  Node* top = scene->find("Crate_on_top");
  ASSERT_TRUE(top && top->mesh);
  EXPECT_NE(top->mesh, crate->mesh);
  EXPECT_EQ(top->mesh->geometry, crate->mesh->geometry);
  EXPECT_NE(house->mesh->geometry, crate->mesh->geometry);
}

TEST(ValoFile, DamagedFilesGetTypedErrorsThatNameTheFile) {
  const auto good = defaultScene();
  expectError(std::vector<std::uint8_t>{'K', 'a', 'y', 'd', 'a', 'r', 'a', ' ', 'F', 'B', 'X', ' ', 'B', 'i', 'n', 'a', 'r', 'y', ' ', ' ', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
              "VALO_NOT_VALO", "not a .valo file");
  expectError({'V', 'A', 'L', 'O'}, "VALO_NOT_VALO", "not a .valo file");  // too short to be damaged
  auto mangled = good;
  mangled.erase(mangled.begin() + 5);  // CR LF became LF
  expectError(mangled, "VALO_DAMAGED", "transferred as text");
  expectError(std::vector<std::uint8_t>(good.begin(), good.begin() + 20), "VALO_DAMAGED", "transferred as text");  // the signature, but short of a header
  expectError(std::vector<std::uint8_t>(good.begin(), good.end() - 100), "VALO_TRUNCATED", "truncated");
  auto future = good;
  future[8] = 99;
  expectError(future, "VALO_VERSION", "version 99");
  auto json = good;
  json[33] = '{';
  expectError(json, "VALO_JSON", "not valid JSON");
}

TEST(ValoFile, Rule1TheHeaderIsCheckedInOrder) {
  const auto good = defaultScene();
  auto low = good;
  put32(low, 16, 16);  // the JSON overlaps the header
  expectError(low, "VALO_TRUNCATED", "truncated");
  auto unaligned = good;
  put32(unaligned, 24, u32(good, 24) + 4);
  put32(unaligned, 28, u32(good, 28) - 4);
  expectError(unaligned, "VALO_TRUNCATED", "truncated");
  auto overlap = good;
  put32(overlap, 24, u32(good, 24) - 16);
  expectError(overlap, "VALO_TRUNCATED", "truncated");
  // Version before sizes, sizes before the JSON limit.
  auto both = low;
  both[8] = 3;
  expectError(both, "VALO_VERSION", "version 3");
  // 64 MiB and 16 bytes of JSON (spaces) in a file that holds them.
  std::vector<std::uint8_t> huge(good.begin(), good.begin() + 32);
  const std::uint32_t length = 64u * 1024 * 1024 + 16;
  huge.resize(32 + length, ' ');
  put32(huge, 20, length);
  put32(huge, 24, 32 + length);
  put32(huge, 28, 0);
  expectError(huge, "VALO_LIMIT", "64 MiB");
}

TEST(ValoFile, Rule2TheJsonIsStrict) {
  // nlohmann stops at a NUL byte as at the end of the input; the reader does not.
  expectError(editedText([](std::string t) { return t + std::string("\0{", 2); }), "VALO_JSON", "NUL");
  expectError(editedText([](std::string t) { return t + std::string(" \0", 2); }), "VALO_JSON", "NUL");
  expectError(editedText([](std::string t) { return t + " x"; }), "VALO_JSON", "not valid JSON");
  expectError(editedText([](std::string t) { return t + "}"; }), "VALO_JSON", "not valid JSON");
  expectError(editedText([](std::string t) { return "{\"bad\": \"\\ud800\"," + t.substr(1); }), "VALO_JSON", "surrogate");
  expectError(editedText([](std::string t) { return "{\"bad\": \"\\udc00x\"," + t.substr(1); }), "VALO_JSON", "surrogate");
  expectError(editedText([](std::string t) { return "{\"bad\": 1e400," + t.substr(1); }), "VALO_JSON", "not valid JSON");
  expectError(editedText([](std::string t) { return "{\"bad\": \"\xed\xa0\x80\"," + t.substr(1); }), "VALO_JSON", "not valid JSON");  // a surrogate in UTF-8
  expectError(editedText([](std::string t) { return "{\"bad\": \"\xff\"," + t.substr(1); }), "VALO_JSON", "not valid JSON");
  expectError(editedText([](std::string) { return "[1, 2, 3]"; }), "VALO_JSON", "not a JSON object");
  expectError(editedText([](std::string) { return ""; }), "VALO_JSON", "not valid JSON");
  // Allowed: a byte-order mark, whitespace around, tiny numbers, unknown keys, no "asset".
  expectReads(editedText([](std::string t) { return "\xef\xbb\xbf\r\n\t " + t + "\n"; }));
  expectReads(editedText([](std::string t) { return "{\"later\": [1e-400, {\"x\": null}]," + t.substr(1); }));
  expectReads(edited([](json& d) { d.erase("asset"); }));
}

TEST(ValoFile, Rule3TheListsArePresentListsAndNotTooLong) {
  expectError(edited([](json& d) { d.erase("cameras"); }), "VALO_JSON", "\"cameras\"");
  expectError(edited([](json& d) { d["textures"] = json::object(); }), "VALO_JSON", "\"textures\" is an object, not a list");
  expectError(edited([](json& d) { d["nodes"] = json::array(); }), "VALO_JSON", "no nodes");
  expectError(edited([](json& d) { d["lights"] = json::array({0}); }), "VALO_JSON", "light 0 is a number, not an object");
  expectError(edited([](json& d) { d["lights"] = json(std::vector<int>(1048577, 0)); }), "VALO_LIMIT", "1048577 lights");
  // Order: every list before any entry, and in the listed order.
  expectError(edited([](json& d) {
                d["textures"][0]["width"] = 0;
                d.erase("nodes");
              }),
              "VALO_JSON", "\"nodes\"");
  expectError(edited([](json& d) {
                d["materials"] = json(std::vector<int>(1048577, 0));
                d["meshes"] = 3;
              }),
              "VALO_LIMIT", "materials");
}

TEST(ValoFile, Rule4Textures) {
  auto texture = [](const std::function<void(json&)>& edit) { return edited([&](json& d) { edit(d["textures"][0]); }); };
  expectError(texture([](json& t) { t.erase("name"); }), "VALO_JSON", "texture 0 has no \"name\"");
  expectError(texture([](json& t) { t["width"] = "64"; }), "VALO_JSON", "texture 0 (crate.tga) width is a string");
  expectError(texture([](json& t) { t["width"] = 0; }), "VALO_RANGE", "width is 0");
  expectError(texture([](json& t) { t["height"] = 2.5; }), "VALO_RANGE", "height is 2.5");
  expectError(texture([](json& t) { t["width"] = 16385; }), "VALO_LIMIT", "16384");
  expectError(texture([](json& t) { t["width"] = 32; }), "VALO_RANGE", "bytes of pixels");
  expectError(texture([](json& t) { t["pixels"]["offset"] = 8; }), "VALO_RANGE", "not a multiple of 16");
  expectError(texture([](json& t) { t["pixels"]["offset"] = 4294967296.0; }), "VALO_RANGE", "outside the binary chunk");
  expectError(texture([](json& t) { t["pixels"]["length"] = -16; }), "VALO_RANGE", "pixels has offset");
  expectError(texture([](json& t) { t["pixels"].erase("length"); }), "VALO_JSON", "pixels has no \"length\"");
  expectError(texture([](json& t) { t["pixels"] = json::array({7952, 16384}); }), "VALO_JSON", "pixels is a list");
  expectError(texture([](json& t) { t["mipmaps"].erase(5); }), "VALO_RANGE", "5 mip levels");
  expectError(texture([](json& t) { t["mipmaps"] = nullptr; }), "VALO_JSON", "mipmaps is null");
  expectError(texture([](json& t) { t["mipmaps"][1]["length"] = 1025; }), "VALO_RANGE", "mip level 2 has 1025 bytes; 16x16");
  expectError(texture([](json& t) { t["colorSpace"] = "rgb"; }), "VALO_JSON", "colorSpace is \"rgb\"");
  expectError(texture([](json& t) { t.erase("wrapT"); }), "VALO_JSON", "wrapT");
  // Within an object, keys in the listed order: width before height, both before pixels.
  expectError(texture([](json& t) {
                t["width"] = 0;
                t["height"] = "x";
              }),
              "VALO_RANGE", "width");
  expectError(texture([](json& t) {
                t["pixels"]["offset"] = 3;
                t["colorSpace"] = 1;
              }),
              "VALO_RANGE", "pixels");
  // The copy budget: a second texture naming the same bytes copies them again.
  expectError(edited([](json& d) { d["textures"].push_back(d["textures"][0]); }), "VALO_LIMIT", "texture 1 (crate.tga) would bring the bytes copied");
}

TEST(ValoFile, Rule5Materials) {
  auto material = [](const std::function<void(json&)>& edit) { return edited([&](json& d) { edit(d["materials"][0]); }); };
  expectError(material([](json& m) { m["name"] = 5; }), "VALO_JSON", "material 0 name is a number");
  expectError(material([](json& m) { m["ambient"] = json::array({1, 1}); }), "VALO_JSON", "material 0 (grass) ambient has 2 entries");
  expectError(material([](json& m) { m["emissive"][2] = "0"; }), "VALO_JSON", "emissive[2] is a string");
  expectError(material([](json& m) { m.erase("opacity"); }), "VALO_JSON", "opacity");
  expectError(material([](json& m) { m["doubleSided"] = 0; }), "VALO_JSON", "doubleSided is a number");
  expectError(material([](json& m) { m.erase("maps"); }), "VALO_JSON", "maps");
  expectError(material([](json& m) { m["maps"]["normal"] = 1; }), "VALO_RANGE", "normal map is 1, but the file has 1 texture.");
  expectError(material([](json& m) { m["maps"]["bump"] = -1; }), "VALO_RANGE", "bump map is -1");
  expectError(material([](json& m) { m["maps"]["opacity"] = nullptr; }), "VALO_JSON", "opacity map is null");
  // Slots in order: diffuse before opacity.
  expectError(material([](json& m) {
                m["maps"]["opacity"] = "x";
                m["maps"]["diffuse"] = 9;
              }),
              "VALO_RANGE", "diffuse map");
  expectReads(material([](json& m) {
    m["maps"]["diffuse"] = 0.0;
    m["maps"]["unknown slot"] = "ignored";
  }));
}

TEST(ValoFile, Rule6Meshes) {
  auto mesh = [](const std::function<void(json&)>& edit) { return edited([&](json& d) { edit(d["meshes"][0]); }); };
  expectError(mesh([](json& m) { m["vertices"]["offset"] = 1; }), "VALO_RANGE", "mesh 0 (Ground) vertices starts at 1");
  expectError(mesh([](json& m) { m["stride"] = 0; }), "VALO_RANGE", "mesh 0 (Ground) stride is 0");
  expectError(mesh([](json& m) { m["stride"] = 256; }), "VALO_RANGE", "stride is 256");
  expectError(mesh([](json& m) { m["stride"] = "32"; }), "VALO_JSON", "stride is a string");
  expectError(mesh([](json& m) { m["vertexCount"] = 24; }), "VALO_RANGE", "24 vertices of 32 bytes");
  expectError(mesh([](json& m) { m["vertexCount"] = 4294967296.0; }), "VALO_RANGE", "4294967296 vertices");
  expectError(mesh([](json& m) { m["vertexCount"] = 1e308; }), "VALO_RANGE", "vertices of 32 bytes");
  expectError(mesh([](json& m) { m["attributes"] = json(std::vector<json>(17, m["attributes"][0])); }), "VALO_LIMIT", "17 attributes");
  expectError(mesh([](json& m) { m["attributes"][1]["type"] = "double"; }), "VALO_JSON", "attribute 1 (aNormal) type is \"double\"");
  expectError(mesh([](json& m) { m["attributes"][1]["normalized"] = "yes"; }), "VALO_JSON", "normalized is a string");
  expectError(mesh([](json& m) { m["attributes"][1]["size"] = 5; }), "VALO_RANGE", "size is 5");
  expectError(mesh([](json& m) { m["attributes"][1]["offset"] = 14; }), "VALO_RANGE", "offset is 14");
  expectError(mesh([](json& m) { m["attributes"][2]["offset"] = 28; }), "VALO_RANGE", "runs past the 32-byte vertex");
  expectError(mesh([](json& m) { m["attributes"][1]["integer"] = true; }), "VALO_RANGE", "not an integer type");
  expectError(mesh([](json& m) {
                m["attributes"][1]["offset"] = 13;  // RANGE, but attribute 2's JSON fault comes later
                m["attributes"][2]["name"] = 2;
              }),
              "VALO_RANGE", "attribute 1");
  expectError(mesh([](json& m) { m["indexType"] = "uint8"; }), "VALO_JSON", "indexType is \"uint8\"");
  expectError(mesh([](json& m) { m["indexCount"] = -1; }), "VALO_RANGE", "indexCount is -1");
  expectError(mesh([](json& m) { m["indexType"] = "uint32"; }), "VALO_RANGE", "96 uint32 indices need 384 bytes");
  expectError(mesh([](json& m) { m["bounds"]["min"] = json::array({0, 0}); }), "VALO_JSON", "bounds min has 2 entries");
  expectError(mesh([](json& m) { m.erase("bounds"); }), "VALO_JSON", "bounds");
  expectError(mesh([](json& m) { m["materials"] = json::array({7}); }), "VALO_RANGE", "material 0 is 7");
  expectError(mesh([](json& m) { m["materials"] = json::array({true}); }), "VALO_JSON", "material 0 is a boolean");
  expectError(mesh([](json& m) { m["submeshes"][0]["count"] = 95; }), "VALO_RANGE", "submesh 0 [0, +95)");
  expectError(mesh([](json& m) { m["submeshes"][0]["start"] = 3; }), "VALO_RANGE", "in the 96 indices");
  expectError(mesh([](json& m) { m["submeshes"][0]["material"] = 1; }), "VALO_RANGE", "uses material 1, but the mesh has 1");
  expectError(mesh([](json& m) { m["submeshes"][0].erase("material"); }), "VALO_JSON", "submesh 0 has no \"material\"");
  expectError(mesh([](json& m) { m["submeshes"] = json::object(); }), "VALO_JSON", "submeshes is an object");
  // 2.0 is an integer.
  expectReads(mesh([](json& m) {
    m["stride"] = 32.0;
    m["vertexCount"] = 25.0;
    m["submeshes"][0]["count"] = 96.0;
  }));

  // An index value past vertexCount, in the binary chunk.
  {
    auto [text, bin] = parts();
    bin[800] = 25;  // Ground's first index
    expectError(assemble(text, bin), "VALO_RANGE", "mesh 0 (Ground): index 0 is 25, past its 25 vertices");
  }

  // Sharing: the same views share one geometry, whose bytes count once, and must agree.
  {
    auto bytes = edited([](json& d) {
      for (int i = 0; i < 50; ++i) d["meshes"].push_back(d["meshes"][0]);
      d["nodes"][3]["mesh"] = 50;  // Ground
      d["nodes"][4]["mesh"] = 0;   // House
    });
    auto scene = readValo(bytes, "shared.valo");
    Node* ground = scene->find("Ground");
    Node* house = scene->find("House");
    ASSERT_TRUE(ground && ground->mesh && house && house->mesh);
    EXPECT_NE(ground->mesh, house->mesh);
    EXPECT_EQ(ground->mesh->geometry, house->mesh->geometry);
    EXPECT_EQ(ground->mesh->geometry->indexCount, 96);
  }
  expectError(edited([](json& d) {
                d["meshes"].push_back(d["meshes"][0]);
                d["meshes"].back()["bounds"]["max"][0] = 99;
              }),
              "VALO_RANGE", "mesh 7 (Ground) names the vertices and indices of mesh 0 (Ground) but has other bounds");
  expectError(edited([](json& d) {
                d["meshes"].push_back(d["meshes"][0]);
                d["meshes"].back()["attributes"][2]["normalized"] = true;
              }),
              "VALO_RANGE", "other attributes");
  // An absent flag equals false.
  expectReads(edited([](json& d) {
    d["meshes"].push_back(d["meshes"][0]);
    d["meshes"].back()["attributes"][2]["normalized"] = false;
  }));
  // The same vertices with other indices are another geometry: copied again, past the budget.
  expectError(edited([](json& d) {
                json m = d["meshes"][0];
                m["indices"] = {{"offset", 0}, {"length", 0}};
                m["indexCount"] = 0;
                m["submeshes"] = json::array();
                d["meshes"].push_back(m);
              }),
              "VALO_LIMIT", "mesh 7 (Ground) would bring the bytes copied");
}

TEST(ValoFile, Rule7And8LightsAndCameras) {
  expectError(edited([](json& d) { d["lights"][0]["kind"] = "area"; }), "VALO_JSON", "light 0 kind is \"area\"");
  expectError(edited([](json& d) { d["lights"][0].erase("direction"); }), "VALO_JSON", "light 0 has no \"direction\"");
  expectError(edited([](json& d) { d["lights"][1]["attenuation"] = json::array({1, 0}); }), "VALO_JSON", "light 1 attenuation has 2 entries");
  expectError(edited([](json& d) { d["lights"][1]["kind"] = "spot"; }), "VALO_JSON", "light 1 has no \"direction\"");
  expectError(edited([](json& d) {
                d["lights"][0]["kind"] = "spot";
                d["lights"][0]["attenuation"] = {1, 0, 0};
              }),
              "VALO_JSON", "light 0 has no \"innerAngle\"");
  expectReads(edited([](json& d) {
    d["lights"][1]["kind"] = "ambient";  // attenuation is not read
    d["lights"][1]["attenuation"] = "ignored";
  }));
  expectError(edited([](json& d) { d["lights"][0]["intensity"] = nullptr; }), "VALO_JSON", "intensity is null");
  expectError(edited([](json& d) { d["cameras"][0]["projection"] = "fisheye"; }), "VALO_JSON", "camera 0 projection");
  expectError(edited([](json& d) { d["cameras"][0].erase("orthoHeight"); }), "VALO_JSON", "camera 0 has no \"orthoHeight\"");
}

// The default scene's nodes: 0 the scene, 1 the file's root, 2 its top-level model Scenario, 3 Ground.
TEST(ValoFile, Rule9Nodes) {
  auto node = [](int i, const std::function<void(json&)>& edit) { return edited([&](json& d) { edit(d["nodes"][static_cast<size_t>(i)]); }); };
  expectError(node(0, [](json& n) { n["parent"] = 0; }), "VALO_JSON", "node 0 (valo-default.fbx) has parent 0");
  expectError(node(0, [](json& n) { n["parent"] = "-1"; }), "VALO_JSON", "parent is a string");
  expectError(node(3, [](json& n) { n["parent"] = 3; }), "VALO_RANGE", "node 3 (Ground) has parent 3");
  expectError(node(3, [](json& n) { n["parent"] = 0.5; }), "VALO_RANGE", "has parent 0.5");
  expectError(node(3, [](json& n) { n["matrix"].erase(15); }), "VALO_JSON", "matrix has 15 entries");
  expectError(node(3, [](json& n) { n["matrix"][3] = nullptr; }), "VALO_JSON", "matrix[3] is null");
  expectError(node(3, [](json& n) { n.erase("visible"); }), "VALO_JSON", "visible");
  expectError(node(3, [](json& n) { n["mesh"] = 7; }), "VALO_RANGE", "node 3 (Ground) mesh is 7, but the file has 7 meshes.");
  expectError(node(3, [](json& n) { n["mesh"] = nullptr; }), "VALO_JSON", "mesh is null");
  expectError(node(3, [](json& n) { n["camera"] = 1; }), "VALO_RANGE", "camera is 1");
  expectError(node(3, [](json& n) { n["light"] = "0"; }), "VALO_JSON", "light is a string");
  expectReads(node(3, [](json& n) { n["matrix"][0] = 1e308; }));  // a float's infinity, as Math.fround

  // Depth: the root is 0; 1024 below it reads, 1025 does not.
  auto chain = [](int length) {
    return edited([&](json& d) {
      json nodes = json::array();
      for (int i = 0; i < length; ++i) nodes.push_back({{"name", "n" + std::to_string(i)}, {"parent", i - 1}, {"matrix", d["nodes"][0]["matrix"]}, {"visible", true}});
      d["nodes"] = nodes;
    });
  };
  expectReads(chain(1025));
  expectError(chain(1026), "VALO_LIMIT", "node 1025 (n1025) is 1025 levels below the root");
}

namespace {
/** A linear curve's keys as FORMAT.md lays them out, appended to `bin` on a 16-byte boundary; its view. */
json appendCurve(std::vector<std::uint8_t>& bin, const std::vector<std::pair<double, float>>& keys, std::uint8_t interpolation = 2) {
  bin.resize((bin.size() + 15) / 16 * 16);
  const size_t at = bin.size(), n = keys.size();
  bin.resize(at + n * 29, 0);
  for (size_t k = 0; k < n; ++k) {
    std::memcpy(&bin[at + k * 8], &keys[k].first, 8);
    std::memcpy(&bin[at + n * 8 + k * 4], &keys[k].second, 4);
    bin[at + n * 28 + k] = interpolation;
  }
  return {{"keys", n}, {"data", {{"offset", at}, {"length", n * 29}}}, {"pre", {{"mode", "constant"}, {"repeat", -1}}}, {"post", {{"mode", "constant"}, {"repeat", -1}}}, {"default", 0}};
}

/** The default scene with a clip "turn" that turns node `node` about Y from 0 to 90 degrees over a second. */
std::vector<std::uint8_t> withClip(int node, const std::function<void(json&, std::vector<std::uint8_t>&)>& edit = nullptr) {
  auto [text, bin] = parts();
  json doc = json::parse(text);
  const json curve = appendCurve(bin, {{0.0, 0.0f}, {1.0, 90.0f}});
  doc["clips"] = json::array({{{"name", "turn"}, {"start", 0}, {"duration", 1}, {"frameRate", 30}, {"transforms", json::array({{{"node", node}, {"rotation", json::array({nullptr, curve, nullptr})}}})},
                               {"weights", json::array()}, {"lights", json::array()}, {"cameras", json::array()}}});
  if (edit) edit(doc, bin);
  return assemble(doc.dump(), bin, 2);
}

int riggedNode(const json& doc) {
  for (size_t i = 0; i < doc["nodes"].size(); ++i)
    if (doc["nodes"][i].contains("rig") && doc["nodes"][i].contains("mesh")) return static_cast<int>(i);
  return -1;
}
}  // namespace

TEST(ValoFile, Version2ClipsPoseRiggedNodesAsTheirRigWouldAtThatAngle) {
  const int k = riggedNode(json::parse(parts().first));
  ASSERT_GT(k, 0);
  auto scene = readValo(withClip(k), "turn.valo");
  ASSERT_EQ(scene->clips.size(), 1u);
  EXPECT_EQ(scene->clips[0]->channels(), 1u);
  // The same file with that node's stored rotation at 45 degrees, and no clip.
  auto expected = readValo(edited([&](json& d) { d["nodes"][k]["rig"]["rotation"] = {0, 45, 0}; }), "still.valo");
  poseScene(*expected, nullptr);
  expected->updateWorldMatrix();
  AnimationPlayer player(*scene, scene->clips);
  player.setTime(0.5);
  player.apply();
  std::vector<glm::mat4> a, b;
  scene->traverse([&](Node& n) { return a.push_back(n.worldMatrix), true; });
  expected->traverse([&](Node& n) { return b.push_back(n.worldMatrix), true; });
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "node " << i;
  // At its start the clip gives the stored pose: the node's rotation is 0.
  player.setTime(0);
  player.apply();
  auto rest = readValo(defaultScene(), "rest.valo");
  poseScene(*rest, nullptr);
  rest->updateWorldMatrix();
  std::vector<glm::mat4> c;
  rest->traverse([&](Node& n) { return c.push_back(n.worldMatrix), true; });
  size_t i = 0;
  scene->traverse([&](Node& n) {
    EXPECT_EQ(n.worldMatrix, c[i++]);
    return true;
  });
}

TEST(ValoFile, PlayerFoldsTimeByItsLoopMode) {
  const int k = riggedNode(json::parse(parts().first));
  auto scene = readValo(withClip(k), "turn.valo");
  AnimationPlayer player(*scene, scene->clips);
  player.play();
  player.update(2.25);
  EXPECT_DOUBLE_EQ(player.time(), 0.25);
  player.loop = LoopMode::PingPong;
  EXPECT_DOUBLE_EQ(player.time(), 0.25);
  player.setTime(1.75);
  EXPECT_DOUBLE_EQ(player.time(), 0.25);
  player.loop = LoopMode::Once;
  player.setTime(0.5);
  player.update(1);
  EXPECT_DOUBLE_EQ(player.time(), 1);
  EXPECT_FALSE(player.playing);
  // Exactly the end of a first run of a repeating clip is its end, not its start.
  player.loop = LoopMode::Repeat;
  player.setTime(1);
  EXPECT_DOUBLE_EQ(player.time(), 1);
  EXPECT_EQ(player.find("tur"), scene->clips[0].get());
  EXPECT_EQ(player.find("walk"), nullptr);
}

TEST(ValoFile, Version2RulesNameWhatIsWrong) {
  const int k = riggedNode(json::parse(parts().first));
  expectError(withClip(0), "VALO_RANGE", "clip 0 (turn) transform 0 node names node");
  expectError(withClip(k, [](json& d, std::vector<std::uint8_t>&) { d["clips"][0]["frameRate"] = 0; }), "VALO_RANGE", "frameRate is 0");
  expectError(withClip(k, [](json& d, std::vector<std::uint8_t>&) { d["clips"][0]["transforms"][0]["rotation"][1]["keys"] = 3; }), "VALO_RANGE", "bytes of keys");
  expectError(withClip(k, [](json& d, std::vector<std::uint8_t>& bin) {
                const size_t at = d["clips"][0]["transforms"][0]["rotation"][1]["data"]["offset"];
                const double late = 5;
                std::memcpy(&bin[at], &late, 8);  // key 0 after key 1
              }),
              "VALO_RANGE", "key 1 has a time out of order");
  expectError(withClip(k, [](json& d, std::vector<std::uint8_t>&) { d["clips"][0]["transforms"][0]["rotation"] = json::array({nullptr}); }), "VALO_JSON", "not a list of 3 curves");
  expectError(edited([&](json& d) { d["nodes"][k]["rig"]["inheritType"] = 7; }), "VALO_RANGE", "inheritType is 7");
  expectError(edited([&](json& d) { d["nodes"][k]["rig"]["eulerOrder"] = "XXY"; }), "VALO_JSON", "eulerOrder");
  expectError(edited([&](json& d) {
                d["meshes"][0]["skin"] = {{"bones", json::array({0})}, {"bindTransforms", {{"offset", 0}, {"length", 64}}}, {"method", "linear"}};
              }),
              "VALO_RANGE", "has a skin but no aSkinIndex");
  expectError(edited([&](json& d) { d["meshes"][0]["morphs"] = json::array({{{"name", "m"}, {"positions", {{"offset", 0}, {"length", 12}}}, {"relative", true}, {"weight", 0}}}); }), "VALO_RANGE",
              "blend shape 0 (m) has 12 bytes of positions");
}

// The twin's S3TC encoder and CPU mip chain (image/bc.cpp, image/mipmaps.cpp) against the TS
// core's: the digests are the ones tests/unit/bc.test.ts asserts for src/image/bc.ts.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

#include "format/valo_file.h"
#include "image/bc.h"
#include "image/compress.h"
#include "gl/egl_context.h"
#include "image/mipmaps.h"
#include "gl/texture.h"

using namespace valo;

namespace {
std::string fnv(const std::vector<std::uint8_t>& b) {
  std::uint32_t h = 2166136261u;
  for (auto x : b) h = (h ^ x) * 16777619u;
  char s[9];
  std::snprintf(s, sizeof s, "%x", h);
  return s;
}

const TextureSource& crateMap(std::unique_ptr<Scene>& scene) {
  std::ifstream in(VALO_PUBLIC "/default/valo-default.valo", std::ios::binary);
  scene = readValo({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}, "valo-default.valo");
  return *scene->find("Crate")->mesh->materials[0]->maps.at(MapSlot::Diffuse);
}
}  // namespace

TEST(BlockCompression, WritesTheSameBlocksAsTheTsCore) {
  std::unique_ptr<Scene> scene;
  const auto& map = crateMap(scene);
  std::string digests = fnv(encodeBlocks(map.pixels.data(), map.width, map.height, BlockFormat::Bc1));
  int w = map.width, h = map.height;
  for (const auto& level : map.mipLevels) {
    w = std::max(1, w / 2), h = std::max(1, h / 2);
    digests += " " + fnv(encodeBlocks(level.data(), w, h, BlockFormat::Bc1));
  }
  EXPECT_EQ(digests, "fed6b3ce 9ef709d2 fd0cbc57 457909fa 1d171b70 c81ba2d7 55d05c79");
  std::string etc = fnv(encodeBlocks(map.pixels.data(), map.width, map.height, BlockFormat::Etc2));
  w = map.width, h = map.height;
  for (const auto& level : map.mipLevels) {
    w = std::max(1, w / 2), h = std::max(1, h / 2);
    etc += " " + fnv(encodeBlocks(level.data(), w, h, BlockFormat::Etc2));
  }
  EXPECT_EQ(etc, "ae30d21f ff18cdfc 49a6528 247c6453 be234e6c 992b5ad2 963384b0");

  // 37x21 from integer arithmetic, as twinPattern() in tests/unit/bc.test.ts.
  const int pw = 37, ph = 21;
  std::vector<std::uint8_t> pattern(pw * ph * 4);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      std::uint8_t* p = &pattern[(y * pw + x) * 4];
      p[0] = (x * 7 + y * 3) % 256, p[1] = (x * x + y * 11) % 256, p[2] = (x * y * 5) % 256, p[3] = (255 - x * 6 + y) % 256;
    }
  EXPECT_EQ(blockFormatFor(pattern.data(), pw, ph), BlockFormat::Bc3);
  EXPECT_EQ(fnv(encodeBlocks(pattern.data(), pw, ph, BlockFormat::Bc3)), "55842703");
  EXPECT_EQ(fnv(encodeBlocks(pattern.data(), pw, ph, BlockFormat::Etc2)), "514e253");
  // A red and green checker, whose axis comes from the channel that varies most.
  std::vector<std::uint8_t> checker(64);
  for (int i = 0; i < 16; ++i) {
    const std::uint8_t red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255};
    std::copy(i % 2 ? red : green, (i % 2 ? red : green) + 4, &checker[i * 4]);
  }
  EXPECT_EQ(fnv(encodeBlocks(checker.data(), 4, 4, BlockFormat::Bc1)), "ca3b2304");
  EXPECT_EQ(blockByteLength(pw, ph, BlockFormat::Bc3), 10u * 6 * 16);
}

TEST(BlockCompression, TheCpuMipChainIsTheTsCoresChain) {
  std::unique_ptr<Scene> scene;
  const auto& map = crateMap(scene);  // its levels were built by src/image/mipmaps.ts
  EXPECT_EQ(buildMipChain(map.pixels.data(), map.width, map.height, ColorSpace::Srgb), map.mipLevels);
}

TEST(BlockCompression, CompressedTexturesUploadOnLlvmpipe) {
  EglContext context;
  std::unique_ptr<Scene> scene;
  const auto& map = crateMap(scene);
  TextureOptions o;
  o.compress = true;
  o.encoder = encodeTextureSync;
  // Without levels the chain is built on the CPU; with the file's, those are encoded.
  for (const auto* levels : {static_cast<const std::vector<std::vector<std::uint8_t>>*>(nullptr), &map.mipLevels}) {
    const auto made = levels ? std::make_unique<Texture>(map.pixels.data(), 64, 64, *levels, o) : std::make_unique<Texture>(map.pixels.data(), 64, 64, o);
    const Texture& t = *made;
    ASSERT_TRUE(t.compressed()) << "llvmpipe has GL_EXT_texture_compression_s3tc and GL_EXT_texture_sRGB";
    EXPECT_EQ(t.byteLength(), 2048u + 512 + 128 + 32 + 8 + 8 + 8);
    glBindTexture(GL_TEXTURE_2D, t.handle());
    GLint compressed = 0, format = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_COMPRESSED, &compressed);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    EXPECT_EQ(compressed, GL_TRUE);
    EXPECT_EQ(format, 0x8C4C);  // COMPRESSED_SRGB_S3TC_DXT1_EXT
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  // ETC2, which the twin uses where a device has no S3TC: llvmpipe decodes the TS core's
  // blocks to what tests/unit/bc.test.ts's decoder makes of them.
  {
    GLuint etc = 0;
    glGenTextures(1, &etc);
    glBindTexture(GL_TEXTURE_2D, etc);
    const auto blocks = encodeBlocks(map.pixels.data(), 64, 64, BlockFormat::Etc2);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x9274, 64, 64, 0, static_cast<GLsizei>(blocks.size()), blocks.data());
    std::vector<std::uint8_t> back(64 * 64 * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(fnv(back), "c64dafcb");
    glDeleteTextures(1, &etc);
  }
  // Sizes WebGL's S3TC rule refuses stay RGBA8, on desktop too.
  std::vector<std::uint8_t> odd(12 * 12 * 4, 200);
  Texture t(odd.data(), 12, 12, o);
  EXPECT_FALSE(t.compressed());
  EXPECT_EQ(t.byteLength(), 12u * 12 * 4 * 4 / 3);
}

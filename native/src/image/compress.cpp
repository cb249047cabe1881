#include "image/compress.h"

#include <algorithm>
#include <string>

#include "errors.h"
#include "image/bc.h"
#include "image/mipmaps.h"

namespace valo {

std::optional<BlockFormat> blockFormatOn(const BlockCaps& caps, ColorSpace colorSpace, const std::uint8_t* pixels, int width, int height) {
  const BlockFormat s3tc = blockFormatFor(pixels, width, height);
  if (colorSpace == ColorSpace::Srgb ? caps.s3tcSrgb : caps.s3tc) return s3tc;
  if (caps.etc && s3tc == BlockFormat::Bc1) return BlockFormat::Etc2;
  return std::nullopt;
}

std::optional<TextureBlocks> encodeTextureSync(const BlockCaps& caps, const std::uint8_t* pixels, int width, int height, const EncodeOptions& o) {
  const auto format = blockFormatOn(caps, o.colorSpace, pixels, width, height);
  if (!format) return std::nullopt;
  std::vector<std::vector<std::uint8_t>> built;
  const bool given = o.mipLevels && !o.mipLevels->empty();
  if (o.mipmaps && !given) built = buildMipChain(pixels, width, height, o.colorSpace);
  const auto& chain = given ? *o.mipLevels : built;
  TextureBlocks out{*format, {}};
  int w = width, h = height;
  for (std::size_t i = 0; i <= (o.mipmaps ? chain.size() : 0); ++i) {
    if (i > 0) {
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
      if (chain[i - 1].size() != static_cast<std::size_t>(w) * h * 4) {
        throw ValoError("TEXTURE_MIPS", o.name + ": mip level " + std::to_string(i) + " is not " + std::to_string(w) + "x" + std::to_string(h) + " RGBA8.");
      }
    }
    out.levels.push_back({w, h, encodeBlocks(i == 0 ? pixels : chain[i - 1].data(), w, h, *format)});
  }
  return out;
}

}  // namespace valo

// Mirrors src/gl/texture.ts: an RGBA8 image on the GPU, or S3TC/ETC2 blocks when asked, sRGB or
// linear, with mipmaps and anisotropic filtering, as the TS core sets it up.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "gl/image_source.h"

namespace valo {

enum class Wrap { Repeat, Clamp, Mirror };
/** S3TC's BC1 and BC3, and ETC2 RGB (opaque images only). */
enum class BlockFormat { Bc1, Bc3, Etc2 };

/** The block formats the current context takes: what `compress` can use. */
struct BlockCaps {
  bool s3tc = false;
  bool s3tcSrgb = false;
  bool etc = false;
};
const BlockCaps& blockCaps();

/** A compressed texture's levels, level 0 first. */
struct TextureBlocks {
  struct Level {
    int width, height;
    std::vector<std::uint8_t> data;
  };
  BlockFormat format;
  std::vector<Level> levels;
};

/** What an encoder is asked for: the colour space, and whether (and which) mip chain goes with level 0. */
struct EncodeOptions {
  ColorSpace colorSpace = ColorSpace::Srgb;
  bool mipmaps = true;
  /** Levels 1 and down given with the image; empty: the encoder builds them. */
  const std::vector<std::vector<std::uint8_t>>* mipLevels = nullptr;
  std::string name = "texture";
};

/** Makes a texture's blocks in a format the device takes, or nothing where none fits (encodeTextureSync in image/compress.h). */
using TextureEncoder = std::function<std::optional<TextureBlocks>(const BlockCaps&, const std::uint8_t* pixels, int width, int height, const EncodeOptions&)>;

struct TextureOptions {
  ColorSpace colorSpace = ColorSpace::Srgb;
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
  bool mipmaps = true;
  /** Up to the device's maximum; 1 (off) by default, as in the TS core: the extension leaves
   * its sample pattern to each implementation, so frames would differ between devices. */
  float anisotropy = 1;
  /** Block-compressed: S3TC where the device has it (sRGB formats for sRGB maps), BC1 or BC3
   * where alpha varies; else ETC2 for opaque images. Lossy, so off by default. As in the TS
   * core, sides must be powers of two of at least 4 (multiples of 4 without mipmaps);
   * otherwise, or with no format that fits, RGBA8. The blocks come from `encoder`. */
  bool compress = false;
  /** Makes the blocks `compress` uploads; without one the texture stays RGBA8, with a warning. */
  TextureEncoder encoder;
  std::string name = "texture";
};

class Texture {
 public:
  /** `pixels` are RGBA8, top row first, not premultiplied (what .valo files hold). */
  Texture(const std::uint8_t* pixels, int width, int height, const TextureOptions& options = {});
  /** With a ready-made mip chain: levels 1 and down to 1x1, each max(1, size / 2) of the one above. */
  Texture(const std::uint8_t* pixels, int width, int height, const std::vector<std::vector<std::uint8_t>>& mipLevels, const TextureOptions& options = {});
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  GLuint handle() const { return handle_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /** Bytes on the GPU, the mip chain included (4/3 of the base level as RGBA8). */
  std::size_t byteLength() const { return bytes_; }
  /** On the GPU as blocks, as asked and as the device allowed. */
  bool compressed() const { return compressed_; }

 private:
  GLuint handle_ = 0;
  int width_, height_;
  std::size_t bytes_ = 0;
  bool compressed_ = false;
};

/** The largest anisotropy the context offers, or 0 without the extension. */
float maxAnisotropy();

}  // namespace valo

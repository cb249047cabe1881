// Mirrors src/gl/texture.ts: an RGBA8 image on the GPU, or S3TC/ETC2 blocks when asked, sRGB or
// linear, with mipmaps and anisotropic filtering, as the TS core sets it up.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace valo {

enum class ColorSpace { Srgb, Linear };
enum class Wrap { Repeat, Clamp, Mirror };

struct TextureOptions {
  ColorSpace colorSpace = ColorSpace::Srgb;
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
  bool mipmaps = true;
  /** Up to the device's maximum; 1 (off) by default, as in the TS core: the extension leaves
   * its sample pattern to each implementation, so frames would differ between devices. */
  float anisotropy = 1;
  /** Block-compressed (gl/bc.h): S3TC where the device has it (sRGB formats for sRGB maps), BC1
   * or BC3 where alpha varies; else ETC2 for opaque images. Lossy, so off by default. As in
   * the TS core, sides must be powers of two of at least 4 (multiples of 4 without mipmaps);
   * otherwise, or with no format that fits, RGBA8. */
  bool compress = false;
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

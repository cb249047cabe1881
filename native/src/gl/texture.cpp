#include "gl/texture.h"

#include <algorithm>
#include <iostream>

#include "errors.h"

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif

namespace valo {

namespace {
constexpr GLenum kMaxAnisotropy = 0x84FF;  // GL_MAX_TEXTURE_MAX_ANISOTROPY(_EXT)
constexpr GLenum kAnisotropy = 0x84FE;     // GL_TEXTURE_MAX_ANISOTROPY(_EXT)

GLint wrapEnum(Wrap w) {
  switch (w) {
    case Wrap::Clamp: return GL_CLAMP_TO_EDGE;
    case Wrap::Mirror: return GL_MIRRORED_REPEAT;
    case Wrap::Repeat: break;
  }
  return GL_REPEAT;
}

// COMPRESSED_(S)RGB_S3TC_DXT1_EXT and COMPRESSED_(RGBA|SRGB_ALPHA)_S3TC_DXT5_EXT.
constexpr GLenum kBc1[2] = {0x83F0, 0x8C4C};
constexpr GLenum kBc3[2] = {0x83F3, 0x8C4F};
constexpr GLenum kEtc2[2] = {0x9274, 0x9275};  // COMPRESSED_(S)RGB8_ETC2

}  // namespace

const BlockCaps& blockCaps() {
  static const BlockCaps value = [] {
    BlockCaps v;
#ifdef __EMSCRIPTEN__
    const auto ctx = emscripten_webgl_get_current_context();
    v.s3tc = ctx && emscripten_webgl_enable_extension(ctx, "WEBGL_compressed_texture_s3tc");
    v.s3tcSrgb = ctx && emscripten_webgl_enable_extension(ctx, "WEBGL_compressed_texture_s3tc_srgb");
    v.etc = ctx && emscripten_webgl_enable_extension(ctx, "WEBGL_compressed_texture_etc");
#else
    v.s3tc = epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc");
    v.s3tcSrgb = v.s3tc && (epoxy_has_gl_extension("GL_EXT_texture_sRGB") || epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc_srgb"));
    // ETC2 is core in OpenGL 4.3 and OpenGL ES 3.0.
    v.etc = epoxy_is_desktop_gl() ? epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_ARB_ES3_compatibility") : epoxy_gl_version() >= 30;
#endif
    return v;
  }();
  return value;
}

namespace {
/** WebGL's S3TC rule, kept on desktop too so both cores compress the same textures: with a
 * mip chain, powers of two of at least 4; without, multiples of 4. */
bool blockAligned(int width, int height, bool mipmaps) {
  auto ok = [](int n) { return n <= 2 || n % 4 == 0; };
  if (width % 4 != 0 || height % 4 != 0) return false;
  if (!mipmaps) return true;
  for (int w = width, h = height; w > 1 || h > 1; w = std::max(1, w >> 1), h = std::max(1, h >> 1))
    if (!ok(w) || !ok(h)) return false;
  return true;
}
}  // namespace

float maxAnisotropy() {
  static const float value = [] {
#ifdef __EMSCRIPTEN__
    // The web build's context enables the extension when it is made (app/web_main.cpp).
    const bool has = emscripten_webgl_get_current_context() != 0;
#else
    const bool has = epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic") || epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic");
#endif
    GLfloat v = 0;
    if (has) {
      glGetFloatv(kMaxAnisotropy, &v);
      if (glGetError() != GL_NO_ERROR) v = 0;
    }
    return v;
  }();
  return value;
}

Texture::Texture(const std::uint8_t* pixels, int width, int height, const TextureOptions& o) : Texture(pixels, width, height, {}, o) {}

Texture::Texture(const std::uint8_t* pixels, int width, int height, const std::vector<std::vector<std::uint8_t>>& levels, const TextureOptions& o)
    : width_(width), height_(height) {
  if (width < 1 || height < 1) throw ValoError("TEXTURE_SIZE", o.name + ": a texture needs at least one pixel.");
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (width > maxSize || height > maxSize) {
    throw ValoError("TEXTURE_SIZE", o.name + ": " + std::to_string(width) + "x" + std::to_string(height) + " is larger than this device's MAX_TEXTURE_SIZE of " + std::to_string(maxSize) + ".");
  }
  glGenTextures(1, &handle_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, handle_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLint internal = o.colorSpace == ColorSpace::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  const bool srgb = o.colorSpace == ColorSpace::Srgb;
  std::optional<TextureBlocks> blocks;
  if (o.compress && blockAligned(width, height, o.mipmaps)) {
    if (o.encoder) {
      EncodeOptions e;
      e.colorSpace = o.colorSpace;
      e.mipmaps = o.mipmaps;
      e.mipLevels = levels.empty() ? nullptr : &levels;
      e.name = o.name;
      blocks = o.encoder(blockCaps(), pixels, width, height, e);
    } else {
      std::cerr << "valo: " << o.name << ": compress needs an encoder; it stays RGBA8.\n";
    }
  }
  compressed_ = blocks.has_value();
  if (compressed_) {
    const GLenum glFormat = (blocks->format == BlockFormat::Bc1 ? kBc1 : blocks->format == BlockFormat::Bc3 ? kBc3 : kEtc2)[srgb ? 1 : 0];
    for (std::size_t i = 0; i < blocks->levels.size(); ++i) {
      const auto& l = blocks->levels[i];
      glCompressedTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(i), glFormat, l.width, l.height, 0, static_cast<GLsizei>(l.data.size()), l.data.data());
      bytes_ += l.data.size();
    }
  } else {
    glTexImage2D(GL_TEXTURE_2D, 0, internal, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    if (o.mipmaps && !levels.empty()) {
      int w = width, h = height;
      for (size_t i = 0; i < levels.size(); ++i) {
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        if (levels[i].size() != static_cast<size_t>(w) * h * 4) throw ValoError("TEXTURE_MIPS", o.name + ": mip level " + std::to_string(i + 1) + " is not " + std::to_string(w) + "x" + std::to_string(h) + " RGBA8.");
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(i + 1), internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, levels[i].data());
      }
    } else if (o.mipmaps) {
      glGenerateMipmap(GL_TEXTURE_2D);
    }
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, o.mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapEnum(o.wrapS));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapEnum(o.wrapT));
  const float level = std::min(o.anisotropy, maxAnisotropy());
  if (o.mipmaps && level > 1) glTexParameterf(GL_TEXTURE_2D, kAnisotropy, level);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (!compressed_) {
    bytes_ = static_cast<std::size_t>(width) * height * 4;
    if (o.mipmaps) bytes_ = bytes_ * 4 / 3;
  }
}

Texture::~Texture() {
  if (handle_) glDeleteTextures(1, &handle_);
}

}  // namespace valo

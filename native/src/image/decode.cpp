#include "image/decode.h"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

#ifndef __EMSCRIPTEN__
#include <png.h>
#include <unistd.h>

#include <string>
#endif

#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_NO_HDR
#define STBI_NO_LINEAR
#include <stb/stb_image.h>

#include "errors.h"
#include "fbx/limits.h"

namespace valo {

#ifndef __EMSCRIPTEN__
namespace {
// libpng's failures jump here, out of the frames that hold the file; the caller cleans up.
void writePngTo(FILE* file, const std::string& path, const std::uint8_t* rgba, int width, int height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw ValoError("PNG_WRITE", path + ": libpng could not start.");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw ValoError("PNG_WRITE", path + ": writing the PNG failed (disk full?); the file there, if any, is unchanged.");
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, rgba + static_cast<size_t>(y) * width * 4);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}
}  // namespace

// Written to a temporary name beside the target and renamed over it once complete, so a
// crash, a full disk or a size limit leaves the old file (or none), never a partial one.
void writePng(const std::string& path, const std::uint8_t* rgba, int width, int height) {
  const std::string temp = path + ".tmp-" + std::to_string(static_cast<long>(getpid()));
  try {
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(temp.c_str(), "wb"), &std::fclose);
    if (!file) throw ValoError("PNG_WRITE", path + ": cannot open a file beside it for writing; is the folder there and writable?");
    writePngTo(file.get(), path, rgba, width, height);
    if (std::fflush(file.get()) != 0 || std::fclose(file.release()) != 0)
      throw ValoError("PNG_WRITE", path + ": writing the PNG failed (disk full?); the file there, if any, is unchanged.");
    if (std::rename(temp.c_str(), path.c_str()) != 0) throw ValoError("PNG_WRITE", path + ": the finished PNG could not be moved into place; the file there, if any, is unchanged.");
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}
#endif

namespace {

/**
 * The count of codes the first JPEG Huffman table past its limit declares, or 0 where every
 * table is sound. stb_image before 2.28 builds a table from its sixteen counts without
 * checking that they sum to at most 256, and writes past its arrays where they do not (the
 * fuzz harness found it, under UBSan): such a file is refused before stb reads it. The
 * markers are walked as stb walks them, the entropy-coded data after each scan skipped.
 */
int badHuffmanTable(const std::uint8_t* b, std::size_t n) {
  if (n < 4 || b[0] != 0xFF || b[1] != 0xD8) return 0;
  std::size_t p = 2;
  while (p + 4 <= n) {
    if (b[p] != 0xFF) return 0;  // stb reports the damage itself
    const std::uint8_t m = b[p + 1];
    if (m == 0xFF) {
      ++p;
      continue;
    }
    if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {
      p += 2;
      continue;
    }
    if (m == 0xD9) return 0;
    const std::size_t length = (static_cast<std::size_t>(b[p + 2]) << 8) | b[p + 3];
    if (m == 0xC4) {
      // As stb reads it: tables until the segment's length is spent, bytes past the file as 0.
      long left = static_cast<long>(length) - 2;
      std::size_t q = p + 4;
      while (left > 0 && q + 17 <= n) {
        int codes = 0;
        for (std::size_t i = 1; i <= 16; ++i) codes += b[q + i];
        if (codes > 256) return codes;
        left -= 17 + codes;
        q += 17 + static_cast<std::size_t>(codes);
      }
    }
    p += 2 + length;
    if (m == 0xDA)
      while (p + 1 < n && !(b[p] == 0xFF && b[p + 1] != 0x00 && !(b[p + 1] >= 0xD0 && b[p + 1] <= 0xD7))) ++p;
  }
  return 0;
}

}  // namespace

std::pair<std::uint64_t, std::uint64_t> declaredImageSize(const std::uint8_t* bytes, std::size_t length) {
  int w = 0, h = 0, channels = 0;
  if (length > static_cast<std::size_t>(std::numeric_limits<int>::max()) || badHuffmanTable(bytes, length) ||
      !stbi_info_from_memory(bytes, static_cast<int>(length), &w, &h, &channels))
    return {0, 0};
  // A top-down BMP declares a negative height, which stbi_info passes on as it is.
  return {static_cast<std::uint64_t>(std::abs(static_cast<long long>(w))), static_cast<std::uint64_t>(std::abs(static_cast<long long>(h)))};
}

RawImage decodeImage(const std::uint8_t* bytes, std::size_t length, const std::string& name, const Limits& limits) {
  int w = 0, h = 0, channels = 0;
  // stb_image takes an int length.
  if (length > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw ValoError("IMAGE_DECODE", name + ": the image is larger than 2 GiB.");
  if (const int codes = badHuffmanTable(bytes, length))
    throw ValoError("IMAGE_DECODE", name + ": a Huffman table of the JPEG declares " + std::to_string(codes) + " codes, where 256 is the most; the file is damaged.");
  // The size its header declares, held to the texture limit before a pixel is decoded: a
  // small file can declare 20000×20000.
  const auto [width, height] = declaredImageSize(bytes, length);
  within("texturePixels", width * height, limits.texturePixels,
         name + "'s pixels (" + std::to_string(width) + "x" + std::to_string(height) + ", as its header declares)");
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes, static_cast<int>(length), &w, &h, &channels, 4), &stbi_image_free);
  if (!data) throw ValoError("IMAGE_DECODE", name + ": the image could not be decoded (" + stbi_failure_reason() + "). valo reads PNG, JPEG, BMP, GIF and TGA here.");
  RawImage out;
  out.width = w;
  out.height = h;
  out.data.assign(data.get(), data.get() + static_cast<size_t>(w) * h * 4);
  return out;
}

}  // namespace valo

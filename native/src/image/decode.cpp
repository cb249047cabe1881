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

RawImage decodeImage(const std::uint8_t* bytes, std::size_t length, const std::string& name) {
  int w = 0, h = 0, channels = 0;
  // stb_image takes an int length.
  if (length > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw ValoError("IMAGE_DECODE", name + ": the image is larger than 2 GiB.");
  // The size its header declares, held to the texture limit before a pixel is decoded: a
  // small file can declare 20000×20000.
  if (stbi_info_from_memory(bytes, static_cast<int>(length), &w, &h, &channels)) {
    // A top-down BMP declares a negative height, which stbi_info passes on as it is.
    const std::uint64_t width = static_cast<std::uint64_t>(std::abs(static_cast<long long>(w)));
    const std::uint64_t height = static_cast<std::uint64_t>(std::abs(static_cast<long long>(h)));
    within("texturePixels", width * height, Limits{}.texturePixels,
           name + "'s pixels (" + std::to_string(width) + "x" + std::to_string(height) + ", as its header declares)");
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes, static_cast<int>(length), &w, &h, &channels, 4), &stbi_image_free);
  if (!data) throw ValoError("IMAGE_DECODE", name + ": the image could not be decoded (" + stbi_failure_reason() + "). valo reads PNG, JPEG, BMP, GIF and TGA here.");
  RawImage out;
  out.width = w;
  out.height = h;
  out.data.assign(data.get(), data.get() + static_cast<size_t>(w) * h * 4);
  return out;
}

}  // namespace valo

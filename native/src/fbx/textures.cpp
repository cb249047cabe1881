#include "fbx/textures.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace valo {

std::string baseName(const std::string& p) {
  const auto slash = p.find_last_of("/\\");
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

std::string lowerCase(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool insideFolder(const std::string& dir, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::canonical(dir.empty() ? "." : dir, ec);
  if (ec) return false;
  const fs::path real = fs::canonical(path, ec);
  if (ec || !fs::is_regular_file(real, ec)) return false;
  // Component by component: /models/a is not inside /models/ab.
  auto r = root.begin();
  auto p = real.begin();
  for (; r != root.end(); ++r, ++p)
    if (p == real.end() || *r != *p) return false;
  return p != real.end();
}

std::optional<FoundTexture> findTextureBeside(const std::string& dir, const std::string& written, std::string* refused) {
  std::string p = written;
  for (auto& c : p) if (c == '\\') c = '/';
  if (p.empty()) return std::nullopt;
  std::vector<std::string> candidates;
  if (p[0] != '/' && p.find(':') == std::string::npos) candidates.push_back(dir + "/" + p);
  candidates.push_back(dir + "/" + baseName(p));
  candidates.push_back(dir + "/" + lowerCase(baseName(p)));
  for (const auto& c : candidates) {
    // A path that names a directory (an empty or "dir/" texture path) is no texture;
    // reading one would throw from the stream.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(c, ec)) continue;
    if (!insideFolder(dir, c)) {
      if (refused && refused->empty()) *refused = c;
      continue;
    }
    std::ifstream in(c, std::ios::binary);
    if (!in) continue;
    return FoundTexture{baseName(c), {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}};
  }
  return std::nullopt;
}

RawImage missingTextureChecker() {
  RawImage img;
  img.width = img.height = 64;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool on = ((x / 8) + (y / 8)) % 2 == 0;
      img.data.insert(img.data.end(), {static_cast<std::uint8_t>(on ? 255 : 0), 0, static_cast<std::uint8_t>(on ? 255 : 0), 255});
    }
  return img;
}

}  // namespace valo

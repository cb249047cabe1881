// The twin's one rule for texture files (issue #32): a texture is a regular file inside the
// model's folder once symlinks are resolved; `..` out of it, a link out of it and a folder
// are refused, while textures beside the model and below it are found.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "fbx/textures.h"

using namespace valo;
namespace fs = std::filesystem;

namespace {

struct Tree {
  fs::path root = fs::temp_directory_path() / ("valo-textures-" + std::to_string(::getpid()));
  fs::path model = root / "model";
  Tree() {
    fs::remove_all(root);
    fs::create_directories(model / "maps");
    fs::create_directories(model / "textures");
    fs::create_directories(root / "secret");
    write(root / "secret" / "private.png", "secret");
    write(model / "beside.png", "beside");
    write(model / "maps" / "below.png", "below");
    fs::create_symlink(root / "secret" / "private.png", model / "link.png");
    fs::create_symlink(model / "beside.png", model / "inner-link.png");
  }
  ~Tree() { fs::remove_all(root); }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  std::string text(const std::optional<FoundTexture>& f) const { return f ? std::string(f->bytes.begin(), f->bytes.end()) : "(none)"; }
};

}  // namespace

TEST(TextureFolder, BesideAndBelowTheModelAreFound) {
  Tree t;
  EXPECT_EQ(t.text(findTextureBeside(t.model.string(), "beside.png")), "beside");
  EXPECT_EQ(t.text(findTextureBeside(t.model.string(), "maps/below.png")), "below");
  EXPECT_EQ(t.text(findTextureBeside(t.model.string(), "maps\\below.png")), "below");
  // A link that stays inside the folder is a file inside it.
  EXPECT_EQ(t.text(findTextureBeside(t.model.string(), "inner-link.png")), "beside");
}

TEST(TextureFolder, DotDotAndLinksOutOfTheFolderAreRefusedAndNamed) {
  Tree t;
  for (const char* written : {"../secret/private.png", "maps/../../secret/private.png", "link.png"}) {
    std::string refused;
    EXPECT_EQ(t.text(findTextureBeside(t.model.string(), written, &refused)), "(none)") << written;
    EXPECT_FALSE(refused.empty()) << written;
  }
  // An absolute path is only ever looked for by its base name beside the model.
  EXPECT_EQ(t.text(findTextureBeside(t.model.string(), (t.root / "secret" / "private.png").string())), "(none)");
  EXPECT_FALSE(insideFolder(t.model.string(), (t.root / "secret" / "private.png").string()));
  EXPECT_TRUE(insideFolder(t.model.string(), (t.model / "beside.png").string()));
}

TEST(TextureFolder, AFolderIsSkippedNotRead) {
  Tree t;
  EXPECT_EQ(t.text(findTextureBeside(t.model.string(), "textures")), "(none)");
  EXPECT_FALSE(insideFolder(t.model.string(), (t.model / "textures").string()));
}

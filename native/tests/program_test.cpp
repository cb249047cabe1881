#include <gtest/gtest.h>

#include "errors.h"
#include "gl/egl_context.h"
#include "gl/program.h"

using namespace valo;

namespace {
ShaderFile fixture(const std::string& name) { return {name, readTextFile(std::string(VALO_FIXTURES) + "/" + name)}; }
ShaderFile shared(const std::string& name) { return {name, readTextFile(std::string(VALO_SHADER_DIR) + "/" + name)}; }
}  // namespace

class ProgramTest : public ::testing::Test {
 protected:
  EglContext context;
};

TEST_F(ProgramTest, LinksTheSameFixtureFilesAsTheBrowserTests) {
  Program p({fixture("flat.vert"), fixture("flat.frag")});
  EXPECT_NE(p.handle(), 0u);
  EXPECT_EQ(p.attributes().count("aPosition"), 1u);
  EXPECT_EQ(p.uniforms().count("uTint"), 1u);
}

TEST_F(ProgramTest, ACompileErrorNamesTheFileStageAndLine) {
  try {
    Program p({fixture("flat.vert"), fixture("broken.frag")});
    FAIL() << "broken.frag compiled";
  } catch (const ShaderError& e) {
    EXPECT_EQ(e.code(), "SHADER_COMPILE");
    EXPECT_EQ(e.stage, "fragment");
    EXPECT_EQ(e.file, "broken.frag");
    EXPECT_EQ(e.line, 6);
    EXPECT_EQ(e.sourceLine, "  fragColor = c * 2.0 +;");
    EXPECT_NE(std::string(e.what()).find("broken.frag:6"), std::string::npos);
  }
}

TEST_F(ProgramTest, TheSharedMeshShadersCompileForEveryModeWithTheDesktopPrologue) {
  const auto includes = loadIncludes(VALO_SHADER_DIR);
  for (int mode = 0; mode <= 5; ++mode) {
    for (const char* wire : {"0", "1"}) {
      for (const char* maps : {"0", "63"}) {
        ProgramOptions o{{{"MODE", std::to_string(mode)}, {"WIREFRAME", wire}, {"NUM_DIRECTIONAL", "1"}, {"NUM_POINT", "2"}, {"NUM_SPOT", "1"}, {"MAPS", maps}}, includes, "mesh"};
        EXPECT_NO_THROW(Program({shared("mesh.vert"), shared("mesh.frag")}, o)) << "MODE " << mode << " WIREFRAME " << wire << " MAPS " << maps;
      }
    }
  }
}

#include <gtest/gtest.h>

#include "errors.h"
#include "gl/shader_source.h"

using namespace valo;

TEST(ShaderSource, StageFromExtensionAsInTheOriginalEngine) {
  EXPECT_EQ(stageFromFileName("a.vert"), ShaderStage::Vertex);
  EXPECT_EQ(stageFromFileName("a.FRAG"), ShaderStage::Fragment);
  EXPECT_EQ(stageFromFileName("a.tcs"), ShaderStage::TessControl);
  EXPECT_EQ(stageFromFileName("a.tese"), ShaderStage::TessEvaluation);
  EXPECT_EQ(stageFromFileName("a.geom"), ShaderStage::Geometry);
  EXPECT_THROW(stageFromFileName("a.txt"), ValoError);
}

TEST(ShaderSource, LineTableMapsThroughPrologueDefinesAndIncludes) {
  AssembleOptions o{{"#version 450 core"}, {{"MODE", "2"}}, {{"inc.glsl", "incA\nincB"}}};
  const auto a = assembleSource({"main.frag", "line1\n#include \"inc.glsl\"\nline3"}, o);
  ASSERT_EQ(a.lines.size(), 6u);
  EXPECT_EQ(a.lines[1].text, "#define MODE 2");
  EXPECT_EQ(a.lines[4].file, "inc.glsl");
  EXPECT_EQ(a.lines[4].line, 2);
  EXPECT_EQ(a.lines[5].file, "main.frag");
  EXPECT_EQ(a.lines[5].line, 3);
  EXPECT_THROW(assembleSource({"a.frag", "#version 300 es\n"}, {}), ShaderError);
  EXPECT_THROW(assembleSource({"a.frag", "#include \"nope.glsl\"\n"}, {}), ShaderError);
}

TEST(ShaderSource, ReadsMesaAndAngleLogs) {
  const auto mesa = parseShaderLog("0:7(14): error: syntax error, unexpected ';'\n");
  ASSERT_EQ(mesa.size(), 1u);
  EXPECT_EQ(mesa[0].line, 7);
  EXPECT_EQ(mesa[0].message, "syntax error, unexpected ';'");
  const auto angle = parseShaderLog("ERROR: 0:12: 'foo' : undeclared identifier\n");
  ASSERT_EQ(angle.size(), 1u);
  EXPECT_EQ(angle[0].line, 12);
}

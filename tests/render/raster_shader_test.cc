#include "render/raster_shader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "render/rasterizer.h"

namespace solobench::render::internal {
namespace {

// CompileShader needs a current context: a Rasterizer makes its own current
class RasterShaderTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
  Rasterizer rasterizer_{RasterOptions{.width = 8, .height = 8}};
};

TEST_F(RasterShaderTest, TheProgramsShadersCompile) {
  EXPECT_NE(CompileShader(GL_VERTEX_SHADER, kVertexShader), 0u);
  EXPECT_NE(CompileShader(GL_FRAGMENT_SHADER, kFragmentShader), 0u);
}

TEST_F(RasterShaderTest, AShaderThatDoesNotCompileReportsItsLog) {
  const char* broken = "#version 330 core\nvoid main() { undeclared_name = 1.0; }\n";
  try {
    CompileShader(GL_FRAGMENT_SHADER, broken);
    FAIL() << "a broken shader compiled";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("Rasterizer: fragment shader does not compile: ", 0), 0u) << what;
    EXPECT_NE(what.find("undeclared_name"), std::string::npos) << what;  // the driver's log
  }
}

}  // namespace
}  // namespace solobench::render::internal

#include "render/rasterizer.h"
#include "tests/robot_pose.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace solobench::render {
namespace {

using solobench::testing::kRobots;

// no display and no GPU: everything must come from OSMesa on the CPU
class RasterizerTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("DISPLAY"); }
};

using solobench::testing::DefaultPose;

Eigen::Vector3d PixelRgb(const Image& im, const Eigen::Vector2d& px) {
  const uint8_t* p = im.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
  return Eigen::Vector3d(p[0], p[1], p[2]) / 255.0;
}

// the shading factor k with pixel ≈ k·albedo, and the worst channel's miss
std::pair<double, double> FitShade(const Eigen::Vector3d& pixel, const Eigen::Vector3d& albedo) {
  const double k = pixel.dot(albedo) / albedo.dot(albedo);
  return {k, (pixel - k * albedo).cwiseAbs().maxCoeff()};
}

TEST_F(RasterizerTest, MakesACoreContext) {
  Rasterizer r;
  // core first: this machine's OSMesa gives it; a fallback would say "compatibility"
  EXPECT_EQ(r.context_description().rfind("OpenGL 3.3 core: ", 0), 0u) << r.context_description();
  EXPECT_NE(r.context_description().find("Mesa"), std::string::npos);
}

TEST_F(RasterizerTest, RobotInAKnownPose) {
  const sim::RobotModel model = sim::LoadRobotModel(kRobots, "solo8");
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0.4, -0.3, 0.25);
  X_WR.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  Scene scene;
  AddRobot(model, model.LinkPoses(X_WR, DefaultPose(model)), &scene);
  const ScenePrimitive* base = nullptr;
  for (const ScenePrimitive& p : scene.primitives)
    if (p.link == 0 && p.kind == sim::Primitive::Kind::kBox) base = &p;
  ASSERT_NE(base, nullptr);

  RasterOptions options;
  options.width = 320;
  options.height = 240;
  Rasterizer r(options);
  CameraSpec spec;
  const Eigen::Vector3d p_WB = base->X_WS.translation();
  const Camera camera =
      FixedCamera(p_WB + Eigen::Vector3d(-0.5, -0.6, 0.7), p_WB, r.aspect(), spec);
  const Image im = r.Draw(scene, camera);
  ASSERT_EQ(im.width, 320);
  ASSERT_EQ(im.height, 240);

  // the base's colour at its projected centre (its top face, lit), up to the shading factor
  const auto px = ProjectToPixel(camera, p_WB, im.width, im.height);
  ASSERT_TRUE(px);
  const Eigen::Vector3d albedo = base->rgba.head<3>();
  const auto [k, miss] = FitShade(PixelRgb(im, *px), albedo);
  EXPECT_GT(k, 0.3);
  EXPECT_LT(k, 1.2);
  EXPECT_LT(miss, 0.03) << "pixel " << PixelRgb(im, *px).transpose() << " albedo "
                        << albedo.transpose();

  // the corners are ground, not the base, and the picture is not uniform
  EXPECT_GT(FitShade(PixelRgb(im, Eigen::Vector2d(2, 2)), albedo).second, 0.05);
  EXPECT_GT(FitShade(PixelRgb(im, Eigen::Vector2d(5, 235)), albedo).second, 0.05);
  size_t differing = 0;
  for (size_t i = 3; i < im.rgb.size(); i += 3) differing += im.rgb[i] != im.rgb[0];
  EXPECT_GT(differing, im.rgb.size() / 3 / 4);  // not uniform
}

TEST_F(RasterizerTest, ImagesAreTopDown) {
  // a red box seen from above at the top of the picture stays at the top
  Scene scene;
  ScenePrimitive box;
  box.size = Eigen::Vector3d(0.4, 0.4, 0.1);
  box.X_WS.translation() = Eigen::Vector3d(0, 0.8, 0.05);
  box.rgba = Eigen::Vector4d(1, 0, 0, 1);
  scene.primitives.push_back(box);
  RasterOptions options;
  options.width = 200;
  options.height = 200;
  Rasterizer r(options);
  CameraSpec spec;
  const Camera top = TopCamera(Eigen::Vector2d::Zero(), 1.0, 1.0, spec);
  const Image im = r.Draw(scene, top);
  const auto px = ProjectToPixel(top, box.X_WS.translation(), 200, 200);
  ASSERT_TRUE(px);
  EXPECT_LT(px->y(), 40);  // +y is up in the top view
  const uint8_t* p = im.pixel(static_cast<int>(px->x()), static_cast<int>(px->y()));
  EXPECT_GT(p[0], 150);
  EXPECT_LT(p[1], 30);
  const uint8_t* mirrored = im.pixel(static_cast<int>(px->x()), 199 - static_cast<int>(px->y()));
  EXPECT_LT(mirrored[0], 220);
  EXPECT_GT(mirrored[1], 60);  // ground there, not the box
}

TEST_F(RasterizerTest, TerrainAndLines) {
  // a tilted 2×2 m patch under a yellow line: both drawn, the line in front
  sim::HeightField field;
  field.nx = field.ny = 21;
  field.cell_m = 0.1;
  field.origin_x_m = field.origin_y_m = -1;
  field.heights_m.resize(21 * 21);
  for (int iy = 0; iy < 21; ++iy)
    for (int ix = 0; ix < 21; ++ix) field.heights_m[iy * 21 + ix] = 0.02 * ix * 0.1;
  Scene scene;
  scene.terrain = MeshHeightField(field, -1, 1, -1, 1);
  ASSERT_FALSE(scene.terrain->indices.empty());
  Polyline line;
  line.points_W = {{-0.8, 0, 0.1}, {0.8, 0, 0.1}};
  line.rgba = Eigen::Vector4d(1, 1, 0, 1);
  line.width_px = 3;
  RasterOptions options;
  options.width = 160;
  options.height = 120;
  Rasterizer r(options);
  CameraSpec spec;
  const Camera top = TopCamera(Eigen::Vector2d::Zero(), 1.2, r.aspect(), spec);
  const Image im = r.Draw(scene, top, {line});
  const auto on_line = ProjectToPixel(top, Eigen::Vector3d(0.3, 0, 0.1), 160, 120);
  ASSERT_TRUE(on_line);
  const uint8_t* p = im.pixel(static_cast<int>(on_line->x()), static_cast<int>(on_line->y()));
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 255);
  EXPECT_EQ(p[2], 0);
  // height shading: the high (+x) end of the patch is lighter than the low end
  const auto low = ProjectToPixel(top, Eigen::Vector3d(-0.9, 0.5, 0), 160, 120);
  const auto high = ProjectToPixel(top, Eigen::Vector3d(0.9, 0.5, 0.04), 160, 120);
  ASSERT_TRUE(low && high);
  const uint8_t* lo = im.pixel(static_cast<int>(low->x()), static_cast<int>(low->y()));
  const uint8_t* hi = im.pixel(static_cast<int>(high->x()), static_cast<int>(high->y()));
  EXPECT_GT(hi[0] + hi[1] + hi[2], lo[0] + lo[1] + lo[2] + 60);
}

}  // namespace
}  // namespace solobench::render

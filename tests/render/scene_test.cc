#include "render/scene.h"
#include "tests/robot_pose.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace solobench::render {
namespace {

using solobench::testing::kRobots;

// a root pose with translation and a rotation about a skew axis, so frame mix-ups show
Eigen::Isometry3d SomeRootPose() {
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translate(Eigen::Vector3d(0.3, -1.2, 0.4));
  X_WR.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.5, 1.0).normalized()));
  return X_WR;
}

using solobench::testing::DefaultPose;

class SceneRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneRobot, DefaultPosePrimitives) {
  const sim::RobotModel model = sim::LoadRobotModel(kRobots, GetParam());
  const Eigen::Isometry3d X_WR = SomeRootPose();
  const std::vector<Eigen::Isometry3d> X_WL = model.LinkPoses(X_WR, DefaultPose(model));
  Scene scene;
  AddRobot(model, X_WL, &scene);

  // one primitive per visual, tagged with its link
  size_t visuals = 0;
  for (const sim::LinkModel& link : model.links) visuals += link.visuals.size();
  ASSERT_EQ(scene.primitives.size(), visuals);
  for (const ScenePrimitive& p : scene.primitives) {
    ASSERT_GE(p.link, 0);
    ASSERT_LT(p.link, static_cast<int>(model.links.size()));
  }

  // foot spheres at the foot links, 0.16·(cos 0.8 + cos 0.8) below the root
  ASSERT_EQ(model.foot_links.size(), 4u);
  for (int foot : model.foot_links) {
    int spheres = 0;
    for (const ScenePrimitive& p : scene.primitives) {
      if (p.link != foot || p.kind != sim::Primitive::Kind::kSphere) continue;
      ++spheres;
      EXPECT_LT((p.X_WS.translation() - X_WL[foot].translation()).norm(), 1e-9);
      const Eigen::Vector3d p_RS = X_WR.inverse() * p.X_WS.translation();
      EXPECT_GT(-p_RS.z(), 0.2229) << model.links[foot].name;
      EXPECT_LT(-p_RS.z(), 0.223) << model.links[foot].name;
    }
    EXPECT_EQ(spheres, 1) << model.links[foot].name;
  }

  // the root's base box: root pose times the visual origin, same size and colour
  int boxes = 0;
  size_t k = 0;
  for (const sim::Primitive& visual : model.links[0].visuals) {
    const ScenePrimitive& p = scene.primitives[k++];
    EXPECT_EQ(p.link, 0);
    EXPECT_EQ(p.kind, visual.kind);
    if (visual.kind != sim::Primitive::Kind::kBox) continue;
    ++boxes;
    EXPECT_TRUE(p.X_WS.isApprox(X_WR * visual.X_LS, 1e-12));
    EXPECT_EQ(p.size, visual.size);
    EXPECT_EQ(p.rgba, visual.rgba);
  }
  EXPECT_GE(boxes, 1);
}

INSTANTIATE_TEST_SUITE_P(Robots, SceneRobot, ::testing::Values("solo8", "solo9", "solo12"));

TEST(AddRobot, WrongPoseCountThrows) {
  const sim::RobotModel model = sim::LoadRobotModel(kRobots, "solo8");
  Scene scene;
  try {
    AddRobot(model, {Eigen::Isometry3d::Identity()}, &scene);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "AddRobot: expected " + std::to_string(model.links.size()) + " link poses, got 1");
  }
  EXPECT_TRUE(scene.primitives.empty());
}

TEST(AddContactMarkers, SpheresAtPoints) {
  Scene scene;
  AddContactMarkers({Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0, 0.5)}, 0.01, &scene);
  ASSERT_EQ(scene.primitives.size(), 2u);
  EXPECT_EQ(scene.primitives[1].kind, sim::Primitive::Kind::kSphere);
  EXPECT_EQ(scene.primitives[1].link, -1);
  EXPECT_EQ(scene.primitives[1].size.x(), 0.01);
  EXPECT_EQ(scene.primitives[0].X_WS.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(scene.primitives[0].X_WS.linear().isIdentity());
}

// a 3×3 field at cell 0.5 m from (-0.5, 1.0), heights h(ix, iy)
sim::HeightField Field3x3(double (*h)(double x, double y)) {
  sim::HeightField field;
  field.nx = field.ny = 3;
  field.cell_m = 0.5;
  field.origin_x_m = -0.5;
  field.origin_y_m = 1.0;
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 3; ++ix) field.heights_m.push_back(h(field.X(ix), field.Y(iy)));
  }
  return field;
}

TEST(MeshHeightField, ThreeByThreeGivesEightTriangles) {
  const sim::HeightField field =
      Field3x3([](double x, double y) { return 0.01 * std::sin(7 * x) + 0.02 * y * y; });
  const TerrainMesh mesh = MeshHeightField(field, -10, 10, -10, 10);
  ASSERT_EQ(mesh.vertices.size(), 9u);
  ASSERT_EQ(mesh.normals.size(), 9u);
  ASSERT_EQ(mesh.indices.size(), 8u * 3);
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 3; ++ix) {
      const Eigen::Vector3f& v = mesh.vertices[iy * 3 + ix];
      EXPECT_EQ(v.x(), static_cast<float>(field.X(ix)));
      EXPECT_EQ(v.y(), static_cast<float>(field.Y(iy)));
      EXPECT_EQ(v.z(), static_cast<float>(field.at(ix, iy)));
    }
  }
  // every triangle faces up and lies on HeightAt's surface (its centroid height matches)
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f a = mesh.vertices[mesh.indices[t]],
                          b = mesh.vertices[mesh.indices[t + 1]],
                          c = mesh.vertices[mesh.indices[t + 2]];
    EXPECT_GT((b - a).cross(c - a).z(), 0);
    const Eigen::Vector3f m = (a + b + c) / 3;
    EXPECT_NEAR(m.z(), field.HeightAt(m.x(), m.y()), 1e-6);
  }
}

TEST(MeshHeightField, FlatNormalsAreUp) {
  const TerrainMesh mesh =
      MeshHeightField(Field3x3([](double, double) { return 0.05; }), -10, 10, -10, 10);
  ASSERT_EQ(mesh.normals.size(), 9u);
  for (const Eigen::Vector3f& n : mesh.normals) {
    EXPECT_LT((n - Eigen::Vector3f::UnitZ()).norm(), 1e-6);
  }
}

TEST(MeshHeightField, TiltedPlaneNormalsArePlaneNormal) {
  // z = 0.3 x − 0.2 y + 0.1, normal ∝ (−0.3, 0.2, 1)
  const TerrainMesh mesh = MeshHeightField(
      Field3x3([](double x, double y) { return 0.3 * x - 0.2 * y + 0.1; }), -10, 10, -10, 10);
  const Eigen::Vector3f expected = Eigen::Vector3f(-0.3f, 0.2f, 1.0f).normalized();
  ASSERT_EQ(mesh.normals.size(), 9u);
  for (const Eigen::Vector3f& n : mesh.normals) EXPECT_LT((n - expected).norm(), 1e-6);
}

TEST(MeshHeightField, WindowSelectsSamples) {
  const sim::HeightField field = Field3x3([](double x, double) { return x; });
  // x in [0, 0.5] holds samples ix 1, 2 (edges inclusive); y in [1, 1.5] holds iy 0, 1
  const TerrainMesh mesh = MeshHeightField(field, 0.0, 0.5, 1.0, 1.5);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.indices.size(), 6u);
  EXPECT_EQ(mesh.vertices[0], Eigen::Vector3f(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3f(0.5f, 1.5f, 0.5f));
  // the window edge still uses a central difference across the field
  for (const Eigen::Vector3f& n : mesh.normals) {
    EXPECT_LT((n - Eigen::Vector3f(-1, 0, 1).normalized()).norm(), 1e-6);
  }
}

TEST(MeshHeightField, EmptyWindowOrFieldGivesEmptyMesh) {
  const sim::HeightField field = Field3x3([](double, double) { return 0.0; });
  for (const TerrainMesh& mesh :
       {MeshHeightField(field, 5, 6, 5, 6), MeshHeightField(field, 0.1, 0.4, -10, 10),
        MeshHeightField(field, 1, -1, -10, 10),
        MeshHeightField(sim::HeightField{}, -10, 10, -10, 10)}) {
    EXPECT_TRUE(mesh.vertices.empty());
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.indices.empty());
  }
}

}  // namespace
}  // namespace solobench::render

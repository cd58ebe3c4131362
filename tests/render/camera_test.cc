#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace solobench::render {
namespace {

TEST(Camera, LookAtPutsTheTargetOnTheAxis) {
  const Eigen::Vector3d eye(1, -2, 3), target(0.5, 0.2, 0.1);
  const Eigen::Matrix4d v = LookAt(eye, target, Eigen::Vector3d::UnitZ());
  const Eigen::Vector4d t_C = v * target.homogeneous();
  EXPECT_NEAR(t_C.x(), 0, 1e-12);
  EXPECT_NEAR(t_C.y(), 0, 1e-12);
  EXPECT_NEAR(t_C.z(), -(target - eye).norm(), 1e-12);
  EXPECT_NEAR((v * eye.homogeneous()).head<3>().norm(), 0, 1e-12);
  // a rigid transform, and world up appears up
  EXPECT_NEAR(
      (v.block<3, 3>(0, 0) * v.block<3, 3>(0, 0).transpose() - Eigen::Matrix3d::Identity()).norm(),
      0, 1e-12);
  EXPECT_GT((v.block<3, 3>(0, 0) * Eigen::Vector3d::UnitZ()).y(), 0);
  EXPECT_THROW(LookAt(eye, eye, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(LookAt(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()),
               std::invalid_argument);
}

TEST(Camera, PerspectiveMapsTheFrustumToTheUnitCube) {
  const double fov = 60 * M_PI / 180, aspect = 640.0 / 480, n = 0.1, f = 50;
  const Eigen::Matrix4d p = Perspective(fov, aspect, n, f);
  auto ndc = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector4d c = p * q.homogeneous();
    return Eigen::Vector3d(c.head<3>() / c.w());
  };
  EXPECT_NEAR(ndc(Eigen::Vector3d(0, 0, -n)).z(), -1, 1e-9);
  EXPECT_NEAR(ndc(Eigen::Vector3d(0, 0, -f)).z(), 1, 1e-9);
  // the top edge of the view at distance 2 is 2·tan(fov/2) up
  EXPECT_NEAR(ndc(Eigen::Vector3d(0, 2 * std::tan(fov / 2), -2)).y(), 1, 1e-12);
  EXPECT_NEAR(ndc(Eigen::Vector3d(2 * std::tan(fov / 2) * aspect, 0, -2)).x(), 1, 1e-12);
}

TEST(Camera, OrthographicMapsTheBox) {
  const Eigen::Matrix4d o = Orthographic(-2, 4, -1, 3, 0.5, 10);
  EXPECT_TRUE((o * Eigen::Vector4d(-2, -1, -0.5, 1)).isApprox(Eigen::Vector4d(-1, -1, -1, 1)));
  EXPECT_TRUE((o * Eigen::Vector4d(4, 3, -10, 1)).isApprox(Eigen::Vector4d(1, 1, 1, 1)));
}

TEST(Camera, ProjectToPixel) {
  CameraSpec spec;
  const int w = 640, h = 480;
  const Camera c = FixedCamera(Eigen::Vector3d(-3, 0, 1), Eigen::Vector3d(0, 0, 1),
                               static_cast<double>(w) / h, spec);
  // the target lands in the centre of the picture
  const auto centre = ProjectToPixel(c, Eigen::Vector3d(0, 0, 1), w, h);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320, 1e-9);
  EXPECT_NEAR(centre->y(), 240, 1e-9);
  // looking along +x, +y (the camera's left) is to the left, +z is up (smaller row)
  const auto left = ProjectToPixel(c, Eigen::Vector3d(0, 0.5, 1), w, h);
  const auto up = ProjectToPixel(c, Eigen::Vector3d(0, 0, 1.5), w, h);
  ASSERT_TRUE(left && up);
  EXPECT_LT(left->x(), 320);
  EXPECT_NEAR(left->y(), 240, 1e-9);
  EXPECT_LT(up->y(), 240);
  // half the vertical field of view up sits on the top edge
  const double t = std::tan(spec.fov_y_deg * M_PI / 360);
  const auto top = ProjectToPixel(c, Eigen::Vector3d(0, 0, 1 + 3 * t), w, h);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y(), 0, 1e-9);
  EXPECT_FALSE(ProjectToPixel(c, Eigen::Vector3d(-5, 0, 1), w, h));  // behind the eye
}

TEST(Camera, TopCameraShowsXRightYUp) {
  CameraSpec spec;
  const Camera c = TopCamera(Eigen::Vector2d(1, 2), 2.0, 2.0, spec);
  const auto centre = ProjectToPixel(c, Eigen::Vector3d(1, 2, 0.3), 400, 200);
  const auto corner = ProjectToPixel(c, Eigen::Vector3d(1 + 4, 2 + 2, 0), 400, 200);
  ASSERT_TRUE(centre && corner);
  EXPECT_NEAR(centre->x(), 200, 1e-9);
  EXPECT_NEAR(centre->y(), 100, 1e-9);
  EXPECT_NEAR(corner->x(), 400, 1e-9);  // +x right edge, +y top edge
  EXPECT_NEAR(corner->y(), 0, 1e-9);
}

TEST(Camera, FollowSnapsThenSmooths) {
  CameraSpec spec;
  spec.follow_time_constant_s = 0.5;
  CameraRig rig(spec, 4.0 / 3);
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0, 0, 0.3);
  const Camera c0 = rig.Update(X_WR, 0);
  // behind (−x), to the left (+y) and above the base
  EXPECT_NEAR(c0.eye_W.x(), -spec.follow_distance_m, 1e-12);
  EXPECT_NEAR(c0.eye_W.y(), spec.follow_side_m, 1e-12);
  EXPECT_NEAR(c0.eye_W.z(), 0.3 + spec.follow_height_m, 1e-12);
  // the base jumps 1 m forward: after one time constant the eye has gone 1 − 1/e of the way
  X_WR.translation().x() = 1;
  const Camera c1 = rig.Update(X_WR, 0.5);
  EXPECT_NEAR(c1.eye_W.x(), -spec.follow_distance_m + (1 - std::exp(-1.0)), 1e-12);
  // a base turned to +y puts the camera behind it along −y
  CameraRig snap(CameraSpec{}, 1.0);
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(snap.Update(turned, 0).eye_W.y(), -0.5);
}

TEST(Camera, ModeNames) {
  EXPECT_EQ(ParseCameraMode("top"), CameraMode::kTop);
  try {
    ParseCameraMode("side");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown camera \"side\" (allowed: follow, fixed, top)");
  }
}

}  // namespace
}  // namespace solobench::render

#include "harness/sim/observation.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

namespace solobench::sim {
namespace {

using solobench::testing::kRobots;

class ObservationTest : public ::testing::Test {
 protected:
  ObservationTest()
      : model_(LoadRobotModel(kRobots, "solo12")),
        world_(model_, WorldOptions{}, TerrainSpec{}, HeightField{}) {}

  // Places the robot in the air, tilted and moving as one rigid body.
  RobotState Place(const Eigen::Quaterniond& q_WR, const Eigen::Vector3d& v,
                   const Eigen::Vector3d& w) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q_WR.toRotationMatrix();
    X.translation() = Eigen::Vector3d(0.1, 0.2, 1.0);
    Eigen::VectorXd q(model_.num_dofs());
    for (int j = 0; j < model_.num_dofs(); ++j) q[j] = model_.joints[j].default_rad;
    world_.Reset(X, v, w, q, Eigen::VectorXd::Zero(model_.num_dofs()));
    return Observe(world_);
  }

  RobotModel model_;
  World world_;
};

TEST_F(ObservationTest, ProjectedGravityAndBaseFrameVelocities) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  const RobotState s = Place(q, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 0.5));
  // rolled by 0.3 rad: gravity appears in the base frame's y–z plane
  EXPECT_NEAR(s.gravity_R.x(), 0, 1e-12);
  EXPECT_NEAR(s.gravity_R.y(), -std::sin(0.3), 1e-12);
  EXPECT_NEAR(s.gravity_R.z(), -std::cos(0.3), 1e-12);
  EXPECT_LT((s.v_WB_R - q.conjugate() * s.v_WB_W).norm(), 1e-12);
  EXPECT_LT((s.w_WB_R - q.conjugate() * Eigen::Vector3d(0, 0, 0.5)).norm(), 1e-12);
  EXPECT_NEAR(s.RollPitchYaw().x(), 0.3, 1e-12);
  const Eigen::Vector4d xyzw = s.QuaternionXyzw();
  EXPECT_NEAR(xyzw[0], std::sin(0.15), 1e-12);
  EXPECT_NEAR(xyzw[3], std::cos(0.15), 1e-12);
}

// A robot spinning in free fall about its vertical axis turns past ±120° and 360°: the
// quaternion rebuilt from the rotation matrix jumps to −q on the way (Eigen switches branch
// when the trace goes negative), the continuous one never does, and both are the same rotation.
TEST(Observation, ContinuousQuaternionNeverJumpsSign) {
  const RobotModel model = LoadRobotModel(kRobots, "solo9");
  WorldOptions options;
  options.gravity_W.setZero();
  World world(model, options, TerrainSpec{}, HeightField{});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 2.0);
  Eigen::VectorXd q(model.num_dofs());
  for (int j = 0; j < model.num_dofs(); ++j) q[j] = model.joints[j].default_rad;
  world.Reset(X, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -4.0), q,
              Eigen::VectorXd::Zero(model.num_dofs()));
  RobotState previous = Observe(world);
  int matrix_flips = 0, continuous_flips = 0;
  double unwrapped_yaw = 0;
  for (int step = 0; step < 2500; ++step) {
    world.Step();
    const RobotState s = Observe(world);
    const Eigen::Vector4d c = s.ContinuousQuaternionXyzw();
    if (c.dot(previous.ContinuousQuaternionXyzw()) < 0) ++continuous_flips;
    if (s.QuaternionXyzw().dot(previous.QuaternionXyzw()) < 0) ++matrix_flips;
    const Eigen::Quaterniond integrated = world.q_WR_integrated();
    ASSERT_LT((c - integrated.coeffs()).norm(), 1e-12) << "step " << step;
    ASSERT_NEAR(c.norm(), 1.0, 1e-12);
    const double dyaw = s.RollPitchYaw().z() - previous.RollPitchYaw().z();
    unwrapped_yaw += std::remainder(dyaw, 2 * M_PI);
    previous = s;
  }
  EXPECT_LT(unwrapped_yaw, -2.2 * M_PI);  // turned more than a full circle
  EXPECT_GE(matrix_flips, 1);             // at −120°, where the matrix's trace turns negative
  EXPECT_EQ(continuous_flips, 0);
  // after a full turn and more the continuous quaternion is the start's negative side: w < 0
  EXPECT_LT(previous.ContinuousQuaternionXyzw()[3], 0);
}

TEST_F(ObservationTest, FootVelocitiesOfARigidMotion) {
  const Eigen::Vector3d v(0.4, -0.2, 0.1), w(0.2, -0.3, 0.7);
  const RobotState s = Place(Eigen::Quaterniond::Identity(), v, w);
  ASSERT_EQ(s.p_WF.size(), 4u);
  const Eigen::Vector3d p_com = world_.p_WBcm_W();
  for (size_t f = 0; f < 4; ++f) {
    const Eigen::Vector3d expected = v + w.cross(s.p_WF[f] - p_com);
    EXPECT_LT((s.v_WF_W[f] - expected).norm(), 1e-12) << f;
    EXPECT_FALSE(s.foot_contact[f]);  // in the air
    EXPECT_EQ(s.foot_force_W[f].norm(), 0.0);
  }
  EXPECT_EQ(s.q.size(), 12);
  EXPECT_EQ(s.tau.size(), 12);
}

}  // namespace
}  // namespace solobench::sim

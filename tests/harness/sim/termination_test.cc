#include "harness/sim/termination.h"

#include <gtest/gtest.h>

#include <limits>

#include "harness/sim/simulation.h"
#include "tests/source_paths.h"

namespace solobench::sim {
namespace {

using core::EpisodeStatus;

using solobench::testing::kRobots;

TEST(Termination, StandingRobotKeepsRunning) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  Simulation sim(model, SimulationSpec{}, 1);
  for (int k = 0; k < 50; ++k) EXPECT_FALSE(sim.ControlStep(sim.HoldDefaultPose()).done());
}

TEST(Termination, BaseOnTheGroundIsAFall) {
  // dropped upside down from 0.3 m: the base lands on the ground
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  Simulation sim(model, SimulationSpec{}, 1);
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0, 0, 0.3);
  X_WR.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  Eigen::VectorXd q(model.num_dofs());
  for (int j = 0; j < model.num_dofs(); ++j) q[j] = model.joints[j].default_rad;
  sim.world().Reset(X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q,
                    Eigen::VectorXd::Zero(model.num_dofs()));
  Termination t;
  for (int k = 0; k < 100 && !t.done(); ++k) t = sim.ControlStep(sim.HoldDefaultPose());
  ASSERT_EQ(t.status, EpisodeStatus::kFell);
  EXPECT_EQ(t.reason.rfind("base_link ground contact", 0), 0u) << t.reason;
}

TEST(Termination, OrientationAndHeightRules) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  SimulationSpec spec;
  spec.termination.min_base_height_m = 0.3;  // above the standing height
  Simulation sim(model, spec, 1);
  const Termination t = CheckTermination(spec.termination, sim.world(), sim.state());
  EXPECT_EQ(t.status, EpisodeStatus::kFell);
  EXPECT_EQ(t.reason.rfind("base height", 0), 0u) << t.reason;

  TerminationSpec roll;
  roll.max_roll_rad = 0.5;
  RobotState s = sim.state();
  s.q_WR = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX());
  EXPECT_EQ(CheckTermination(roll, sim.world(), s).reason, "|roll| 0.7 rad > 0.5 rad");
}

TEST(Termination, NanIsDivergedNotACrash) {
  const RobotModel model = LoadRobotModel(kRobots, "solo9");
  Simulation sim(model, SimulationSpec{}, 1);
  sim.world().SetBaseLinearVelocity(
      Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  const Termination t = sim.ControlStep(sim.HoldDefaultPose());
  EXPECT_EQ(t.status, EpisodeStatus::kDiverged);
  EXPECT_FALSE(t.reason.empty());
}

TEST(Termination, BlowUpIsDiverged) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  Simulation sim(model, SimulationSpec{}, 1);
  sim.world().SetBaseLinearVelocity(Eigen::Vector3d(0, 0, 80));
  const Termination t = sim.ControlStep(sim.HoldDefaultPose());
  EXPECT_EQ(t.status, EpisodeStatus::kDiverged);
  EXPECT_EQ(t.reason.rfind("base speed", 0), 0u) << t.reason;
}

}  // namespace
}  // namespace solobench::sim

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

// Puts the robot at rest in its default pose, its root at height z_m rolled by roll_rad, and
// holds that pose for up to `steps` control steps or until an episode rule fires.
Termination DropInDefaultPose(Simulation& sim, double z_m, double roll_rad, int steps) {
  const RobotModel& model = sim.world().model();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0, 0, z_m);
  X_WR.rotate(Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()));
  Eigen::VectorXd q(model.num_dofs());
  for (int j = 0; j < model.num_dofs(); ++j) q[j] = model.joints[j].default_rad;
  sim.world().Reset(X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q,
                    Eigen::VectorXd::Zero(model.num_dofs()));
  Termination t;
  for (int k = 0; k < steps && !t.done(); ++k) t = sim.ControlStep(sim.HoldDefaultPose());
  return t;
}

TEST(Termination, BaseOnTheGroundIsAFall) {
  // dropped upside down from 0.3 m: the base lands on the ground
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  Simulation sim(model, SimulationSpec{}, 1);
  const Termination t = DropInDefaultPose(sim, 0.3, M_PI, 100);
  ASSERT_EQ(t.status, EpisodeStatus::kFell);
  EXPECT_EQ(t.reason.rfind("base_link ground contact", 0), 0u) << t.reason;
}

// legged_gym's solo8 setup also ends an episode on an upper leg's contact: a robot lying on
// its side lands on its thighs first: a fall under that set, and under "base" only later,
// when the base comes down too.
TEST(Termination, ContactSetChoosesTheLinks) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  ASSERT_EQ(model.termination_sets.at("base_and_upper_legs").size(), 5u);
  ASSERT_EQ(model.termination_sets.at("base"), (std::vector<int>{0}));  // base_link
  const auto run = [&](const std::string& set) {
    SimulationSpec spec;
    spec.termination.contacts = set;
    Simulation sim(model, spec, 1);
    // rolled onto its left side, dropped from just above the ground
    return DropInDefaultPose(sim, 0.16, -M_PI / 2, 25);
  };
  const Termination upper = run("base_and_upper_legs");
  ASSERT_EQ(upper.status, EpisodeStatus::kFell);
  EXPECT_NE(upper.reason.find("UPPER_LEG ground contact"), std::string::npos) << upper.reason;
  const Termination base = run("base");
  ASSERT_EQ(base.status, EpisodeStatus::kFell);
  EXPECT_EQ(base.reason.rfind("base_link ground contact", 0), 0u) << base.reason;
  EXPECT_THROW(run("no_such_set"), std::invalid_argument);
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

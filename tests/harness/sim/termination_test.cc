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

// legged_gym's solo8 setup also ends an episode on an upper leg's contact: a robot lying on
// its side lands on its thighs first: a fall under that set, and under "base" only later,
// when the base comes down too.
TEST(Termination, ContactSetChoosesTheLinks) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  ASSERT_EQ(model.termination_sets.at("base_and_upper_legs").size(), 5u);
  ASSERT_EQ(model.termination_sets.at("base"), model.termination_links);
  const auto run = [&](const std::string& set) {
    SimulationSpec spec;
    spec.termination.contacts = set;
    Simulation sim(model, spec, 1);
    // the default pose, rolled onto its left side, dropped from just above the ground
    Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
    X_WR.translation() = Eigen::Vector3d(0, 0, 0.16);
    X_WR.rotate(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
    Eigen::VectorXd q(model.num_dofs());
    for (int j = 0; j < model.num_dofs(); ++j) q[j] = model.joints[j].default_rad;
    sim.world().Reset(X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q,
                      Eigen::VectorXd::Zero(model.num_dofs()));
    Termination t;
    for (int k = 0; k < 25 && !t.done(); ++k) t = sim.ControlStep(sim.HoldDefaultPose());
    return t;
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

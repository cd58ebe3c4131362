// The backends together: each registered under its name by RegisterBackends.
#include "harness/policy/backends.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

namespace solobench::episode {
namespace {

class Backends : public ::testing::Test {
 protected:
  void SetUp() override { policy::RegisterBackends(); }
};

using solobench::testing::kRobots;

TEST_F(Backends, PdHoldTargetsTheDefaultPoseWithStandingGains) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  const auto p = MakePolicy(PolicySpec{}, m);
  auto st = p->NewEpisode();
  std::vector<sim::JointCommand> out;
  p->Act(*st, sim::RobotState{}, CommandSample{}, &out);
  ASSERT_EQ(out.size(), 9u);
  for (int j = 0; j < 9; ++j) {
    EXPECT_EQ(out[j].q_target_rad, m.joints[j].default_rad);
    EXPECT_EQ(out[j].kp_Nm_per_rad, m.spec.standing_kp_Nm_per_rad);
  }
}

TEST_F(Backends, ReplayPlaysRowsThenHoldsTheLast) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  PolicySpec spec;
  spec.backend = "replay";
  spec.kp_Nm_per_rad = 3;
  spec.params["targets_rad"] = {std::vector<double>(8, 0.1), std::vector<double>(8, 0.2)};
  const auto p = MakePolicy(spec, m);
  auto st = p->NewEpisode();
  std::vector<sim::JointCommand> out;
  for (double expected : {0.1, 0.2, 0.2}) {
    p->Act(*st, sim::RobotState{}, CommandSample{}, &out);
    EXPECT_EQ(out[3].q_target_rad, expected);
    EXPECT_EQ(out[3].kp_Nm_per_rad, 3);
  }
  spec.params["targets_rad"] = {std::vector<double>(7, 0.1)};
  try {
    MakePolicy(spec, m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "replay: row 0 must have 8 joint targets");
  }
}

TEST_F(Backends, UnknownBackendListsTheRegisteredOnes) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  PolicySpec spec;
  spec.backend = "magic";
  try {
    MakePolicy(spec, m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown policy backend \"magic\" (allowed: onnx, pd_hold, replay, tg)");
  }
}

TEST_F(Backends, RegisteringAgainChangesNothing) {
  const auto before = PolicyBackendNames();
  policy::RegisterBackends();
  EXPECT_EQ(PolicyBackendNames(), before);
  EXPECT_EQ(before, (std::vector<std::string>{"onnx", "pd_hold", "replay", "tg"}));
}

}  // namespace
}  // namespace solobench::episode

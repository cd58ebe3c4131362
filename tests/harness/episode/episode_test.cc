#include "harness/episode/episode.h"

#include <gtest/gtest.h>

#include <limits>

namespace solobench::episode {
namespace {

const std::filesystem::path kRobots = std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "robots";

TEST(Episode, PdHoldSurvivesAndRecordsEveryControlStep) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  EpisodeSpec spec;
  spec.duration_s = 2.0;
  spec.commands.vx_m_s = 0.6;
  spec.commands.yaw_rate_rad_s = -0.4;
  spec.metrics.steady_start_s = 0.5;
  const auto policy = MakePolicy(spec.policy, m);
  const EpisodeOutcome out = RunEpisode(m, *policy, spec, 1);
  EXPECT_EQ(out.status, core::EpisodeStatus::kSurvived);
  EXPECT_EQ(out.trajectory.samples.size(), 101u);  // t = 0 plus 100 steps of 20 ms
  EXPECT_NEAR(out.trajectory.end_time_s, 2.0, 1e-9);
  EXPECT_EQ(out.trajectory.samples.back().cmd_yaw_rate_rad_s, -0.4);
  EXPECT_EQ(out.trajectory.waist_joint, 4);
  EXPECT_EQ(out.trajectory.foot_names, (std::vector<std::string>{"FL", "FR", "HL", "HR"}));
  EXPECT_EQ(out.trajectory.status, core::EpisodeStatus::kSurvived);
  // a standing robot tracks none of a turning command: the metric says so
  EXPECT_NEAR(out.metrics.at("yaw_rate_mae_rad_s"), 0.4, 0.05);
}

// A policy that goes NaN at a given control step.
class NanAt : public Policy {
 public:
  explicit NanAt(int step) : step_(step) {}
  std::string name() const override { return "nan"; }
  struct State : PolicyState {
    int k = 0;
  };
  std::unique_ptr<PolicyState> NewEpisode() const override { return std::make_unique<State>(); }
  void Act(PolicyState& s, const sim::RobotState&, const CommandSample&,
           std::vector<sim::JointCommand>* out) const override {
    out->assign(out->size(), sim::JointCommand{});
    if (static_cast<State&>(s).k++ == step_)
      (*out)[2].q_target_rad = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  int step_;
};

TEST(Episode, NanActionIsDivergedWithStepAndJoint) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  EpisodeSpec spec;
  spec.duration_s = 1.0;
  const EpisodeOutcome out = RunEpisode(m, NanAt(7), spec, 1);
  EXPECT_EQ(out.status, core::EpisodeStatus::kDiverged);
  EXPECT_EQ(out.reason, "non-finite action at control step 7, joint FR_HFE");
  EXPECT_EQ(out.trajectory.samples.size(), 8u);
}

TEST(Episode, CancelStopsAtTheNextControlStep) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  EpisodeSpec spec;
  std::atomic<bool> cancel{true};
  const auto policy = MakePolicy(spec.policy, m);
  const EpisodeOutcome out = RunEpisode(m, *policy, spec, 1, {.cancel = &cancel});
  EXPECT_TRUE(out.cancelled);
  EXPECT_EQ(out.trajectory.samples.size(), 1u);
}

}  // namespace
}  // namespace solobench::episode

#include "harness/episode/episode.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <limits>

namespace solobench::episode {
namespace {

using solobench::testing::kRobots;

// Holds the default pose with the robot's standing gains (the pd_hold backend's behaviour,
// without the backends library this layer sits below).
class Hold : public Policy {
 public:
  explicit Hold(const sim::RobotModel& m) {
    for (const auto& j : m.joints)
      hold_.push_back({j.default_rad, 0.0, m.spec.standing_kp_Nm_per_rad,
                       m.spec.standing_kd_Nm_s_per_rad, 0.0});
  }
  std::string name() const override { return "hold"; }
  std::unique_ptr<PolicyState> NewEpisode() const override {
    return std::make_unique<PolicyState>();
  }
  void Act(PolicyState&, const sim::RobotState&, const CommandSample&,
           std::vector<sim::JointCommand>* out) const override {
    *out = hold_;
  }

 private:
  std::vector<sim::JointCommand> hold_;
};

TEST(Episode, PdHoldSurvivesAndRecordsEveryControlStep) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  EpisodeSpec spec;
  spec.duration_s = 2.0;
  spec.commands.vx_m_s = 0.6;
  spec.commands.yaw_rate_rad_s = -0.4;
  spec.metrics.steady_start_s = 0.5;
  const EpisodeOutcome out = RunEpisode(m, Hold(m), spec, 1);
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

// A policy trained around its own default pose (the solo8 fork's hind legs at −1.0 / +2.0)
// spawns in it: its first observation is the pose its training started from.
class OwnPose : public Hold {
 public:
  OwnPose(const sim::RobotModel& m, Eigen::VectorXd pose) : Hold(m), pose_(std::move(pose)) {}
  std::optional<Eigen::VectorXd> default_pose_rad() const override { return pose_; }

 private:
  Eigen::VectorXd pose_;
};

TEST(Episode, APolicysOwnDefaultPoseIsWhereItSpawns) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  Eigen::VectorXd pose(8);
  pose << 0.8, -1.6, 0.8, -1.6, -1.0, 2.0, -1.0, 2.0;
  EpisodeSpec spec;
  spec.duration_s = 0.1;
  const EpisodeOutcome own = RunEpisode(m, OwnPose(m, pose), spec, 1);
  const EpisodeOutcome robots = RunEpisode(m, Hold(m), spec, 1);
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR(own.trajectory.samples[0].q[j], pose[j], 1e-9) << j;
    EXPECT_NEAR(robots.trajectory.samples[0].q[j], m.joints[j].default_rad, 1e-9) << j;
  }
  EXPECT_GT(std::abs(pose[5] - m.joints[5].default_rad), 1.0);  // the hind knees differ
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
  const EpisodeOutcome out = RunEpisode(m, Hold(m), spec, 1, {.cancel = &cancel});
  EXPECT_TRUE(out.cancelled);
  EXPECT_EQ(out.trajectory.samples.size(), 1u);
}

// Counts what it is shown; the last step's termination and time are kept.
struct Counter : EpisodeObserver {
  int resets = 0, steps = 0;
  double last_t_s = -1;
  bool last_done = false;
  void OnReset(const sim::Simulation& sim, const PolicyState&) override {
    ++resets;
    last_t_s = sim.state().t_s;
  }
  void OnStep(const StepView& step) override {
    ++steps;
    EXPECT_EQ(step.action.size(), static_cast<size_t>(step.sim.state().q.size()));
    last_t_s = step.sim.state().t_s;
    last_done = step.termination.done();
  }
};

TEST(Episode, TheObserverSeesTheResetAndEveryStepTheRecordedRunHas) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  EpisodeSpec spec;
  spec.duration_s = 1.0;
  spec.metrics.steady_start_s = 0.5;
  Counter seen;
  const EpisodeOutcome recorded = RunEpisode(m, Hold(m), spec, 3, {.observer = &seen});
  EXPECT_EQ(seen.resets, 1);
  EXPECT_EQ(seen.steps, 50);
  EXPECT_EQ(seen.last_t_s, recorded.trajectory.end_time_s);
  EXPECT_FALSE(seen.last_done);
  // unrecorded: the same episode, without the trajectory and metrics
  Counter again;
  const EpisodeOutcome bare =
      RunEpisode(m, Hold(m), spec, 3, {.observer = &again, .record = false});
  EXPECT_EQ(again.steps, 50);
  EXPECT_EQ(bare.status, recorded.status);
  EXPECT_EQ(bare.trajectory.end_time_s, recorded.trajectory.end_time_s);
  EXPECT_TRUE(bare.trajectory.samples.empty());
  EXPECT_TRUE(bare.metrics.empty());
  EXPECT_FALSE(recorded.metrics.empty());
}

TEST(Episode, ARefusedActionIsNotObserved) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  EpisodeSpec spec;
  spec.duration_s = 1.0;
  Counter seen;
  RunEpisode(m, NanAt(7), spec, 1, {.observer = &seen});
  EXPECT_EQ(seen.steps, 7);  // steps 0..6 ran; step 7's action was refused
}

}  // namespace
}  // namespace solobench::episode

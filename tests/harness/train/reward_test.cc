#include "harness/train/reward.h"

#include <gtest/gtest.h>

#include <cmath>

namespace solobench::train {
namespace {

sim::RobotState StandingState() {
  sim::RobotState s;
  s.q = s.dq = Eigen::VectorXd::Zero(8);
  s.foot_contact = {true, true, true, true};
  s.p_WF.assign(4, Eigen::Vector3d(0, 0, 0.017));
  s.v_WF_W.assign(4, Eigen::Vector3d::Zero());
  return s;
}

const std::array<bool, 4> kAllStance{};
const std::array<double, 4> kNoProgress{};

TEST(Reward, PerfectTrackingEarnsTheFullWeights) {
  RewardConfig c;
  c.w_gait = 0.3;
  const sim::RobotState s = StandingState();
  const Eigen::VectorXd t = Eigen::VectorXd::Zero(8);
  const RewardTerms r =
      StepReward(c, s, {0.5, -0.2}, {0.5, -0.2}, t, t, kAllStance, kNoProgress, 0.017);
  EXPECT_DOUBLE_EQ(r.vx, c.w_vx);
  EXPECT_DOUBLE_EQ(r.yaw, c.w_yaw);
  EXPECT_DOUBLE_EQ(r.slip, 0.0);
  EXPECT_DOUBLE_EQ(r.action_rate, 0.0);
  EXPECT_DOUBLE_EQ(r.gait, 0.3);  // all four feet down, as the schedule says
  EXPECT_DOUBLE_EQ(r.total(), c.w_vx + c.w_yaw + 0.3 + c.alive);
}

TEST(Reward, EachPenaltyHasItsDocumentedSize) {
  RewardConfig c;
  c.w_gait = 1.0;
  sim::RobotState s = StandingState();
  s.v_WF_W[0] = {0.3, 0.4, 0};   // FL slides at 0.5 m/s
  s.p_WF[3].z() = 0.017 + 0.01;  // HR in mid-swing 1 cm up, target 4 cm
  s.foot_contact[3] = false;
  s.foot_contact[1] = false;  // FR lifted during its stance: disagrees with the schedule
  std::array<bool, 4> swing{false, false, false, true};
  std::array<double, 4> progress{0, 0, 0, 0.5};
  Eigen::VectorXd t = Eigen::VectorXd::Zero(8), prev = Eigen::VectorXd::Zero(8);
  t[2] = 0.1;
  const RewardTerms r = StepReward(c, s, {0.5, 0.0}, {0.3, 0.1}, t, prev, swing, progress, 0.017);
  EXPECT_NEAR(r.vx, c.w_vx * std::exp(-0.04 / c.tracking_sigma), 1e-12);
  EXPECT_NEAR(r.yaw, c.w_yaw * std::exp(-0.01 / c.tracking_sigma), 1e-12);
  EXPECT_NEAR(r.slip, c.w_slip * 0.25, 1e-12);
  EXPECT_NEAR(r.clearance, c.w_clearance * 0.75, 1e-12);
  EXPECT_NEAR(r.action_rate, c.w_action_rate * 0.01, 1e-12);
  EXPECT_NEAR(r.gait, 0.75, 1e-12);  // FL, HL, HR agree; FR does not
}

TEST(Reward, FilteredSpeedsFollowWithTheTimeConstant) {
  RewardConfig c;
  EXPECT_EQ(FilterSpeeds(c, {0, 0}, {1, 2}, 0.02).vx_m_s, 1.0);  // no filter: the speeds now
  c.tracking_filter_s = 0.5;
  TrackedSpeeds f;
  for (int i = 0; i < 25; ++i) f = FilterSpeeds(c, f, {1.0, -0.4}, 0.02);  // 0.5 s
  EXPECT_NEAR(f.vx_m_s, 1 - std::pow(0.5 / 0.52, 25), 1e-12);              // ≈ 1 − e⁻¹
  EXPECT_NEAR(f.yaw_rate_rad_s, -0.4 * (1 - std::pow(0.5 / 0.52, 25)), 1e-12);
  // A sway about a mean filters down to the mean.
  f = {};
  for (int i = 0; i < 2000; ++i)
    f = FilterSpeeds(c, f, {0.0, -0.4 + std::sin(2 * M_PI * 2.5 * i * 0.02)}, 0.02);
  EXPECT_NEAR(f.yaw_rate_rad_s, -0.4, 0.15);  // the ripple left of a ±1 rad/s sway is ±0.13
}

TEST(Reward, ConfigRoundTrip) {
  RewardConfig c;
  c.w_gait = 0.42;
  c.tracking_filter_s = 0.3;
  const RewardConfig d = RewardConfigFromJson(RewardConfigToJson(c));
  EXPECT_EQ(d.w_gait, 0.42);
  EXPECT_EQ(d.tracking_filter_s, 0.3);
  EXPECT_EQ(RewardConfigToJson(d).dump(), RewardConfigToJson(c).dump());
}

}  // namespace
}  // namespace solobench::train

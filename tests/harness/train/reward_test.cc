#include "harness/train/reward.h"

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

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

TEST(Reward, PairTermCountsThePairsWhoseFeetAgree) {
  RewardConfig c;
  c.w_pair_sync = 0.8;
  sim::RobotState s = StandingState();
  const Eigen::VectorXd t = Eigen::VectorXd::Zero(8);
  const std::array<FootPair, 2> trot{{{0, 3}, {1, 2}}};
  auto pair_term = [&](std::span<const FootPair> pairs) {
    return StepReward(c, s, {0.5, 0.0}, {0.5, 0.0}, t, t, kAllStance, kNoProgress, 0.017, pairs)
        .pair_sync;
  };
  EXPECT_DOUBLE_EQ(pair_term(trot), 0.8);  // all four down: both pairs agree
  s.foot_contact = {false, true, true, false};
  EXPECT_DOUBLE_EQ(pair_term(trot), 0.8);  // FL+HR up, FR+HL down: a trot's stance
  s.foot_contact = {false, true, true, true};
  EXPECT_DOUBLE_EQ(pair_term(trot), 0.4);  // HR landed before FL
  s.foot_contact = {true, false, false, true};
  const std::array<FootPair, 2> bound{{{0, 1}, {2, 3}}};
  EXPECT_DOUBLE_EQ(pair_term(bound), 0.0);  // diagonal stance: neither bound pair agrees
  EXPECT_DOUBLE_EQ(pair_term({}), 0.0);     // a gait without pairs
  const RewardTerms r =
      StepReward(c, s, {0.5, 0.0}, {0.5, 0.0}, t, t, kAllStance, kNoProgress, 0.017, trot);
  EXPECT_DOUBLE_EQ(r.total(), c.w_vx + c.w_yaw + c.alive + 0.8);  // counted in the total
}

TEST(Reward, SupportTermPaysWhileEnoughFeetAreDown) {
  RewardConfig c;
  c.w_support = 0.6;
  sim::RobotState s = StandingState();
  const Eigen::VectorXd t = Eigen::VectorXd::Zero(8);
  auto support = [&] {
    return StepReward(c, s, {0.5, 0.0}, {0.5, 0.0}, t, t, kAllStance, kNoProgress, 0.017).support;
  };
  EXPECT_DOUBLE_EQ(support(), 0.6);  // four down
  s.foot_contact = {true, true, false, true};
  EXPECT_DOUBLE_EQ(support(), 0.6);  // three: a walk's support
  s.foot_contact = {false, true, true, false};
  EXPECT_DOUBLE_EQ(support(), 0.0);  // two: a trot's
  c.support_min_feet = 2;
  EXPECT_DOUBLE_EQ(support(), 0.6);
  c.w_support = 0;
  EXPECT_DOUBLE_EQ(support(), 0.0);  // off by default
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
  // The pair term's weight is written only when set, so configs from before it keep their text.
  EXPECT_FALSE(RewardConfigToJson(c).contains("w_pair_sync"));
  c.w_pair_sync = 0.7;
  EXPECT_EQ(RewardConfigFromJson(RewardConfigToJson(c)).w_pair_sync, 0.7);
  EXPECT_FALSE(RewardConfigToJson(c).contains("w_support"));
  c.w_support = 0.4;
  c.support_min_feet = 2;
  const RewardConfig e = RewardConfigFromJson(RewardConfigToJson(c));
  EXPECT_EQ(e.w_support, 0.4);
  EXPECT_EQ(e.support_min_feet, 2);
}

TEST(Reward, ConfigRefusesUnknownKeys) {
  nlohmann::ordered_json j = RewardConfigToJson(RewardConfig{});
  j["w_pair_snyc"] = 1.0;
  const auto error_of = [](const nlohmann::ordered_json& bad) {
    try {
      RewardConfigFromJson(bad);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  EXPECT_EQ(error_of(j),
            "reward config: /w_pair_snyc: expected one of the keys tracking_sigma, "
            "tracking_filter_s, w_vx, w_yaw, w_slip, w_clearance, clearance_target_m, "
            "w_action_rate, w_gait, alive, w_pair_sync, w_support, support_min_feet, got unknown "
            "key \"w_pair_snyc\"");
  EXPECT_EQ(error_of(nlohmann::ordered_json::array()),
            "reward config: expected an object, got an array");
  nlohmann::ordered_json five = {{"w_support", 1.0}, {"support_min_feet", 5}};
  EXPECT_EQ(error_of(five), "reward config: /support_min_feet: expected integer in [1, 4], got 5");
}

}  // namespace
}  // namespace solobench::train

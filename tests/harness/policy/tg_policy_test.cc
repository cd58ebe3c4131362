#include "harness/policy/tg_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "metrics/gait.h"
#include "tests/robot_pose.h"
#include "tests/source_paths.h"

namespace solobench::policy {
namespace {

using solobench::testing::kRobots;

using solobench::testing::DefaultPose;

// Touchdown phase (swing → stance) of each foot over one TG cycle, in cycles, and stance share.
void Pattern(const TgPolicy& p, std::array<double, 4>* touchdown, std::array<double, 4>* duty,
             const episode::CommandSample& command = {0.5, 0}) {
  const int steps = 1000;
  std::array<bool, 4> prev{}, sw{};
  std::array<int, 4> stance{};
  p.TgOffsets(-1.0 / steps, command, Eigen::Vector4d::Zero(), &prev, nullptr);
  touchdown->fill(NAN);
  for (int i = 0; i < steps; ++i) {
    const double ph = static_cast<double>(i) / steps;
    p.TgOffsets(ph, command, Eigen::Vector4d::Zero(), &sw, nullptr);
    for (int k = 0; k < 4; ++k) {
      if (prev[k] && !sw[k]) (*touchdown)[k] = ph;
      stance[k] += sw[k] ? 0 : 1;
    }
    prev = sw;
  }
  for (int k = 0; k < 4; ++k) (*duty)[k] = static_cast<double>(stance[k]) / steps;
}

TEST(TgPolicy, GaitsHaveTheDocumentedPhaseOffsets) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  struct Case {
    Gait gait;
    std::array<double, 4> touchdown;  // FL, FR, HL, HR
    double duty;
  };
  for (const Case& c :
       {Case{Gait::kTrot, {0, 0.5, 0.5, 0}, 0.6}, Case{Gait::kLeap, {0, 0, 0.5, 0.5}, 0.6},
        Case{Gait::kCrawl, {0, 0.5, 0.75, 0.25}, 0.75}}) {
    const TgPolicy p(DefaultTgParams(m, c.gait), m);
    std::array<double, 4> td, duty;
    Pattern(p, &td, &duty);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(td[k], c.touchdown[k], 2e-3) << ToString(c.gait) << " foot " << k;
      EXPECT_NEAR(duty[k], c.duty, 2e-3) << ToString(c.gait) << " foot " << k;
    }
  }
}

TEST(TgPolicy, TurnPhaseShiftMovesOnlyTheInnerLegs) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  for (FootSpace space : {FootSpace::kJoint, FootSpace::kCartesian}) {
    TgPolicyParams params = DefaultTgParams(m, Gait::kCrawl, space);
    params.shape = {{0.0, 0.25, 0.5, 0.75}, 0.8, {-0.25, 0.2}};
    const TgPolicy p(params, m);
    struct Case {
      double yaw;
      std::array<double, 4> touchdown;  // FL, FR, HL, HR
    };
    // −0.4 rad/s turns right: FR and HR are inside, FR 0.1 cycles earlier, HR 0.08 later.
    // +0.4 rad/s turns left: FL (wrapping to 0.9) and HL move instead.
    for (const Case& c : {Case{-0.4, {0, 0.15, 0.5, 0.83}}, Case{0.4, {0.9, 0.25, 0.58, 0.75}},
                          Case{0, {0, 0.25, 0.5, 0.75}}}) {
      std::array<double, 4> td, duty;
      Pattern(p, &td, &duty, {0.5, c.yaw});
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(td[k], c.touchdown[k], 2e-3)
            << ToString(space) << " yaw " << c.yaw << " foot " << k;
        EXPECT_NEAR(duty[k], 0.8, 2e-3) << ToString(space) << " yaw " << c.yaw << " foot " << k;
      }
    }
  }
}

TEST(TgPolicy, InPhasePairsAreTheFeetTheScheduleLandsTogether) {
  for (Gait gait : {Gait::kTrot, Gait::kLeap, Gait::kCrawl}) {
    const GaitShape shape = GaitShapeFor(gait);
    std::vector<std::array<int, 2>> expected;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (shape.phase_offset[a] == shape.phase_offset[b]) expected.push_back({a, b});
    auto got = InPhasePairs(gait);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << ToString(gait);
  }
  EXPECT_EQ(InPhasePairs(Gait::kTrot).size(), 2u);  // FL+HR, FR+HL
  EXPECT_TRUE(InPhasePairs(Gait::kCrawl).empty());
}

TEST(TgPolicy, SwingLiftsTheFootAndStanceSweepsItBack) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo12");
  const TgPolicy p(DefaultTgParams(m, Gait::kTrot), m);
  std::array<bool, 4> sw;
  // Phase 0.75: FL, HR in mid-swing (knee bent further from default), FR, HL mid-stance.
  const Eigen::VectorXd off = p.TgOffsets(0.75, {0.5, 0}, Eigen::Vector4d::Zero(), &sw, nullptr);
  EXPECT_TRUE(sw[0] && sw[3] && !sw[1] && !sw[2]);
  for (const char* leg : {"FL", "HR"}) {
    const int kfe = m.JointIndex(std::string(leg) + "_KFE");
    EXPECT_GT(off[kfe] * m.joints[kfe].default_rad, 0.1) << leg;  // bends the same way, further
  }
  EXPECT_EQ(off[m.JointIndex("FL_HAA")], 0.0);
}

TEST(TgPolicy, TurnStrideLengthensEveryLegEitherWayRound) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  TgPolicyParams params = DefaultTgParams(m, Gait::kLeap);
  params.tg.heading_gain = 0;
  const TgPolicy plain(params, m);
  params.tg.stride_per_turn_radps = 0.2;
  const TgPolicy boosted(params, m);
  // Phase 0: the front pair starts its stance with the HFE at −A, A = stride + the side's split.
  for (double yaw : {-0.4, 0.4}) {
    const episode::CommandSample cmd{0.6, yaw};
    const Eigen::VectorXd a = plain.TgOffsets(0, cmd, Eigen::Vector4d::Zero(), nullptr, nullptr);
    const Eigen::VectorXd b = boosted.TgOffsets(0, cmd, Eigen::Vector4d::Zero(), nullptr, nullptr);
    for (const char* leg : {"FL_HFE", "FR_HFE"}) {
      const int j = m.JointIndex(leg);
      EXPECT_NEAR(b[j] - a[j], -0.2 * 0.4, 1e-12) << leg << " yaw " << yaw;
    }
  }
  const episode::CommandSample straight{0.6, 0};
  EXPECT_EQ(boosted.TgOffsets(0, straight, Eigen::Vector4d::Zero(), nullptr, nullptr),
            plain.TgOffsets(0, straight, Eigen::Vector4d::Zero(), nullptr, nullptr));
}

// stance_hold re-solves each stance leg so its foot keeps its mid-stance height in the hip frame
// along the whole sweep, also on a turn's longer outer strides; the plain arc rises at the ends.
TEST(TgPolicy, StanceHoldKeepsStanceFeetAtMidStanceHeight) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  TgPolicyParams params = DefaultTgParams(m, Gait::kCrawl);
  params.tg.heading_gain = 0;
  const TgPolicy arc(params, m);
  params.tg.stance_hold = 1;
  const TgPolicy held(params, m);
  const Eigen::VectorXd q0 = DefaultPose(m);
  std::array<double, 4> straight_rise{};
  for (double yaw : {0.0, -0.4}) {
    const episode::CommandSample cmd{0.6, yaw};
    std::array<double, 4> low{}, high{}, arc_rise{};
    low.fill(1e9);
    high.fill(-1e9);
    int swing_checked = 0;
    for (int i = 0; i < 200; ++i) {
      const double ph = i / 200.0;
      std::array<bool, 4> sw_arc, sw_held;
      const Eigen::VectorXd a = arc.TgOffsets(ph, cmd, Eigen::Vector4d::Zero(), &sw_arc, nullptr);
      const Eigen::VectorXd h = held.TgOffsets(ph, cmd, Eigen::Vector4d::Zero(), &sw_held, nullptr);
      ASSERT_EQ(sw_arc, sw_held);
      for (int k = 0; k < 4; ++k) {
        const LegChain& leg = held.leg_chain(k);
        if (sw_held[k]) {
          // Swing legs are left as the plain TG has them.
          const std::string name = metrics::kFootOrder[k];
          for (const char* j : {"_HFE", "_KFE"}) {
            const int idx = m.JointIndex(name + j);
            EXPECT_EQ(h[idx], a[idx]) << name << j << " phase " << ph;
          }
          ++swing_checked;
          continue;
        }
        const double z = leg.FootInHip(q0 + h).z();
        low[k] = std::min(low[k], z);
        high[k] = std::max(high[k], z);
        const double z_arc = leg.FootInHip(q0 + a).z();
        arc_rise[k] = std::max(arc_rise[k], z_arc - z);
      }
    }
    EXPECT_GT(swing_checked, 0);
    for (int k = 0; k < 4; ++k) {
      EXPECT_LT(high[k] - low[k], 1e-4) << metrics::kFootOrder[k] << " yaw " << yaw;
      if (yaw == 0) {
        EXPECT_GT(arc_rise[k], 0.004) << metrics::kFootOrder[k];  // what the hold takes out
        straight_rise[k] = arc_rise[k];
      } else if (k == 0 || k == 2) {
        // Turning right, the left legs sweep further and their arc rises more.
        EXPECT_GT(arc_rise[k], straight_rise[k] + 0.002) << metrics::kFootOrder[k];
      }
    }
  }
}

TEST(TgPolicy, FileRoundTripAndBackend) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  TgPolicyParams p = DefaultTgParams(m, Gait::kLeap);
  ASSERT_EQ(p.num_inputs(), 33 + kPhaseFeatures);
  ASSERT_EQ(p.num_outputs(), 9 + kNumModulations);
  for (int r = 0; r < p.feedback.rows(); ++r)
    for (int c = 0; c < p.feedback.cols(); ++c) p.feedback(r, c) = std::sin(1.0 + r * 37 + c) / 3;
  p.obs_mean.setConstant(0.1 / 3);
  p.obs_std.setConstant(2.0 / 3);
  p.tg.waist_rad = 0.1234567890123;
  p.provenance = {{"seed", 5}};
  const auto file = std::filesystem::path(::testing::TempDir()) / "tg_round_trip.json";
  SaveTgPolicy(p, file);
  const TgPolicyParams q = LoadTgPolicy(file);
  EXPECT_EQ(q.feedback, p.feedback);
  EXPECT_EQ(q.obs_mean, p.obs_mean);
  EXPECT_EQ(q.obs_std, p.obs_std);
  EXPECT_EQ(q.tg.waist_rad, p.tg.waist_rad);
  EXPECT_EQ(TgParamsToJson(q).dump(), TgParamsToJson(p).dump());

  RegisterTgBackend();
  episode::PolicySpec spec;
  spec.backend = "tg";
  spec.file = file.string();
  const auto policy = episode::MakePolicy(spec, m);
  EXPECT_EQ(policy->name(), "tg");
  auto st = policy->NewEpisode();
  sim::RobotState s;
  s.q = s.dq = Eigen::VectorXd::Zero(9);
  std::vector<sim::JointCommand> out;
  policy->Act(*st, s, {0.5, 0.1}, &out);
  ASSERT_EQ(out.size(), 9u);
  for (const auto& c : out) EXPECT_TRUE(std::isfinite(c.q_target_rad));
  EXPECT_THROW(TgPolicy(q, sim::LoadRobotModel(kRobots, "solo8")), std::invalid_argument);
}

TEST(TgPolicy, HeadingOfIgnoresRollAndPitch) {
  const Eigen::Quaterniond yawed(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(HeadingOf(yawed), 0.7, 1e-12);
  const Eigen::Quaterniond tilted =
      yawed * Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(HeadingOf(tilted), 0.7, 1e-12);  // z-y-x Euler: pitch and roll keep x's heading
}

// A planted foot under a hip swinging at 1 rad/s: the base moves forward at the hip-to-foot
// height per second (HFE rotates the leg about the body y axis; + moves the foot back).
TEST(TgPolicy, OdometryIsTheStanceFootVelocityReversed) {
  for (const char* robot : {"solo8", "solo9", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    const TgPolicy p(DefaultTgParams(m, Gait::kTrot), m);
    const Eigen::VectorXd q = DefaultPose(m);
    const auto X = m.LinkPoses(Eigen::Isometry3d::Identity(), q);
    const double height = X[m.joints[m.JointIndex("FL_HFE")].link].translation().z() -
                          X[m.LinkIndex("FL_FOOT")].translation().z();
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(m.num_dofs());
    dq[m.JointIndex("FL_HFE")] = 1.0;
    dq[m.JointIndex("HR_HFE")] = 3.0;  // in swing: not counted
    EXPECT_NEAR(p.OdometrySpeed(q, dq, {true, false, false, false}), height, 1e-3) << robot;
    EXPECT_NEAR(p.OdometrySpeed(q, dq, {true, true, false, false}), height / 2, 1e-3) << robot;
    EXPECT_TRUE(std::isnan(p.OdometrySpeed(q, dq, {false, false, false, false})));
  }
}

// The odometry poses only the feet's chains; it must give what posing the whole robot with
// RobotModel::LinkPoses gives, bit for bit, at an arbitrary pose (shipped policies depend on it).
TEST(TgPolicy, OdometryEqualsTheWholeRobotsKinematicsExactly) {
  for (const char* robot : {"solo8", "solo9", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    const TgPolicy p(DefaultTgParams(m, Gait::kTrot), m);
    Eigen::VectorXd q(m.num_dofs()), dq(m.num_dofs());
    for (int i = 0; i < m.num_dofs(); ++i) {
      q[i] = m.joints[i].default_rad + 0.1 * std::sin(1.0 + i);
      dq[i] = 2.0 * std::cos(3.0 * i);
    }
    const auto X0 = m.LinkPoses(Eigen::Isometry3d::Identity(), q);
    const auto X1 = m.LinkPoses(Eigen::Isometry3d::Identity(), q + 1e-3 * dq);
    const char* feet[] = {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"};
    for (int k = 0; k < 4; ++k) {
      const int l = m.LinkIndex(feet[k]);
      const double expected = -(X1[l].translation().x() - X0[l].translation().x()) / 1e-3;
      std::array<bool, 4> only{};
      only[k] = true;
      EXPECT_EQ(p.OdometrySpeed(q, dq, only), expected) << robot << " " << feet[k];
    }
  }
}

// Commanded straight, the base turned 0.2 rad to the right since the start: the heading loop
// turns left, the stride split of a +0.2·heading_gain rad/s turn signal.
// The bias moves a joint's target by bias·feedback_scale_rad and a modulation by its scale,
// whatever the inputs; one of the wrong size is refused.
TEST(TgPolicy, FeedbackBiasOffsetsTargetsAndModulations) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  const int n = m.num_dofs();
  TgPolicyParams params = DefaultTgParams(m, Gait::kLeap);
  params.tg.speed_kp = params.tg.speed_ki = params.tg.heading_gain = 0;
  sim::RobotState s;
  s.q = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) s.q[i] = m.joints[i].default_rad;
  s.dq = Eigen::VectorXd::Zero(n);
  // Two steps 0.02 s apart; returns the second step's targets and the phase reached.
  const auto run = [&](const TgPolicyParams& p, double* phase) {
    const TgPolicy policy(p, m);
    auto st = policy.NewEpisode();
    std::vector<sim::JointCommand> out;
    sim::RobotState t = s;
    policy.Act(*st, t, {0.5, 0.0}, &out);
    t.t_s = 0.02;
    policy.Act(*st, t, {0.5, 0.0}, &out);
    *phase = static_cast<TgState&>(*st).phase;
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = out[i].q_target_rad;
    return q;
  };
  double phase0 = 0, phase1 = 0;
  const Eigen::VectorXd q0 = run(params, &phase0);
  EXPECT_NEAR(phase0, params.tg.frequency_hz * 0.02, 1e-12);

  TgPolicyParams biased = params;
  biased.feedback_bias = Eigen::VectorXd::Zero(n + kNumModulations);
  biased.feedback_bias[1] = 0.5;      // FL_KFE
  biased.feedback_bias[n + 0] = 0.4;  // frequency modulation
  const Eigen::VectorXd q1 = run(biased, &phase1);
  EXPECT_NEAR(phase1, (params.tg.frequency_hz + 0.4 * params.modulation.frequency_hz) * 0.02,
              1e-12);
  // Same phase, so the TG part is the same as the unbiased policy's at that phase.
  const TgPolicy plain(params, m);
  std::array<bool, 4> sw;
  const Eigen::VectorXd tg =
      plain.TgOffsets(phase1, {0.5, 0.0}, Eigen::Vector4d(0.4, 0, 0, 0), &sw, nullptr, 0.0, 0.0);
  for (int i = 0; i < n; ++i) {
    const double bias = i == 1 ? 0.5 * params.feedback_scale_rad : 0.0;
    EXPECT_NEAR(q1[i] - m.joints[i].default_rad, tg[i] + bias, 1e-12) << i;
  }
  EXPECT_GT((q1 - q0).norm(), 1e-3);

  biased.feedback_bias = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(TgPolicy(biased, m), std::invalid_argument);
}

TEST(TgPolicy, HeadingErrorTurnsBackTowardsTheTarget) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  TgPolicyParams params = DefaultTgParams(m, Gait::kTrot);
  params.tg.speed_kp = params.tg.speed_ki = 0;  // isolate the heading loop
  const TgPolicy p(params, m);
  auto st = p.NewEpisode();
  sim::RobotState s;
  s.q = Eigen::VectorXd::Zero(m.num_dofs());
  for (int i = 0; i < m.num_dofs(); ++i) s.q[i] = m.joints[i].default_rad;
  s.dq = Eigen::VectorXd::Zero(m.num_dofs());
  std::vector<sim::JointCommand> out;
  p.Act(*st, s, {0.5, 0.0}, &out);  // t = 0: the heading target is the start heading, 0
  s.t_s = 0.02;
  s.q_WR = Eigen::Quaterniond(Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ()));
  p.Act(*st, s, {0.5, 0.0}, &out);
  const double phase = static_cast<TgState&>(*st).phase;
  std::array<bool, 4> sw;
  const Eigen::VectorXd expected = p.TgOffsets(phase, {0.5, 0.0}, Eigen::Vector4d::Zero(), &sw,
                                               nullptr, 0.0, params.tg.heading_gain * 0.2);
  const Eigen::VectorXd straight =
      p.TgOffsets(phase, {0.5, 0.0}, Eigen::Vector4d::Zero(), &sw, nullptr);
  for (int i = 0; i < m.num_dofs(); ++i)
    EXPECT_NEAR(out[i].q_target_rad - m.joints[i].default_rad, expected[i], 1e-12) << i;
  EXPECT_GT((expected - straight).norm(), 1e-3);  // the loop did change the targets
}

}  // namespace
}  // namespace solobench::policy

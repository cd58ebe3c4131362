// The tg policy's cartesian foot space (harness/policy/tg_cartesian.cc).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/policy/tg_policy.h"
#include "tests/robot_pose.h"
#include "tests/source_paths.h"

namespace solobench::policy {
namespace {

using solobench::testing::kRobots;

using solobench::testing::DefaultPose;

// Foot k in its hip frame with the TG's offsets at global phase φ.
Eigen::Vector3d Foot(const TgPolicy& p, const sim::RobotModel& m, int k, double phase,
                     const episode::CommandSample& cmd, std::array<bool, 4>* swing = nullptr) {
  std::array<bool, 4> sw;
  const Eigen::VectorXd off = p.TgOffsets(phase, cmd, Eigen::Vector4d::Zero(), &sw, nullptr);
  if (swing) *swing = sw;
  return p.leg_chain(k).FootInHip(DefaultPose(m) + off);
}

// In stance a foot moves straight back at the default height and constant speed, by the
// displacement of a planted foot under a body moving at the commanded speed.
TEST(TgCartesian, StanceIsAStraightConstantSpeedLineAtTheDefaultHeight) {
  for (const char* robot : {"solo8", "solo9", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    const TgPolicyParams params = DefaultTgParams(m, Gait::kTrot, FootSpace::kCartesian);
    const TgPolicy p(params, m);
    const double duty = params.shape.duty_factor;
    const double t_stance = duty / params.tg.frequency_hz;
    const Eigen::Vector3d home = p.leg_chain(0).FootInHip(DefaultPose(m));
    const episode::CommandSample cmd{0.5, 0.0};
    std::array<bool, 4> sw;
    const Eigen::Vector3d a = Foot(p, m, 0, 0.0, cmd, &sw);
    EXPECT_FALSE(sw[0]) << robot;
    const Eigen::Vector3d b = Foot(p, m, 0, 0.5 * duty, cmd);
    const Eigen::Vector3d c = Foot(p, m, 0, 0.999 * duty, cmd);
    EXPECT_NEAR(a.x() - home.x(), 0.5 * 0.5 * t_stance, 1e-6) << robot;  // starts d/2 forward
    EXPECT_NEAR(b.x(), home.x(), 1e-6) << robot;                         // under the hip mid-way
    EXPECT_NEAR(c.x() - home.x(), -0.5 * 0.5 * t_stance * 0.998, 1e-6) << robot;
    for (const Eigen::Vector3d& f : {a, b, c}) EXPECT_NEAR(f.z(), home.z(), 1e-6) << robot;
    EXPECT_NEAR(b.y(), home.y(), 1e-6) << robot;
  }
}

// Swing lifts the foot by lift_m at its middle and brings it forward again.
TEST(TgCartesian, SwingLiftsByLiftM) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  const TgPolicyParams params = DefaultTgParams(m, Gait::kTrot, FootSpace::kCartesian);
  const TgPolicy p(params, m);
  const double duty = params.shape.duty_factor;
  const Eigen::Vector3d home = p.leg_chain(3).FootInHip(DefaultPose(m));
  std::array<bool, 4> sw;
  const Eigen::Vector3d mid = Foot(p, m, 3, duty + 0.5 * (1 - duty), {0.5, 0.0}, &sw);  // HR
  EXPECT_TRUE(sw[3]);
  EXPECT_NEAR(mid.z() - home.z(), params.tg.lift_m, 1e-6);
  EXPECT_NEAR(mid.x(), home.x(), 1e-6);
}

// The gaits keep their phase offsets and duty factors in cartesian space.
TEST(TgCartesian, GaitsKeepTheirSchedule) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo12");
  for (Gait gait : {Gait::kTrot, Gait::kLeap, Gait::kCrawl}) {
    const TgPolicy p(DefaultTgParams(m, gait, FootSpace::kCartesian), m);
    const GaitShape shape = GaitShapeFor(gait);
    for (int k = 0; k < 4; ++k) {
      std::array<bool, 4> before, after;
      Foot(p, m, k, shape.phase_offset[k] - 1e-4, {0.5, 0}, &before);
      Foot(p, m, k, shape.phase_offset[k] + 1e-4, {0.5, 0}, &after);
      EXPECT_TRUE(before[k] && !after[k]) << ToString(gait) << " foot " << k << " touches down";
    }
  }
}

// Turning left (w > 0): the left feet's stance displacement shrinks and the right's grows by
// w·r_y·T_stance; solo12's front feet also sweep right (−y) and its hind feet left in stance.
TEST(TgCartesian, TurningFollowsThePlantedFootKinematics) {
  for (const char* robot : {"solo8", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    const TgPolicy p(DefaultTgParams(m, Gait::kTrot, FootSpace::kCartesian), m);
    const episode::CommandSample left{0.5, 0.4}, straight{0.5, 0.0};
    // Stance start for FL and HR is φ = 0; for FR and HL φ = 0.5.
    const double fl = Foot(p, m, 0, 0.0, left).x() - Foot(p, m, 0, 0.0, straight).x();
    const double fr = Foot(p, m, 1, 0.5, left).x() - Foot(p, m, 1, 0.5, straight).x();
    EXPECT_LT(fl, -1e-3) << robot;
    EXPECT_GT(fr, 1e-3) << robot;
    EXPECT_NEAR(fl, -fr, 1e-3) << robot;  // symmetric robot
    if (m.JointIndex("FL_HAA") >= 0) {
      EXPECT_GT(Foot(p, m, 0, 0.0, left).y() - Foot(p, m, 0, 0.0, straight).y(), 1e-3);
      EXPECT_LT(Foot(p, m, 3, 0.0, left).y() - Foot(p, m, 3, 0.0, straight).y(), -1e-3);
    }
  }
}

// Without HAA the joint-space stride split is added on HFE (stance start: −a, a = ±split·w);
// with HAA it is not.
TEST(TgCartesian, LegsWithoutHaaAlsoGetTheJointSpaceSplit) {
  for (const char* robot : {"solo9", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    TgPolicyParams with = DefaultTgParams(m, Gait::kTrot, FootSpace::kCartesian);
    TgPolicyParams without = with;
    with.tg.turn_per_radps = 0.3;
    without.tg.turn_per_radps = 0;
    const TgPolicy a(with, m), b(without, m);
    std::array<bool, 4> sw;
    const episode::CommandSample cmd{0.5, 0.4};
    const Eigen::VectorXd d = a.TgOffsets(0.0, cmd, Eigen::Vector4d::Zero(), &sw, nullptr) -
                              b.TgOffsets(0.0, cmd, Eigen::Vector4d::Zero(), &sw, nullptr);
    const bool has_haa = m.JointIndex("FL_HAA") >= 0;
    EXPECT_NEAR(d[m.JointIndex("FL_HFE")], has_haa ? 0.0 : 0.3 * 0.4, 1e-12) << robot;  // left
    EXPECT_NEAR(d[m.JointIndex("HR_HFE")], has_haa ? 0.0 : -0.3 * 0.4, 1e-12) << robot;
  }
}

// The first step of an episode holds the default pose; the paths grow over kStartRampS, and
// the joints get the paths' velocity as their target.
TEST(TgCartesian, EpisodesStartFromTheDefaultPose) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo12");
  const TgPolicy p(DefaultTgParams(m, Gait::kTrot, FootSpace::kCartesian), m);
  auto st = p.NewEpisode();
  sim::RobotState s;
  s.q = DefaultPose(m);
  s.dq = Eigen::VectorXd::Zero(m.num_dofs());
  std::vector<sim::JointCommand> out;
  p.Act(*st, s, {0.6, -0.4}, &out);
  for (int i = 0; i < m.num_dofs(); ++i) EXPECT_NEAR(out[i].q_target_rad, s.q[i], 1e-9) << i;
  double moving = 0;
  for (double t = 0.02; t < kStartRampS + 0.3; t += 0.02) {
    s.t_s = t;
    p.Act(*st, s, {0.6, -0.4}, &out);
    for (const auto& c : out) moving = std::max(moving, std::abs(c.dq_target_rad_s));
  }
  EXPECT_GT(moving, 0.5);  // rad/s: a 2.5 Hz stride
  double away = 0;
  for (int i = 0; i < m.num_dofs(); ++i)
    away = std::max(away, std::abs(out[i].q_target_rad - s.q[i]));
  EXPECT_GT(away, 0.05);  // rad: after the ramp the legs follow the full paths
}

// Levelling lifts each stance foot by level_gain times its leg's tilt-induced rise; swing feet
// keep their path. Act derives the rise from the base quaternion: rolled left side up, the left
// legs rise.
TEST(TgCartesian, LevellingLiftsStanceFeetByTheirLegsRise) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo12");
  TgPolicyParams params = DefaultTgParams(m, Gait::kTrot, FootSpace::kCartesian);
  params.tg.level_gain = 0.4;
  const TgPolicy p(params, m);
  HipTilt tilt;
  tilt.rise_m = {0.01, -0.01, 0.02, -0.02};
  std::array<bool, 4> sw;
  const Eigen::VectorXd flat =
      p.TgOffsets(0.25, {0.5, 0}, Eigen::Vector4d::Zero(), &sw, nullptr, 0, NAN, 1, nullptr);
  const Eigen::VectorXd tilted =
      p.TgOffsets(0.25, {0.5, 0}, Eigen::Vector4d::Zero(), &sw, nullptr, 0, NAN, 1, &tilt);
  ASSERT_TRUE(!sw[0] && sw[1] && sw[2] && !sw[3]);  // φ = 0.25: FL, HR in stance
  for (int k = 0; k < 4; ++k) {
    const double dz = p.leg_chain(k).FootInHip(DefaultPose(m) + tilted).z() -
                      p.leg_chain(k).FootInHip(DefaultPose(m) + flat).z();
    EXPECT_NEAR(dz, sw[k] ? 0.0 : 0.4 * tilt.rise_m[k], 1e-6) << k;
  }

  auto st = p.NewEpisode();
  sim::RobotState s;
  s.q = DefaultPose(m);
  s.dq = Eigen::VectorXd::Zero(m.num_dofs());
  s.q_WR = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));  // left up
  std::vector<sim::JointCommand> rolled, upright;
  p.Act(*st, s, {0.0, 0.0}, &rolled);  // amplitude 0: only the levelling moves the feet
  auto st2 = p.NewEpisode();
  s.q_WR = Eigen::Quaterniond::Identity();
  p.Act(*st2, s, {0.0, 0.0}, &upright);
  Eigen::VectorXd qr = DefaultPose(m), qu = DefaultPose(m);
  for (int i = 0; i < m.num_dofs(); ++i) {
    qr[i] = rolled[i].q_target_rad;
    qu[i] = upright[i].q_target_rad;
  }
  const double fl = p.leg_chain(0).FootInHip(qr).z() - p.leg_chain(0).FootInHip(qu).z();
  const double hr = p.leg_chain(3).FootInHip(qr).z() - p.leg_chain(3).FootInHip(qu).z();
  EXPECT_GT(fl, 1e-3);   // left stance foot drawn up
  EXPECT_LT(hr, -1e-3);  // right stance foot pushed down
}

}  // namespace
}  // namespace solobench::policy

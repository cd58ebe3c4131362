#include "metrics/posture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

Eigen::Quaterniond YawPitchRoll(double yaw, double pitch, double roll) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

TEST(Posture, RollPitchComeBackWhateverTheHeading) {
  for (double yaw : {0.0, 1.0, -2.5, 3.1}) {
    const RollPitch rp = BaseRollPitch(YawPitchRoll(yaw, -0.2, 0.35));
    EXPECT_NEAR(rp.roll_rad, 0.35, 1e-12) << yaw;
    EXPECT_NEAR(rp.pitch_rad, -0.2, 1e-12) << yaw;
  }
}

TEST(Posture, SinusoidalRollHasRmsAmplitudeOverRootTwo) {
  const double amplitude = 0.1;
  const Trajectory traj = MakeTrajectory(15.0, [&](TrajectorySample& s) {
    // 1 Hz roll while the base turns: heading must not leak into roll or pitch
    const double roll = amplitude * std::sin(2 * std::numbers::pi * s.t_s);
    s.q_WR = YawPitchRoll(0.4 * s.t_s, 0.0, roll);
  });
  const PostureMetrics m = ComputePosture(traj, 5.0);
  // 10 whole periods, 501 samples of which the end ones are zero: 250/501 of A² instead of 1/2
  EXPECT_NEAR(m.roll_rms_rad, amplitude / std::sqrt(2.0), 1e-3 * amplitude);
  EXPECT_NEAR(m.pitch_rms_rad, 0.0, 1e-12);
}

TEST(Posture, ConstantPitchIsItsOwnRms) {
  const Trajectory traj =
      MakeTrajectory(15.0, [](TrajectorySample& s) { s.q_WR = YawPitchRoll(0, -0.05, 0); });
  const PostureMetrics m = ComputePosture(traj, 5.0);
  EXPECT_NEAR(m.pitch_rms_rad, 0.05, 1e-12);  // about level, not about the mean
  EXPECT_NEAR(m.roll_rms_rad, 0.0, 1e-12);
}

TEST(Posture, NaNWhenTheEpisodeEndsBeforeTheWindow) {
  const PostureMetrics m = ComputePosture(MakeTrajectory(2.0), 5.0);
  EXPECT_TRUE(std::isnan(m.roll_rms_rad));
  EXPECT_TRUE(std::isnan(m.pitch_rms_rad));
}

}  // namespace
}  // namespace solobench::metrics

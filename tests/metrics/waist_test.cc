#include "metrics/waist.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

// solo9: the waist first in joint order, then eight leg joints
Trajectory Solo9WithWaistSine(double amplitude_rad, double frequency_hz) {
  Trajectory traj = MakeTrajectory(15.0, [&](TrajectorySample& s) {
    s.q = s.dq = s.tau = Eigen::VectorXd::Zero(9);
    s.q(0) = amplitude_rad * std::sin(2 * std::numbers::pi * frequency_hz * s.t_s);
    s.q(3) = 1.0;  // a knee: must not count
  });
  traj.waist_joint = 0;
  return traj;
}

TEST(Waist, SineHasRmsOverRootTwoAndRangeTwiceTheAmplitude) {
  // 0.5 Hz: 5 whole periods in the window, peaks on control steps
  const WaistMetrics m = ComputeWaist(Solo9WithWaistSine(0.2, 0.5), 5.0);
  EXPECT_NEAR(m.angle_rms_rad, 0.2 / std::sqrt(2.0), 1e-3 * 0.2);
  EXPECT_NEAR(m.angle_range_rad, 0.4, 1e-9);
}

TEST(Waist, NaNWithoutAWaistOrAWindow) {
  const WaistMetrics solo8 = ComputeWaist(MakeTrajectory(15.0), 5.0);  // waist_joint −1
  EXPECT_TRUE(std::isnan(solo8.angle_rms_rad));
  EXPECT_TRUE(std::isnan(solo8.angle_range_rad));
  Trajectory short_run = Solo9WithWaistSine(0.2, 0.5);
  short_run.samples.resize(100);  // ended at 1.98 s
  EXPECT_TRUE(std::isnan(ComputeWaist(short_run, 5.0).angle_rms_rad));
}

TEST(Waist, WaistIndexBeyondTheJointsThrows) {
  Trajectory traj = MakeTrajectory(6.0);
  traj.waist_joint = 8;  // only 8 joints, 0..7
  EXPECT_THROW(ComputeWaist(traj, 5.0), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::metrics

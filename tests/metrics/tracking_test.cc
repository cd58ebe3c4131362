#include "metrics/tracking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "metrics/window.h"
#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::kDt_s;
using synthetic::MakeTrajectory;
constexpr double kPi = std::numbers::pi;

TEST(Tracking, ConstantYawRateShortfall) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.cmd_yaw_rate_rad_s = -0.4;
    synthetic::Heading(s, -0.3 * s.t_s, -0.3);  // turns 0.1 rad/s too slowly
  });
  const TrackingSummary yaw = ComputeTracking(traj, 5.0).yaw_rate_rad_s;
  EXPECT_NEAR(yaw.mae, 0.1, 1e-12);
  EXPECT_NEAR(yaw.rmse, 0.1, 1e-12);
  EXPECT_NEAR(yaw.filtered_mae, 0.1, 1e-12);
  EXPECT_NEAR(yaw.commanded_mean, -0.4, 1e-12);
  EXPECT_NEAR(yaw.actual_mean, -0.3, 1e-12);
}

// The bias the sample mean has and Δψ/T has not: a sway at the control rate itself (what the
// response inside each 20 ms control step looks like) is invisible in the heading samples but
// shifts every ω_z sample by the same amount.
TEST(Tracking, YawRateIsTheHeadingChangeNotTheSampleMean) {
  constexpr double kRate = -0.4, kBias = 0.012;
  const double amplitude = kBias * kDt_s / (2 * kPi);
  const Trajectory traj = MakeTrajectory(15.0, [&](TrajectorySample& s) {
    s.cmd_yaw_rate_rad_s = kRate;
    const double phase = 2 * kPi * s.t_s / kDt_s;
    synthetic::Heading(s, kRate * s.t_s + amplitude * std::sin(phase),
                       kRate + amplitude * 2 * kPi / kDt_s * std::cos(phase));
  });
  const auto window = SteadyWindow(traj, 5.0);
  EXPECT_NEAR(Summarize(YawRateSeries(window)).actual_mean, kRate + kBias, 1e-9);
  const TrackingSummary yaw = ComputeTracking(traj, 5.0).yaw_rate_rad_s;
  EXPECT_NEAR(yaw.actual_mean, kRate, 1e-9);
  EXPECT_NEAR(yaw.mae, kBias, 1e-9);  // the samples still see it
  EXPECT_NEAR(yaw.filtered_mae, 0.0, 1e-9);
}

// A 0.4 s stride that swings the heading by ±B: ω_z samples scatter around the command, while
// averages over whole strides follow it exactly.
TEST(Tracking, FilteredErrorAveragesOutTheStride) {
  constexpr double kPeriod = 0.4, kB = 0.05;
  const Trajectory traj = MakeTrajectory(15.0, [&](TrajectorySample& s) {
    s.cmd_yaw_rate_rad_s = -0.4;
    const double w = 2 * kPi / kPeriod;
    synthetic::Heading(s, -0.4 * s.t_s + kB * std::sin(w * s.t_s),
                       -0.4 + kB * w * std::cos(w * s.t_s));
  });
  const TrackingSummary yaw = ComputeTracking(traj, 5.0, kPeriod).yaw_rate_rad_s;
  // MAE over 20 evenly spaced phases of B w |cos|, the window's 501st sample repeating the first
  double sum = 0;
  for (int k = 0; k < 20; ++k) sum += std::abs(std::cos(2 * kPi * k / 20));
  const double expected_mae = kB * 2 * kPi / kPeriod * (25 * sum + 1) / 501;
  EXPECT_NEAR(yaw.mae, expected_mae, 1e-9);
  EXPECT_GT(yaw.mae, 0.4);
  EXPECT_NEAR(yaw.filtered_mae, 0.0, 1e-9);
  EXPECT_NEAR(yaw.actual_mean, -0.4, 1e-9);  // ten whole seconds: 25 whole strides
  // a filter of half a stride leaves the sway in: |mean of B w cos over half a cycle| ≠ 0
  EXPECT_GT(ComputeTracking(traj, 5.0, kPeriod / 2).yaw_rate_rad_s.filtered_mae, 0.1);
}

TEST(Tracking, UnwrapFollowsTurnsPastPi) {
  const std::vector<double> wrapped = {3.0, -3.1, -2.9, 3.1, 2.0};
  const std::vector<double> u = UnwrapAngles(wrapped);
  ASSERT_EQ(u.size(), wrapped.size());
  EXPECT_DOUBLE_EQ(u[0], 3.0);
  EXPECT_NEAR(u[1], -3.1 + 2 * kPi, 1e-12);
  EXPECT_NEAR(u[2], -2.9 + 2 * kPi, 1e-12);
  EXPECT_NEAR(u[3], 3.1, 1e-12);
  EXPECT_NEAR(u[4], 2.0, 1e-12);
  // three turns at 0.5 rad/s: the heading ends 6π + from where it began
  const Trajectory traj =
      MakeTrajectory(6 * kPi / 0.5, [](TrajectorySample& s) { synthetic::OnCircle(s, 0.3, 0.5); });
  const auto h = UnwrappedHeading(traj.samples);
  EXPECT_NEAR(h.back() - h.front(), 0.5 * traj.samples.back().t_s, 1e-9);
}

TEST(Tracking, OnlyTheSteadyWindowCounts) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.cmd_vx_m_s = 0.6;
    const bool moving = s.t_s >= 5.0 - 1e-9;  // standing before the window
    s.v_WB_W.x() = moving ? 0.5 : 0.0;
    s.p_WR.x() = moving ? 0.5 * (s.t_s - 5.0) : 0.0;
  });
  const TrackingSummary fwd = ComputeTracking(traj, 5.0).forward_speed_m_s;
  EXPECT_NEAR(fwd.mae, 0.1, 1e-12);
  EXPECT_NEAR(fwd.actual_mean, 0.5, 1e-12);
  EXPECT_NEAR(fwd.filtered_mae, 0.1, 1e-12);
  // over the whole episode: 5 m in 15 s
  EXPECT_NEAR(ComputeTracking(traj, 0.0).forward_speed_m_s.actual_mean, 5.0 / 15.0, 1e-12);
}

// Forward speed is progress along the heading: sideways sway and back-and-forth jolts do not
// add to it, whatever the velocity samples say.
TEST(Tracking, ForwardSpeedIsProgressAlongTheHeading) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.cmd_vx_m_s = 0.5;
    const double yaw = 0.7;  // walking along a diagonal
    synthetic::Heading(s, yaw, 0.0);
    const double along = 0.5 * s.t_s + 0.03 * std::sin(9.0 * s.t_s);  // jolts
    const double across = 0.05 * std::sin(5.0 * s.t_s);               // sway
    s.p_WR.head<2>() = along * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)) +
                       across * Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
  });
  const auto window = SteadyWindow(traj, 5.0);
  const std::vector<double> progress = ProgressAlongHeading(window);
  const double expected = 5.0 + 0.03 * (std::sin(9.0 * 15.0) - std::sin(9.0 * 5.0));
  EXPECT_NEAR(progress.back(), expected, 1e-9);
  EXPECT_NEAR(ComputeTracking(traj, 5.0).forward_speed_m_s.actual_mean, expected / 10.0, 1e-9);
}

TEST(Tracking, ForwardSpeedFollowsTheHeadingNotTheWorldX) {
  TrajectorySample s;
  const double yaw = kPi / 2;
  s.q_WR = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());  // rolled, heading +y
  EXPECT_NEAR(HeadingYaw(s.q_WR), yaw, 1e-12);
  s.v_WB_W = Eigen::Vector3d(0, 0.5, 0.1);
  EXPECT_NEAR(ForwardSpeed(s), 0.5, 1e-12);
  s.v_WB_W = Eigen::Vector3d(0.5, 0, 0);  // sideways
  EXPECT_NEAR(ForwardSpeed(s), 0.0, 1e-12);
  s.q_WR = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY());  // pitched: heading still 0
  EXPECT_NEAR(HeadingYaw(s.q_WR), 0.0, 1e-12);
}

TEST(Tracking, CircleAtPointSixMetresPerSecond) {
  const Trajectory traj =
      MakeTrajectory(15.0, [](TrajectorySample& s) { synthetic::OnCircle(s, 0.6, -0.4); });
  const TrackingMetrics m = ComputeTracking(traj, 5.0);
  EXPECT_NEAR(m.yaw_rate_rad_s.actual_mean, -0.4, 1e-12);
  EXPECT_NEAR(m.yaw_rate_rad_s.mae, 0.0, 1e-12);
  EXPECT_NEAR(m.yaw_rate_rad_s.filtered_mae, 0.0, 1e-12);
  // along the chord of each 20 ms step: 0.6 · sinc(0.4 · 0.02 / 2) of the arc
  const double chord = std::sin(0.4 * kDt_s / 2) / (0.4 * kDt_s / 2);
  EXPECT_NEAR(m.forward_speed_m_s.actual_mean, 0.6 * chord, 1e-9);
  EXPECT_NEAR(m.forward_speed_m_s.rmse, 0.0, 1e-12);
  EXPECT_NEAR(m.filter_s, 0.5, 1e-12);
}

TEST(Tracking, SeriesHasOnePointPerSample) {
  const Trajectory traj = MakeTrajectory(2.0, [](TrajectorySample& s) {
    s.cmd_yaw_rate_rad_s = 0.5;
    s.w_WB_W.z() = s.t_s;
  });
  const auto series = YawRateSeries(traj);
  ASSERT_EQ(series.size(), traj.samples.size());
  EXPECT_NEAR(series[50].t_s, 1.0, 1e-12);
  EXPECT_EQ(series[50].commanded, 0.5);
  EXPECT_NEAR(series[50].actual, 1.0, 1e-12);
  EXPECT_EQ(ForwardSpeedSeries(traj).size(), traj.samples.size());
}

TEST(Tracking, FilterLongerThanTheWindowIsNaN) {
  const Trajectory traj = MakeTrajectory(15.0);
  EXPECT_TRUE(std::isnan(ComputeTracking(traj, 14.0, 2.0).yaw_rate_rad_s.filtered_mae));
  EXPECT_EQ(ComputeTracking(traj, 14.0, 1.0).yaw_rate_rad_s.filtered_mae, 0.0);
  EXPECT_EQ(FilterSteps(0.41, 0.02), 21);
  EXPECT_EQ(FilterSteps(0.001, 0.02), 1);
  EXPECT_EQ(FilterSteps(std::nan(""), 0.02), 1);
  const std::vector<TrackingPoint> two = {{0, 0, 0}, {0.02, 0, 0}};
  EXPECT_THROW(Summarize(two, {0.0}, 1), std::invalid_argument);
  EXPECT_THROW(Summarize(two, {0.0, 0.0}, 0), std::invalid_argument);
}

TEST(Tracking, NaNWhenTheEpisodeEndsBeforeTheWindow) {
  for (double duration : {3.0, 5.0}) {  // no sample in the window; one sample
    const TrackingMetrics m = ComputeTracking(MakeTrajectory(duration), 5.0);
    EXPECT_TRUE(std::isnan(m.yaw_rate_rad_s.mae)) << duration;
    EXPECT_TRUE(std::isnan(m.yaw_rate_rad_s.actual_mean)) << duration;
    EXPECT_TRUE(std::isnan(m.yaw_rate_rad_s.filtered_mae)) << duration;
    EXPECT_TRUE(std::isnan(m.forward_speed_m_s.rmse)) << duration;
  }
}

}  // namespace
}  // namespace solobench::metrics

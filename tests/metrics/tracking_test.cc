#include "metrics/tracking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics/window.h"
#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

TEST(Tracking, ConstantYawRateShortfall) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.cmd_yaw_rate_rad_s = -0.4;
    s.w_WB_W.z() = -0.3;
  });
  const TrackingSummary yaw = ComputeTracking(traj, 5.0).yaw_rate_rad_s;
  EXPECT_NEAR(yaw.mae, 0.1, 1e-12);
  EXPECT_NEAR(yaw.rmse, 0.1, 1e-12);
  EXPECT_NEAR(yaw.commanded_mean, -0.4, 1e-12);
  EXPECT_NEAR(yaw.actual_mean, -0.3, 1e-12);
}

TEST(Tracking, MaeAndRmseDifferForUnevenErrors) {
  // errors alternate 0 and 0.2: MAE 0.1, RMSE sqrt(0.02)
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    const bool odd = std::lround(s.t_s / synthetic::kDt_s) % 2 == 1;
    s.w_WB_W.z() = odd ? 0.2 : 0.0;
  });
  const auto series = YawRateSeries(SteadyWindow(traj, 5.0));
  std::vector<TrackingPoint> even_count(series.begin(), series.end() - 1);  // 250 of each
  const TrackingSummary yaw = Summarize(even_count);
  EXPECT_NEAR(yaw.mae, 0.1, 1e-12);
  EXPECT_NEAR(yaw.rmse, std::sqrt(0.02), 1e-12);
}

TEST(Tracking, OnlyTheSteadyWindowCounts) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.cmd_vx_m_s = 0.6;
    s.v_WB_W.x() = s.t_s < 5.0 - 1e-9 ? 0.0 : 0.5;  // accelerating before the window
  });
  const TrackingSummary fwd = ComputeTracking(traj, 5.0).forward_speed_m_s;
  EXPECT_NEAR(fwd.mae, 0.1, 1e-12);
  EXPECT_NEAR(fwd.actual_mean, 0.5, 1e-12);
  EXPECT_NEAR(ComputeTracking(traj, 0.0).forward_speed_m_s.actual_mean, 0.5 * 501 / 751, 1e-12);
}

TEST(Tracking, ForwardSpeedFollowsTheHeadingNotTheWorldX) {
  TrajectorySample s;
  const double yaw = std::numbers::pi / 2;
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
  EXPECT_NEAR(m.forward_speed_m_s.actual_mean, 0.6, 1e-12);
  EXPECT_NEAR(m.forward_speed_m_s.rmse, 0.0, 1e-12);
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

TEST(Tracking, NaNWhenTheEpisodeEndsBeforeTheWindow) {
  for (double duration : {3.0, 5.0}) {  // no sample in the window; one sample
    const TrackingMetrics m = ComputeTracking(MakeTrajectory(duration), 5.0);
    EXPECT_TRUE(std::isnan(m.yaw_rate_rad_s.mae)) << duration;
    EXPECT_TRUE(std::isnan(m.yaw_rate_rad_s.actual_mean)) << duration;
    EXPECT_TRUE(std::isnan(m.forward_speed_m_s.rmse)) << duration;
  }
}

}  // namespace
}  // namespace solobench::metrics

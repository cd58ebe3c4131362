// Command tracking: how closely the base follows the commanded yaw rate and forward speed.
//
// The paper's Fig. 5(d–f) plots commanded vs actual yaw rate during a turn (trot, 0.6 m/s
// forward, −0.4 rad/s yaw); the series below are that plot's data, the summaries its numbers.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <vector>

#include "metrics/trajectory.h"

namespace solobench::metrics {

// One point of a commanded-vs-actual plot.
struct TrackingPoint {
  double t_s = 0;        // simulated time
  double commanded = 0;  // the command at t_s
  double actual = 0;     // what the base did at t_s
};

// Heading of the base: the angle of its x axis projected on the world xy plane, rad in
// (−π, π]. Unlike an Euler yaw it stays meaningful when the base is rolled or pitched.
double HeadingYaw(const Eigen::Quaterniond& q_WR);

// Actual yaw rate: the world-z component of the base angular velocity, rad/s.
double YawRate(const TrajectorySample& sample);

// Forward speed: base linear velocity projected on the heading direction in the xy plane, m/s.
double ForwardSpeed(const TrajectorySample& sample);

// Commanded vs actual yaw rate (rad/s) and forward speed (m/s), one point per sample.
std::vector<TrackingPoint> YawRateSeries(std::span<const TrajectorySample> samples);
std::vector<TrackingPoint> YawRateSeries(const Trajectory& trajectory);
std::vector<TrackingPoint> ForwardSpeedSeries(std::span<const TrajectorySample> samples);
std::vector<TrackingPoint> ForwardSpeedSeries(const Trajectory& trajectory);

// A series reduced to numbers, in the series' unit. All NaN for fewer than kMinWindowSamples
// points.
struct TrackingSummary {
  double commanded_mean = std::numeric_limits<double>::quiet_NaN();
  double actual_mean = std::numeric_limits<double>::quiet_NaN();
  double mae = std::numeric_limits<double>::quiet_NaN();   // mean |actual − commanded|
  double rmse = std::numeric_limits<double>::quiet_NaN();  // sqrt(mean (actual − commanded)²)
};
TrackingSummary Summarize(const std::vector<TrackingPoint>& series);

// Both summaries over the steady window [steady_start_s, end].
struct TrackingMetrics {
  TrackingSummary yaw_rate_rad_s;
  TrackingSummary forward_speed_m_s;
};
TrackingMetrics ComputeTracking(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

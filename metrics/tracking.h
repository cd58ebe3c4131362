// Command tracking: how closely the base follows the commanded yaw rate and forward speed.
//
// The paper's Fig. 5(d–f) plots commanded vs actual yaw rate during a turn (trot, 0.6 m/s
// forward, −0.4 rad/s yaw); the series below are that plot's data, the summaries its numbers.
//
// Two kinds of number, because the base oscillates within every stride (yaw by 0.3–0.5 rad/s):
// - means come from what the base did over the window, not from samples: the yaw rate is the
//   unwrapped heading change over the window's duration (Δψ/T), the forward speed the distance
//   made good along the heading over the duration. Samples taken once per control step lock to
//   the stride and would bias a sample mean by a few per cent;
// - MAE and RMSE are over the control-step samples of ω_z and of the velocity along the
//   heading, so they include the in-stride oscillation; the filtered MAE compares moving
//   averages over one stride instead, and measures how well the command is followed from
//   stride to stride.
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

// Headings made continuous: each step between samples taken as the one in (−π, π], so a robot
// turning three times ends near ±6π. The first equals HeadingYaw of the first sample, rad.
std::vector<double> UnwrapAngles(const std::vector<double>& angles_rad);
std::vector<double> UnwrappedHeading(std::span<const TrajectorySample> samples);

// Distance made good along the heading, m: 0 at the first sample, then each step's xy
// displacement of the root projected on the heading halfway through the step. Sideways sway
// and push jitter cancel; walking backwards counts negative.
std::vector<double> ProgressAlongHeading(std::span<const TrajectorySample> samples);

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
  // mean command over the window's control steps (a sample's command acts until the next)
  double commanded_mean = std::numeric_limits<double>::quiet_NaN();
  // (integral at the end − at the start) / duration: Δψ/T or distance made good / T
  double actual_mean = std::numeric_limits<double>::quiet_NaN();
  double mae = std::numeric_limits<double>::quiet_NaN();   // mean over samples |actual − cmd|
  double rmse = std::numeric_limits<double>::quiet_NaN();  // sqrt(mean over samples (a − c)²)
  // Mean over every run of filter_steps consecutive control steps of |actual's mean over the
  // run − command's mean over it|; NaN when the window is shorter than one run.
  double filtered_mae = std::numeric_limits<double>::quiet_NaN();
};

// Sample statistics alone: actual_mean is the samples' mean, filtered_mae NaN.
TrackingSummary Summarize(const std::vector<TrackingPoint>& series);

// The full summary: `integral` holds, per point, the integral of the actual quantity (the
// unwrapped heading, the progress along it); filter_steps >= 1.
TrackingSummary Summarize(const std::vector<TrackingPoint>& series,
                          const std::vector<double>& integral, int filter_steps);

// Below any measured stride, the tracking filter's length, s: used when the window shows no
// gait period (a standing robot, feet that never lift).
inline constexpr double kDefaultTrackingFilter_s = 0.5;

// Control steps in a filter of filter_s (rounded, at least 1).
int FilterSteps(double filter_s, double control_dt_s);

// Both summaries over the steady window [steady_start_s, end], filtered over filter_s (one
// stride: ComputeMetrics passes gait_period_s).
struct TrackingMetrics {
  TrackingSummary yaw_rate_rad_s;
  TrackingSummary forward_speed_m_s;
  double filter_s = std::numeric_limits<double>::quiet_NaN();  // the filter used, whole steps
};
TrackingMetrics ComputeTracking(const Trajectory& trajectory, double steady_start_s,
                                double filter_s = kDefaultTrackingFilter_s);

}  // namespace solobench::metrics

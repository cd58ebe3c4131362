#include "metrics/tracking.h"

#include <cmath>

#include "metrics/statistics.h"
#include "metrics/window.h"

namespace solobench::metrics {

double HeadingYaw(const Eigen::Quaterniond& q_WR) {
  const Eigen::Vector3d x_W = q_WR * Eigen::Vector3d::UnitX();
  return std::atan2(x_W.y(), x_W.x());
}

double YawRate(const TrajectorySample& sample) { return sample.w_WB_W.z(); }

double ForwardSpeed(const TrajectorySample& sample) {
  const double yaw = HeadingYaw(sample.q_WR);
  return sample.v_WB_W.x() * std::cos(yaw) + sample.v_WB_W.y() * std::sin(yaw);
}

std::vector<TrackingPoint> YawRateSeries(std::span<const TrajectorySample> samples) {
  std::vector<TrackingPoint> series;
  series.reserve(samples.size());
  for (const TrajectorySample& s : samples) {
    series.push_back({s.t_s, s.cmd_yaw_rate_rad_s, YawRate(s)});
  }
  return series;
}

std::vector<TrackingPoint> YawRateSeries(const Trajectory& trajectory) {
  return YawRateSeries(trajectory.samples);
}

std::vector<TrackingPoint> ForwardSpeedSeries(std::span<const TrajectorySample> samples) {
  std::vector<TrackingPoint> series;
  series.reserve(samples.size());
  for (const TrajectorySample& s : samples) {
    series.push_back({s.t_s, s.cmd_vx_m_s, ForwardSpeed(s)});
  }
  return series;
}

std::vector<TrackingPoint> ForwardSpeedSeries(const Trajectory& trajectory) {
  return ForwardSpeedSeries(trajectory.samples);
}

TrackingSummary Summarize(const std::vector<TrackingPoint>& series) {
  TrackingSummary summary;
  if (series.size() < kMinWindowSamples) return summary;
  std::vector<double> commanded, actual, abs_error, sq_error;
  for (const TrackingPoint& p : series) {
    const double e = p.actual - p.commanded;
    commanded.push_back(p.commanded);
    actual.push_back(p.actual);
    abs_error.push_back(std::abs(e));
    sq_error.push_back(e * e);
  }
  summary.commanded_mean = Mean(commanded);
  summary.actual_mean = Mean(actual);
  summary.mae = Mean(abs_error);
  summary.rmse = std::sqrt(Mean(sq_error));
  return summary;
}

TrackingMetrics ComputeTracking(const Trajectory& trajectory, double steady_start_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  return {Summarize(YawRateSeries(window)), Summarize(ForwardSpeedSeries(window))};
}

}  // namespace solobench::metrics

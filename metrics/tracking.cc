#include "metrics/tracking.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "metrics/statistics.h"
#include "metrics/window.h"

namespace solobench::metrics {

double HeadingYaw(const Eigen::Quaterniond& q_WR) {
  const Eigen::Vector3d x_W = q_WR * Eigen::Vector3d::UnitX();
  return std::atan2(x_W.y(), x_W.x());
}

std::vector<double> UnwrapAngles(const std::vector<double>& angles_rad) {
  std::vector<double> out;
  out.reserve(angles_rad.size());
  for (double a : angles_rad) {
    if (out.empty()) {
      out.push_back(a);
      continue;
    }
    // the step taken the short way round: remainder() maps it into [−π, π]
    out.push_back(out.back() + std::remainder(a - out.back(), 2 * std::numbers::pi));
  }
  return out;
}

std::vector<double> UnwrappedHeading(std::span<const TrajectorySample> samples) {
  std::vector<double> heading;
  heading.reserve(samples.size());
  for (const TrajectorySample& s : samples) heading.push_back(HeadingYaw(s.q_WR));
  return UnwrapAngles(heading);
}

std::vector<double> ProgressAlongHeading(std::span<const TrajectorySample> samples) {
  const std::vector<double> heading = UnwrappedHeading(samples);
  std::vector<double> progress;
  progress.reserve(samples.size());
  double s_m = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) {
      const double mid = 0.5 * (heading[i - 1] + heading[i]);
      const Eigen::Vector2d step = samples[i].p_WR.head<2>() - samples[i - 1].p_WR.head<2>();
      s_m += step.x() * std::cos(mid) + step.y() * std::sin(mid);
    }
    progress.push_back(s_m);
  }
  return progress;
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

TrackingSummary Summarize(const std::vector<TrackingPoint>& series,
                          const std::vector<double>& integral, int filter_steps) {
  if (integral.size() != series.size())
    throw std::invalid_argument("Summarize: " + std::to_string(integral.size()) +
                                " integral values for " + std::to_string(series.size()) +
                                " points");
  if (filter_steps < 1)
    throw std::invalid_argument("Summarize: filter_steps must be >= 1, got " +
                                std::to_string(filter_steps));
  TrackingSummary summary = Summarize(series);
  if (series.size() < kMinWindowSamples) return summary;
  const size_t n = series.size();
  // the command of point i holds over the step that follows it: the last point's is unused
  std::vector<double> cmd_sum(n, 0.0);  // cmd_sum[i] = Σ_{k<i} commanded_k
  for (size_t i = 1; i < n; ++i) cmd_sum[i] = cmd_sum[i - 1] + series[i - 1].commanded;
  const double duration_s = series.back().t_s - series.front().t_s;
  summary.commanded_mean = cmd_sum[n - 1] / static_cast<double>(n - 1);
  summary.actual_mean = duration_s > 0 ? (integral.back() - integral.front()) / duration_s : kNaN;
  const size_t w = static_cast<size_t>(filter_steps);
  if (n - 1 < w) return summary;
  double abs_sum = 0;
  for (size_t i = 0; i + w < n; ++i) {
    const double dt = series[i + w].t_s - series[i].t_s;
    const double actual = (integral[i + w] - integral[i]) / dt;
    const double commanded = (cmd_sum[i + w] - cmd_sum[i]) / static_cast<double>(w);
    abs_sum += std::abs(actual - commanded);
  }
  summary.filtered_mae = abs_sum / static_cast<double>(n - w);
  return summary;
}

int FilterSteps(double filter_s, double control_dt_s) {
  if (!(filter_s > 0) || !(control_dt_s > 0) || !std::isfinite(filter_s)) return 1;
  return std::max(1, static_cast<int>(std::lround(filter_s / control_dt_s)));
}

TrackingMetrics ComputeTracking(const Trajectory& trajectory, double steady_start_s,
                                double filter_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  const int steps = FilterSteps(filter_s, trajectory.control_dt_s);
  TrackingMetrics m;
  m.yaw_rate_rad_s = Summarize(YawRateSeries(window), UnwrappedHeading(window), steps);
  m.forward_speed_m_s = Summarize(ForwardSpeedSeries(window), ProgressAlongHeading(window), steps);
  m.filter_s = steps * trajectory.control_dt_s;
  return m;
}

}  // namespace solobench::metrics

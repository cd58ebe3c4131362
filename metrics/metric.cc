#include "metrics/metric.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "metrics/energy.h"
#include "metrics/gait.h"
#include "metrics/posture.h"
#include "metrics/slip.h"
#include "metrics/statistics.h"
#include "metrics/survival.h"
#include "metrics/tracking.h"
#include "metrics/turning.h"
#include "metrics/waist.h"

namespace solobench::metrics {

namespace {
constexpr Direction kHigher = Direction::kHigherIsBetter;
constexpr Direction kLower = Direction::kLowerIsBetter;
constexpr Direction kNeither = Direction::kNeither;
}  // namespace

const char* ToString(Direction d) {
  switch (d) {
    case Direction::kHigherIsBetter:
      return "higher";
    case Direction::kLowerIsBetter:
      return "lower";
    case Direction::kNeither:
      return "neither";
  }
  return "neither";
}

const std::vector<MetricInfo>& MetricCatalog() {
  // "window" below is the steady window [steady_start_s, end]
  static const std::vector<MetricInfo> catalog = {
      // survival
      {"survived", "", kHigher,
       "1 if the episode reached its time limit, else 0 (mean: survival rate)"},
      {"end_time_s", "s", kHigher, "simulated time when the episode ended"},
      // tracking
      {"yaw_rate_cmd_mean_rad_s", "rad/s", kNeither,
       "mean commanded yaw rate over the window's control steps"},
      {"yaw_rate_mean_rad_s", "rad/s", kNeither,
       "heading change over the window / its duration (Δψ/T, unwrapped)"},
      {"yaw_rate_mae_rad_s", "rad/s", kLower,
       "mean over control-step samples of |ω_z − commanded| (includes the in-stride sway)"},
      {"yaw_rate_rmse_rad_s", "rad/s", kLower,
       "RMS over control-step samples of ω_z − commanded (includes the in-stride sway)"},
      {"yaw_rate_filtered_mae_rad_s", "rad/s", kLower,
       "mean |stride-average yaw rate − stride-average command| over the window"},
      {"forward_speed_cmd_mean_m_s", "m/s", kNeither,
       "mean commanded forward speed over the window's control steps"},
      {"forward_speed_mean_m_s", "m/s", kNeither,
       "distance made good along the heading over the window / its duration"},
      {"forward_speed_mae_m_s", "m/s", kLower,
       "mean over control-step samples of |speed along the heading − commanded|"},
      {"forward_speed_rmse_m_s", "m/s", kLower,
       "RMS over control-step samples of speed along the heading − commanded"},
      {"forward_speed_filtered_mae_m_s", "m/s", kLower,
       "mean |stride-average forward speed − stride-average command| over the window"},
      {"tracking_filter_s", "s", kNeither,
       "length of the filtered errors' moving average: gait_period_s in whole control steps, "
       "0.5 s without a gait period"},
      {"yaw_rate_error_rad_s", "rad/s", kLower,
       "|yaw_rate_mean − yaw_rate_cmd_mean| over the window"},
      {"forward_speed_error_m_s", "m/s", kLower,
       "|forward_speed_mean − forward_speed_cmd_mean| over the window"},
      // turning
      {"turning_radius_m", "m", kNeither,
       "radius of the circle fitted to the base xy path over the window, when the heading "
       "turned by π/2 or more and the fit's RMS residual is at most 10 % of it; else NaN"},
      {"turning_radius_path_m", "m", kNeither,
       "path length / |heading change| over the window, when the heading turned by π/2 or "
       "more; else NaN"},
      {"turning_curvature_1_m", "1/m", kNeither,
       "signed heading change / path length over the window, + turning left"},
      {"turning_swept_angle_rad", "rad", kNeither,
       "signed heading change over the window (unwrapped), + turning left"},
      {"turning_fit_rms_m", "m", kLower,
       "RMS distance of the base path from its fitted circle (line if straight)"},
      // posture
      {"base_roll_rms_rad", "rad", kLower, "RMS base roll over the window"},
      {"base_pitch_rms_rad", "rad", kLower, "RMS base pitch over the window"},
      // slip
      {"foot_slip_m_s", "m/s", kLower, "mean horizontal speed of feet in contact over the window"},
      // energy
      {"mech_power_mean_w", "W", kLower,
       "drives' work Σ|τ·Δq| (physics rate) over the window / its duration"},
      {"distance_xy_m", "m", kNeither, "length of the base xy path over the window"},
      {"distance_made_good_m", "m", kNeither,
       "progress along the heading in the commanded direction over the window"},
      {"cost_of_transport", "", kLower,
       "drives' work over the window / (m g · distance_made_good); NaN below 1 cm"},
      // waist
      {"waist_angle_rms_rad", "rad", kNeither,
       "RMS waist angle over the window (robots with a waist)"},
      {"waist_angle_range_rad", "rad", kNeither,
       "max − min waist angle over the window (robots with a waist)"},
      // gait
      {"gait_code", "", kNeither,
       "contact pattern: 0 unknown, 1 stand, 2 trot, 3 bound, 4 pace, 5 walk, 6 pronk",
       Scale::kCategorical},
      {"gait_match", "", kHigher,
       "1 if the contact pattern is the policy's gait (trot, leap = bound, crawl = walk), else "
       "0 (mean: fraction recognised)"},
      {"gait_period_s", "s", kNeither, "touchdown-to-touchdown time of a foot over the window"},
      {"duty_factor_fl", "", kNeither, "fraction of the cycle the FL foot is in contact"},
      {"duty_factor_fr", "", kNeither, "fraction of the cycle the FR foot is in contact"},
      {"duty_factor_hl", "", kNeither, "fraction of the cycle the HL foot is in contact"},
      {"duty_factor_hr", "", kNeither, "fraction of the cycle the HR foot is in contact"},
      {"phase_offset_fr_cycle", "cycle", kNeither, "FR touchdown phase after FL's, in [0, 1)",
       Scale::kCircular},
      {"phase_offset_hl_cycle", "cycle", kNeither, "HL touchdown phase after FL's, in [0, 1)",
       Scale::kCircular},
      {"phase_offset_hr_cycle", "cycle", kNeither, "HR touchdown phase after FL's, in [0, 1)",
       Scale::kCircular},
  };
  return catalog;
}

Scale ScaleOf(const std::string& name) {
  for (const MetricInfo& m : MetricCatalog())
    if (m.name == name) return m.scale;
  return Scale::kLinear;
}

const MetricInfo* FindMetric(const std::string& name) {
  const auto& catalog = MetricCatalog();
  const auto it = std::find_if(catalog.begin(), catalog.end(),
                               [&name](const MetricInfo& m) { return m.name == name; });
  return it == catalog.end() ? nullptr : &*it;
}

std::map<std::string, double> ComputeMetrics(const Trajectory& trajectory,
                                             const MetricOptions& options) {
  const double start = options.steady_start_s;
  std::map<std::string, double> m;

  m["survived"] = Survived(trajectory);
  m["end_time_s"] = EndTime(trajectory);

  // the gait first: its period is the tracking filter's length
  const GaitPattern gait = AnalyzeGait(trajectory, start);
  const double filter_s = std::isfinite(gait.period_s) ? gait.period_s : kDefaultTrackingFilter_s;
  const TrackingMetrics tracking = ComputeTracking(trajectory, start, filter_s);
  m["yaw_rate_cmd_mean_rad_s"] = tracking.yaw_rate_rad_s.commanded_mean;
  m["yaw_rate_mean_rad_s"] = tracking.yaw_rate_rad_s.actual_mean;
  m["yaw_rate_mae_rad_s"] = tracking.yaw_rate_rad_s.mae;
  m["yaw_rate_rmse_rad_s"] = tracking.yaw_rate_rad_s.rmse;
  m["yaw_rate_filtered_mae_rad_s"] = tracking.yaw_rate_rad_s.filtered_mae;
  m["forward_speed_cmd_mean_m_s"] = tracking.forward_speed_m_s.commanded_mean;
  m["forward_speed_mean_m_s"] = tracking.forward_speed_m_s.actual_mean;
  m["forward_speed_mae_m_s"] = tracking.forward_speed_m_s.mae;
  m["forward_speed_rmse_m_s"] = tracking.forward_speed_m_s.rmse;
  m["forward_speed_filtered_mae_m_s"] = tracking.forward_speed_m_s.filtered_mae;
  m["tracking_filter_s"] =
      std::isnan(tracking.yaw_rate_rad_s.filtered_mae) ? kNaN : tracking.filter_s;
  m["yaw_rate_error_rad_s"] =
      std::abs(tracking.yaw_rate_rad_s.actual_mean - tracking.yaw_rate_rad_s.commanded_mean);
  m["forward_speed_error_m_s"] =
      std::abs(tracking.forward_speed_m_s.actual_mean - tracking.forward_speed_m_s.commanded_mean);

  const TurningMetrics turning = ComputeTurning(trajectory, start);
  m["turning_radius_m"] = turning.radius_m;
  m["turning_radius_path_m"] = turning.radius_path_m;
  m["turning_curvature_1_m"] = turning.curvature_1_m;
  m["turning_swept_angle_rad"] = turning.swept_angle_rad;
  m["turning_fit_rms_m"] = turning.fit_rms_m;

  const PostureMetrics posture = ComputePosture(trajectory, start);
  m["base_roll_rms_rad"] = posture.roll_rms_rad;
  m["base_pitch_rms_rad"] = posture.pitch_rms_rad;

  m["foot_slip_m_s"] = FootSlip(trajectory, start);

  const EnergyMetrics energy = ComputeEnergy(trajectory, start);
  m["mech_power_mean_w"] = energy.mean_power_w;
  m["distance_xy_m"] = energy.distance_xy_m;
  m["distance_made_good_m"] = energy.distance_made_good_m;
  m["cost_of_transport"] = energy.cost_of_transport;

  const WaistMetrics waist = ComputeWaist(trajectory, start);
  m["waist_angle_rms_rad"] = waist.angle_rms_rad;
  m["waist_angle_range_rad"] = waist.angle_range_rad;

  m["gait_code"] = gait.analyzed ? static_cast<double>(gait.type) : kNaN;
  const GaitType expected = ExpectedGaitType(options.expected_gait);
  m["gait_match"] = (gait.analyzed && expected != GaitType::kUnknown)
                        ? static_cast<double>(gait.type == expected)
                        : kNaN;
  m["gait_period_s"] = gait.period_s;
  m["duty_factor_fl"] = gait.duty_factor[0];
  m["duty_factor_fr"] = gait.duty_factor[1];
  m["duty_factor_hl"] = gait.duty_factor[2];
  m["duty_factor_hr"] = gait.duty_factor[3];
  m["phase_offset_fr_cycle"] = gait.phase_offset_cycle[1];
  m["phase_offset_hl_cycle"] = gait.phase_offset_cycle[2];
  m["phase_offset_hr_cycle"] = gait.phase_offset_cycle[3];
  return m;
}

}  // namespace solobench::metrics

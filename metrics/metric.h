// Metric catalogue and evaluation: named, unit-carrying, directed numbers computed from a
// Trajectory by pure functions. Reporters format from MetricInfo (unit, which way is better).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "metrics/trajectory.h"

namespace solobench::metrics {

enum class Direction { kHigherIsBetter, kLowerIsBetter, kNeither };
const char* ToString(Direction d);  // "higher", "lower", "neither"

// How a metric's values aggregate over episodes: linearly (mean, std, median, bootstrap),
// on the circle (phases in cycles: circular mean and std), or not at all (a category coded as
// a number, such as gait_code: counts only).
enum class Scale { kLinear, kCircular, kCategorical };

struct MetricInfo {
  std::string name;  // column name, snake_case with the unit last: "yaw_rate_mae_rad_s"
  std::string unit;  // display unit: "rad/s", "%", "m", "" (dimensionless)
  Direction direction = Direction::kNeither;
  std::string description;  // one line for reports
  Scale scale = Scale::kLinear;
};

// The catalogue's scale for `name`; kLinear for a name it does not list.
Scale ScaleOf(const std::string& name);

// Where a metric looks. The steady window skips the start (the robot accelerating after a
// reset, legged_gym's command transients) and ends at the episode's end.
struct MetricOptions {
  double steady_start_s = 5.0;     // steady window: [steady_start_s, end]
  double contact_speed_m_s = 0.0;  // (reserved) foot slip counts feet in contact only
  // The gait the policy was made for ("trot", "leap", "crawl", or a metric label such as
  // "bound"); gait_match says whether the contact pattern shows it. Empty or "none": no
  // expectation, gait_match is NaN.
  std::string expected_gait;
};

// Bumped whenever a metric's definition changes the values it gives. A result store records
// the version its rows were computed with, and one run never mixes two (ResultStore refuses
// to add rows to a store of another version). 1: control-step sample means, unwrapped circle
// fit, path-length CoT, phase-band gait labels; 2: docs/metrics.md as it stands.
inline constexpr int kMetricDefinitionsVersion = 2;

// Every metric solobench computes, in report order. The families and their plot data live in
// survival.h, tracking.h (YawRateSeries), turning.h (FitCircle), posture.h, slip.h, energy.h,
// waist.h and gait.h (gait_code ↔ label: ToString(GaitTypeFromCode(code))).
const std::vector<MetricInfo>& MetricCatalog();
const MetricInfo* FindMetric(const std::string& name);  // nullptr when unknown

// Evaluates every catalogue metric; a metric that does not apply (no waist, window empty,
// episode ended before the window) is NaN, never absent.
std::map<std::string, double> ComputeMetrics(const Trajectory& trajectory,
                                             const MetricOptions& options);

}  // namespace solobench::metrics

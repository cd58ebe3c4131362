#include "metrics/energy.h"

#include <cmath>

#include "metrics/tracking.h"
#include "metrics/window.h"

namespace solobench::metrics {

namespace {
// Below this the robot made no headway and a cost per distance means nothing (or is huge).
constexpr double kMinDistance_m = 1e-2;
}  // namespace

double PathLengthXY(std::span<const TrajectorySample> samples) {
  double length = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    length += (samples[i].p_WR.head<2>() - samples[i - 1].p_WR.head<2>()).norm();
  }
  return length;
}

double DistanceMadeGood(std::span<const TrajectorySample> samples) {
  const std::vector<double> progress = ProgressAlongHeading(samples);
  double d_m = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    // the command of sample i − 1 is the one the step towards sample i followed
    const double cmd = samples[i - 1].cmd_vx_m_s;
    const double sign = cmd > 0 ? 1.0 : (cmd < 0 ? -1.0 : 0.0);
    d_m += sign * (progress[i] - progress[i - 1]);
  }
  return d_m;
}

EnergyMetrics ComputeEnergy(const Trajectory& trajectory, double steady_start_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  EnergyMetrics m;
  if (!IsUsable(window)) return m;
  m.work_j = window.back().drive_work_j - window.front().drive_work_j;
  const double duration_s = window.back().t_s - window.front().t_s;
  if (duration_s > 0) m.mean_power_w = m.work_j / duration_s;
  m.distance_xy_m = PathLengthXY(window);
  m.distance_made_good_m = DistanceMadeGood(window);
  if (trajectory.mass_kg > 0 && m.distance_made_good_m >= kMinDistance_m) {
    m.cost_of_transport =
        m.work_j / (trajectory.mass_kg * kStandardGravity_m_s2 * m.distance_made_good_m);
  }
  return m;
}

}  // namespace solobench::metrics

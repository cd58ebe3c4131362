#include "metrics/energy.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/window.h"

namespace solobench::metrics {

namespace {
// Below this the robot stood still and a cost per distance means nothing.
constexpr double kMinDistance_m = 1e-3;
}  // namespace

double MechanicalPower(const TrajectorySample& sample) {
  if (sample.tau.size() != sample.dq.size()) {
    throw std::invalid_argument("MechanicalPower: sample at t = " + std::to_string(sample.t_s) +
                                " has " + std::to_string(sample.tau.size()) + " torques but " +
                                std::to_string(sample.dq.size()) + " joint velocities");
  }
  return sample.tau.cwiseProduct(sample.dq).cwiseAbs().sum();
}

double PathLengthXY(std::span<const TrajectorySample> samples) {
  double length = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    length += (samples[i].p_WR.head<2>() - samples[i - 1].p_WR.head<2>()).norm();
  }
  return length;
}

EnergyMetrics ComputeEnergy(const Trajectory& trajectory, double steady_start_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  EnergyMetrics m;
  if (!IsUsable(window)) return m;
  // work: trapezoidal rule over the control steps
  double work_j = 0;
  double previous_power_w = MechanicalPower(window.front());
  for (size_t i = 1; i < window.size(); ++i) {
    const double power_w = MechanicalPower(window[i]);
    work_j += 0.5 * (previous_power_w + power_w) * (window[i].t_s - window[i - 1].t_s);
    previous_power_w = power_w;
  }
  const double duration_s = window.back().t_s - window.front().t_s;
  if (duration_s > 0) m.mean_power_w = work_j / duration_s;
  m.distance_xy_m = PathLengthXY(window);
  if (trajectory.mass_kg > 0 && m.distance_xy_m >= kMinDistance_m) {
    m.cost_of_transport = work_j / (trajectory.mass_kg * kStandardGravity_m_s2 * m.distance_xy_m);
  }
  return m;
}

}  // namespace solobench::metrics

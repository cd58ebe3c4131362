#include "metrics/waist.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/statistics.h"
#include "metrics/window.h"

namespace solobench::metrics {

WaistMetrics ComputeWaist(const Trajectory& trajectory, double steady_start_s) {
  WaistMetrics m;
  const int j = trajectory.waist_joint;
  if (j < 0) return m;
  const auto window = SteadyWindow(trajectory, steady_start_s);
  if (!IsUsable(window)) return m;
  std::vector<double> angle, angle_sq;
  for (const TrajectorySample& s : window) {
    if (j >= s.q.size()) {
      throw std::invalid_argument("ComputeWaist: waist_joint " + std::to_string(j) +
                                  " but the sample at t = " + std::to_string(s.t_s) + " has " +
                                  std::to_string(s.q.size()) + " joint angles");
    }
    angle.push_back(s.q(j));
    angle_sq.push_back(s.q(j) * s.q(j));
  }
  m.angle_rms_rad = std::sqrt(Mean(angle_sq));
  m.angle_range_rad = Max(angle) - Min(angle);
  return m;
}

}  // namespace solobench::metrics

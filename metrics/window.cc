#include "metrics/window.h"

#include <algorithm>

namespace solobench::metrics {

namespace {
// Control steps accumulate as i * dt; a window starting "at 5 s" must not lose the 5 s step to
// a sample stored as 4.9999999999.
constexpr double kTimeTolerance_s = 1e-9;
}  // namespace

std::span<const TrajectorySample> SteadyWindow(const Trajectory& trajectory,
                                               double steady_start_s) {
  const auto& samples = trajectory.samples;
  const auto first = std::partition_point(samples.begin(), samples.end(),
                                          [steady_start_s](const TrajectorySample& s) {
                                            return s.t_s < steady_start_s - kTimeTolerance_s;
                                          });
  return {first, samples.end()};
}

bool IsUsable(std::span<const TrajectorySample> window) {
  return window.size() >= kMinWindowSamples;
}

}  // namespace solobench::metrics

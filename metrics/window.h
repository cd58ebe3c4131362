// Steady window: the part of an episode that windowed metrics look at, [steady_start_s, end].
//
// It skips the start (the robot accelerating after a reset, command transients) and ends with
// the last sample, so an episode that fell inside the window is judged up to its fall.
#pragma once

#include <cstddef>
#include <span>

#include "metrics/trajectory.h"

namespace solobench::metrics {

// Fewest samples a windowed metric needs; with fewer (the episode ended before the window
// started, or just after) the metric is NaN.
inline constexpr size_t kMinWindowSamples = 2;

// The samples with t_s >= steady_start_s, up to the last one. Samples are in time order; a
// start that falls on a control step includes that step (1e-9 s tolerance for rounding).
std::span<const TrajectorySample> SteadyWindow(const Trajectory& trajectory, double steady_start_s);

// True when the window holds at least kMinWindowSamples samples.
bool IsUsable(std::span<const TrajectorySample> window);

}  // namespace solobench::metrics

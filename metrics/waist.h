// Waist usage (solo9): how much the waist turns over the steady window.
#pragma once

#include <limits>

#include "metrics/trajectory.h"

namespace solobench::metrics {

struct WaistMetrics {
  double angle_rms_rad = std::numeric_limits<double>::quiet_NaN();    // RMS about 0 (straight)
  double angle_range_rad = std::numeric_limits<double>::quiet_NaN();  // max − min
};

// The waist joint's angle q[waist_joint] over the steady window [steady_start_s, end]. NaN for
// robots without a waist (waist_joint < 0) and for windows with fewer than kMinWindowSamples
// samples. Throws std::invalid_argument when a sample's q does not reach waist_joint.
WaistMetrics ComputeWaist(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

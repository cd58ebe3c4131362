// Foot slip: how fast feet slide while they are supposed to be planted.
#pragma once

#include "metrics/trajectory.h"

namespace solobench::metrics {

// Mean horizontal (world xy) speed of the foot centres over every (sample, foot) pair in
// contact within the steady window [steady_start_s, end], m/s. NaN when the window holds
// fewer than kMinWindowSamples samples or no foot touches the ground in it. Throws
// std::invalid_argument when a sample's foot_contact and v_WF_W differ in size.
double FootSlip(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

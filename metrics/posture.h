// Posture: how level the base stays, as RMS roll and pitch over the steady window.
#pragma once

#include <Eigen/Geometry>
#include <limits>

#include "metrics/trajectory.h"

namespace solobench::metrics {

// Roll and pitch of the base in the yaw–pitch–roll (z–y′–x″) convention, R_WR =
// Rz(yaw) Ry(pitch) Rx(roll): roll about the base's own x axis, pitch about the heading's y
// axis, both independent of where the base is heading. rad; pitch in [−π/2, π/2].
struct RollPitch {
  double roll_rad = 0;
  double pitch_rad = 0;
};
RollPitch BaseRollPitch(const Eigen::Quaterniond& q_WR);

// RMS about level (0), not about the mean: a base that walks tilted scores its tilt.
struct PostureMetrics {
  double roll_rms_rad = std::numeric_limits<double>::quiet_NaN();
  double pitch_rms_rad = std::numeric_limits<double>::quiet_NaN();
};

// Over the steady window [steady_start_s, end]; NaN when it holds fewer than
// kMinWindowSamples samples.
PostureMetrics ComputePosture(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

// Energy: mechanical power at the joints and the cost of transport over the steady window.
//
// Cost of transport = ∫ Σ_j |τ_j q̇_j| dt / (m g d): dimensionless, the work the drives do per
// unit weight and distance. Negative work (a joint braking) counts as positive, since the
// solo motors do not recover it; the waist is a joint like the others.
//
// The work is integrated at the physics rate (TrajectorySample::drive_work_j), not from one
// torque per control step. d is the distance made good along the commanded direction: the
// progress along the heading (ProgressAlongHeading), counted forward for a forward command and
// backward for a backward one. The root's path length, the older choice, grows with every
// sway and push jolt, so under pushes the cost fell as the pushes grew.
#pragma once

#include <limits>
#include <span>

#include "metrics/trajectory.h"

namespace solobench::metrics {

inline constexpr double kStandardGravity_m_s2 = 9.81;  // legged_gym's and Bullet scenes' g

// Length of the root's path in the world xy plane, m: the sum of the steps between samples,
// so a circle walked counts its circumference, not its net displacement.
double PathLengthXY(std::span<const TrajectorySample> samples);

// Distance made good along the command over samples: each step's progress along the heading
// times the sign of the step's forward command (0 for a step commanded to stand or turn in
// place), m.
double DistanceMadeGood(std::span<const TrajectorySample> samples);

struct EnergyMetrics {
  double work_j = std::numeric_limits<double>::quiet_NaN();         // drives' work in the window
  double mean_power_w = std::numeric_limits<double>::quiet_NaN();   // work / window duration
  double distance_xy_m = std::numeric_limits<double>::quiet_NaN();  // PathLengthXY
  double distance_made_good_m = std::numeric_limits<double>::quiet_NaN();  // DistanceMadeGood
  // work / (m g · distance made good); NaN also when the mass is not positive or the base did
  // not make good 1 cm along its command.
  double cost_of_transport = std::numeric_limits<double>::quiet_NaN();
};

// Over the steady window [steady_start_s, end]. NaN when the window holds fewer than
// kMinWindowSamples samples.
EnergyMetrics ComputeEnergy(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

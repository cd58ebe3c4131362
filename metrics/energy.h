// Energy: mechanical power at the joints and the cost of transport over the steady window.
//
// Cost of transport = ∫ Σ_j |τ_j q̇_j| dt / (m g d): dimensionless, the work the drives do per
// unit weight and distance. Negative work (a joint braking) counts as positive, since the
// solo motors do not recover it; the waist is a joint like the others.
#pragma once

#include <limits>
#include <span>

#include "metrics/trajectory.h"

namespace solobench::metrics {

inline constexpr double kStandardGravity_m_s2 = 9.81;  // legged_gym's and Bullet scenes' g

// Σ_j |τ_j q̇_j| at one sample, W. Throws std::invalid_argument when tau and dq differ in size.
double MechanicalPower(const TrajectorySample& sample);

// Length of the root's path in the world xy plane, m: the sum of the steps between samples,
// so a circle walked counts its circumference, not its net displacement.
double PathLengthXY(std::span<const TrajectorySample> samples);

struct EnergyMetrics {
  double mean_power_w = std::numeric_limits<double>::quiet_NaN();   // work / window duration
  double distance_xy_m = std::numeric_limits<double>::quiet_NaN();  // PathLengthXY
  // NaN also when the mass is not positive or the base did not travel (d < 1 mm).
  double cost_of_transport = std::numeric_limits<double>::quiet_NaN();
};

// Over the steady window [steady_start_s, end]; work integrated with the trapezoidal rule
// between consecutive samples. NaN when the window holds fewer than kMinWindowSamples samples.
EnergyMetrics ComputeEnergy(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

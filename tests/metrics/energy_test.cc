#include "metrics/energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "metrics/window.h"
#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;
constexpr double kMassG = 2.5 * kStandardGravity_m_s2;  // MakeTrajectory's 2.5 kg

TEST(Energy, CostOfTransportOfConstantPowerOverKnownDistance) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    synthetic::ConstantPower(s, 4.0);
    s.cmd_vx_m_s = 0.5;
    s.p_WR.x() = 0.5 * s.t_s;  // 5 m in the 10 s window
  });
  const EnergyMetrics m = ComputeEnergy(traj, 5.0);
  EXPECT_NEAR(m.work_j, 40.0, 1e-9);
  EXPECT_NEAR(m.mean_power_w, 4.0, 1e-9);
  EXPECT_NEAR(m.distance_xy_m, 5.0, 1e-9);
  EXPECT_NEAR(m.distance_made_good_m, 5.0, 1e-9);
  EXPECT_NEAR(m.cost_of_transport, 40.0 / (kMassG * 5.0), 1e-9);
}

// The work comes from the physics-rate integral, not from the torques at the samples: drives
// that work only between samples (τ·q̇ = 0 at every sample: MakeTrajectory's zeros) still cost.
TEST(Energy, WorkBetweenSamplesCounts) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.drive_work_j = 3.0 * s.t_s;  // τ·q̇ = 0 at each sample
    s.cmd_vx_m_s = 0.4;
    s.p_WR.x() = 0.4 * s.t_s;
  });
  const EnergyMetrics m = ComputeEnergy(traj, 5.0);
  EXPECT_EQ(traj.samples[300].tau.cwiseProduct(traj.samples[300].dq).cwiseAbs().sum(), 0.0);
  EXPECT_NEAR(m.mean_power_w, 3.0, 1e-9);
  EXPECT_NEAR(m.cost_of_transport, 30.0 / (kMassG * 4.0), 1e-9);
}

// Pushes jolt the base sideways and back and forth: the path grows, the distance made good
// along the command does not, and neither does the cost's denominator.
TEST(Energy, PushJitterDoesNotLowerTheCost) {
  const auto walk = [](double jitter_m) {
    return MakeTrajectory(15.0, [jitter_m](TrajectorySample& s) {
      synthetic::ConstantPower(s, 5.0);
      s.cmd_vx_m_s = 0.5;
      s.p_WR.x() = 0.5 * s.t_s + jitter_m * std::sin(11.0 * s.t_s);
      s.p_WR.y() = jitter_m * std::sin(7.0 * s.t_s);
    });
  };
  const EnergyMetrics calm = ComputeEnergy(walk(0.0), 5.0);
  const EnergyMetrics pushed = ComputeEnergy(walk(0.05), 5.0);
  EXPECT_GT(pushed.distance_xy_m, calm.distance_xy_m + 0.9);
  const double jolt = 0.05 * (std::sin(11.0 * 15.0) - std::sin(11.0 * 5.0));
  EXPECT_NEAR(pushed.distance_made_good_m, 5.0 + jolt, 1e-9);
  EXPECT_NEAR(pushed.cost_of_transport, 50.0 / (kMassG * (5.0 + jolt)), 1e-9);
}

TEST(Energy, BackwardCommandCountsBackwardProgress) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    synthetic::ConstantPower(s, 2.0);
    s.cmd_vx_m_s = -0.3;
    s.p_WR.x() = -0.3 * s.t_s;  // heading +x, walking backwards
  });
  const EnergyMetrics m = ComputeEnergy(traj, 5.0);
  EXPECT_NEAR(m.distance_made_good_m, 3.0, 1e-9);
  EXPECT_NEAR(m.cost_of_transport, 20.0 / (kMassG * 3.0), 1e-9);
  EXPECT_NEAR(DistanceMadeGood(SteadyWindow(traj, 5.0)), 3.0, 1e-9);
}

TEST(Energy, DistanceXYIsThePathLengthNotTheDisplacement) {
  // 0.6 m/s on a circle: 6 m of path in the window whatever the chord between its ends
  const Trajectory traj =
      MakeTrajectory(15.0, [](TrajectorySample& s) { synthetic::OnCircle(s, 0.6, -0.4); });
  EXPECT_NEAR(ComputeEnergy(traj, 5.0).distance_xy_m, 6.0, 1e-4);
  EXPECT_NEAR(ComputeEnergy(traj, 5.0).distance_made_good_m, 6.0, 1e-4);
  EXPECT_NEAR(PathLengthXY(SteadyWindow(traj, 5.0)), 6.0, 1e-4);
}

TEST(Energy, CostOfTransportNaNWhenNotMovingOrMassless) {
  const Trajectory standing =
      MakeTrajectory(15.0, [](TrajectorySample& s) { synthetic::ConstantPower(s, 4.0); });
  const EnergyMetrics m = ComputeEnergy(standing, 5.0);
  EXPECT_NEAR(m.mean_power_w, 4.0, 1e-9);
  EXPECT_EQ(m.distance_xy_m, 0.0);
  EXPECT_TRUE(std::isnan(m.cost_of_transport));

  // commanded to stand (forward speed 0): drifting is not transport
  const Trajectory drifting = MakeTrajectory(15.0, [](TrajectorySample& s) {
    synthetic::ConstantPower(s, 4.0);
    s.p_WR.x() = 0.1 * s.t_s;
  });
  EXPECT_EQ(ComputeEnergy(drifting, 5.0).distance_made_good_m, 0.0);
  EXPECT_TRUE(std::isnan(ComputeEnergy(drifting, 5.0).cost_of_transport));

  Trajectory massless = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.cmd_vx_m_s = 1.0;
    s.p_WR.x() = s.t_s;
  });
  massless.mass_kg = 0;
  EXPECT_TRUE(std::isnan(ComputeEnergy(massless, 5.0).cost_of_transport));
  EXPECT_TRUE(std::isnan(ComputeEnergy(MakeTrajectory(4.0), 5.0).mean_power_w));
}

}  // namespace
}  // namespace solobench::metrics

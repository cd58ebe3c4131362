#include "metrics/energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "metrics/window.h"
#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

// 8 joints: |τ·q̇| = 2·0.5 + 1·2 + 4·0.25 = 4 W, the other joints idle; negative work counts.
void ConstantPower(TrajectorySample& s) {
  s.tau.head<3>() << 2.0, -1.0, 4.0;
  s.dq.head<3>() << 0.5, 2.0, -0.25;
  s.dq(5) = 3.0;  // moving without torque: no work
}

TEST(Energy, MechanicalPowerSumsAbsoluteJointPowers) {
  TrajectorySample s;
  s.tau = s.dq = Eigen::VectorXd::Zero(8);
  ConstantPower(s);
  EXPECT_NEAR(MechanicalPower(s), 4.0, 1e-12);
}

TEST(Energy, CostOfTransportOfConstantPowerOverKnownDistance) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    ConstantPower(s);
    s.p_WR.x() = 0.5 * s.t_s;  // 5 m in the 10 s window
  });
  const EnergyMetrics m = ComputeEnergy(traj, 5.0);
  EXPECT_NEAR(m.mean_power_w, 4.0, 1e-9);
  EXPECT_NEAR(m.distance_xy_m, 5.0, 1e-9);
  EXPECT_NEAR(m.cost_of_transport, 4.0 * 10.0 / (2.5 * 9.81 * 5.0), 1e-9);
}

TEST(Energy, DistanceIsThePathLengthNotTheDisplacement) {
  // 0.6 m/s on a circle: 6 m of path in the window whatever the chord between its ends
  const Trajectory traj =
      MakeTrajectory(15.0, [](TrajectorySample& s) { synthetic::OnCircle(s, 0.6, -0.4); });
  EXPECT_NEAR(ComputeEnergy(traj, 5.0).distance_xy_m, 6.0, 1e-4);
  EXPECT_NEAR(PathLengthXY(SteadyWindow(traj, 5.0)), 6.0, 1e-4);
}

TEST(Energy, CostOfTransportNaNWhenNotMovingOrMassless) {
  Trajectory standing = MakeTrajectory(15.0, ConstantPower);
  const EnergyMetrics m = ComputeEnergy(standing, 5.0);
  EXPECT_NEAR(m.mean_power_w, 4.0, 1e-9);
  EXPECT_EQ(m.distance_xy_m, 0.0);
  EXPECT_TRUE(std::isnan(m.cost_of_transport));

  Trajectory massless = MakeTrajectory(15.0, [](TrajectorySample& s) { s.p_WR.x() = s.t_s; });
  massless.mass_kg = 0;
  EXPECT_TRUE(std::isnan(ComputeEnergy(massless, 5.0).cost_of_transport));
  EXPECT_TRUE(std::isnan(ComputeEnergy(MakeTrajectory(4.0), 5.0).mean_power_w));
}

TEST(Energy, MismatchedJointVectorsThrow) {
  TrajectorySample s;
  s.tau = Eigen::VectorXd::Zero(9);
  s.dq = Eigen::VectorXd::Zero(8);
  EXPECT_THROW(MechanicalPower(s), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::metrics

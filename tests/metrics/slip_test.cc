#include "metrics/slip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

TEST(FootSlip, StandingRobotDoesNotSlip) { EXPECT_EQ(FootSlip(MakeTrajectory(15.0), 5.0), 0.0); }

TEST(FootSlip, OnlyHorizontalSpeedOfFeetInContactCounts) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.foot_contact = {true, false, true, false};
    s.v_WF_W[0] = Eigen::Vector3d(0.03, 0.04, 0.5);  // 0.05 horizontal, vertical ignored
    s.v_WF_W[1] = Eigen::Vector3d(2.0, 0, 0);        // swinging: ignored
    s.v_WF_W[2] = Eigen::Vector3d(0, -0.15, 0);
    s.v_WF_W[3] = Eigen::Vector3d(2.0, 0, 0);
  });
  EXPECT_NEAR(FootSlip(traj, 5.0), 0.1, 1e-12);  // (0.05 + 0.15) / 2
}

TEST(FootSlip, OnlyTheSteadyWindowCounts) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    if (s.t_s < 4.99) s.v_WF_W.assign(4, Eigen::Vector3d(1, 0, 0));
  });
  EXPECT_EQ(FootSlip(traj, 5.0), 0.0);
  EXPECT_NEAR(FootSlip(traj, 0.0), 250.0 / 751.0, 1e-12);  // 1 m/s for 250 of 751 samples
}

TEST(FootSlip, NaNWithoutContactsOrWindow) {
  const Trajectory airborne =
      MakeTrajectory(15.0, [](TrajectorySample& s) { s.foot_contact.assign(4, false); });
  EXPECT_TRUE(std::isnan(FootSlip(airborne, 5.0)));
  EXPECT_TRUE(std::isnan(FootSlip(MakeTrajectory(3.0), 5.0)));
}

TEST(FootSlip, MismatchedFootVectorsThrow) {
  const Trajectory traj = MakeTrajectory(6.0, [](TrajectorySample& s) { s.v_WF_W.resize(3); });
  EXPECT_THROW(FootSlip(traj, 5.0), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::metrics

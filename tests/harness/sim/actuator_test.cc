#include "harness/sim/actuator.h"

#include <gtest/gtest.h>

namespace solobench::sim {
namespace {

robots::ActuatorSpec Leg() {
  robots::ActuatorSpec a;
  a.torque_constant_Nm_per_A = 0.025;
  a.gear_ratio = 9;
  a.max_current_A = 12;
  a.velocity_limit_rad_s = 80;
  return a;
}

TEST(Actuator, TorqueLimitIsKtGearCurrentMotors) {
  robots::ActuatorSpec a = Leg();
  EXPECT_NEAR(a.TorqueLimit(), 2.7, 1e-12);
  a.motors = 2;
  EXPECT_NEAR(a.TorqueLimit(), 5.4, 1e-12);
}

TEST(Actuator, PdWithinLimits) {
  JointCommand c{0.5, 0.0, 5.0, 0.1, 0.2};
  EXPECT_NEAR(DriveTorque(Leg(), c, 0.3, 1.0), 5.0 * 0.2 - 0.1 * 1.0 + 0.2, 1e-12);
}

TEST(Actuator, ClipsAtTorqueLimit) {
  JointCommand c{2.0, 0.0, 20.0, 0.0, 0.0};
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 0.0), Leg().TorqueLimit());
  c.q_target_rad = -2.0;
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 0.0), -Leg().TorqueLimit());
}

TEST(Actuator, NoTorqueThatDrivesPastTheVelocityLimit) {
  JointCommand c{1.0, 0.0, 5.0, 0.0, 0.0};
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 80.0), 0.0);   // would accelerate further: none
  EXPECT_GT(DriveTorque(Leg(), c, 0.0, -80.0), 0.0);  // braking is still available
  EXPECT_GT(DriveTorque(Leg(), c, 0.0, 79.0), 0.0);
}

// A policy trained with a lower clip (the solo8 fork's 2.5 N·m) gets it; a higher one cannot
// exceed the motors.
TEST(Actuator, ACommandsTorqueLimitBelowTheMotorsClipsThere) {
  JointCommand c{2.0, 0.0, 20.0, 0.0, 0.0};
  c.torque_limit_Nm = 2.5;
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 0.0), 2.5);
  c.q_target_rad = -2.0;
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 0.0), -2.5);
  c.torque_limit_Nm = 10;
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 0.0), -Leg().TorqueLimit());
}

// legged_gym has no velocity-limit cutoff: a command may turn it off.
TEST(Actuator, TheVelocityCutoffCanBeTurnedOff) {
  JointCommand c{1.0, 0.0, 2.0, 0.0, 0.0};
  c.velocity_cutoff = false;
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 80.0), 2.0);
  EXPECT_EQ(DriveTorque(Leg(), c, 0.0, 200.0), 2.0);
}

TEST(Actuator, DampingOpposesMotion) {
  robots::ActuatorSpec a = Leg();
  a.damping_Nm_s_per_rad = 0.01;
  EXPECT_NEAR(DampingTorque(a, 3.0), -0.03, 1e-15);
}

}  // namespace
}  // namespace solobench::sim

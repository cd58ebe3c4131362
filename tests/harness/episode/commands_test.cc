#include "harness/episode/commands.h"

#include <gtest/gtest.h>

#include <cmath>

namespace solobench::episode {
namespace {

sim::RobotState At(double x, double y, double yaw) {
  sim::RobotState s;
  s.p_WR = Eigen::Vector3d(x, y, 0.24);
  s.q_WR = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return s;
}

TEST(Commands, ConstantAndSchedule) {
  CommandSpec c;
  c.vx_m_s = 0.6;
  c.yaw_rate_rad_s = -0.4;
  CommandSource constant(c, At(0, 0, 0));
  EXPECT_EQ(constant.At(3.0, At(1, 1, 1)).yaw_rate_rad_s, -0.4);

  CommandSpec s;
  s.kind = CommandKind::kSchedule;
  s.schedule = {{1.0, 0.5, 0.0}, {3.0, 0.0, 0.3}};
  CommandSource sched(s, At(0, 0, 0));
  EXPECT_EQ(sched.At(0.5, At(0, 0, 0)).vx_m_s, 0.0);  // before the first segment: zero
  EXPECT_EQ(sched.At(1.0, At(0, 0, 0)).vx_m_s, 0.5);
  EXPECT_EQ(sched.At(2.99, At(0, 0, 0)).vx_m_s, 0.5);
  EXPECT_EQ(sched.At(3.0, At(0, 0, 0)).yaw_rate_rad_s, 0.3);
}

TEST(Commands, InvalidSpecsNameTheProblem) {
  CommandSpec s;
  s.kind = CommandKind::kSchedule;
  s.schedule = {{2.0, 0, 0}, {1.0, 0, 0}};
  EXPECT_THROW(ValidateCommandSpec(s), std::invalid_argument);
  CommandSpec w;
  w.kind = CommandKind::kWaypoints;
  EXPECT_THROW(CommandSource(w, At(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(ParseCommandKind("teleport"), std::invalid_argument);
}

// legged_gym's heading_command: yaw rate = clip(0.5 · wrap(target − heading), ±1), the target
// in the start frame.
TEST(Commands, HeadingCommandAsLeggedGymComputesIt) {
  CommandSpec h;
  h.kind = CommandKind::kHeading;
  h.vx_m_s = 0.4;
  h.heading.heading_rad = 0.5;
  CommandSource source(h, At(2, 3, 0.3));  // spawned facing 0.3 rad: the target is 0.8
  EXPECT_EQ(source.At(0, At(2, 3, 0.3)).vx_m_s, 0.4);
  EXPECT_NEAR(source.At(0, At(2, 3, 0.3)).yaw_rate_rad_s, 0.25, 1e-12);
  EXPECT_NEAR(source.At(1, At(2, 3, 0.8)).yaw_rate_rad_s, 0.0, 1e-12);
  EXPECT_NEAR(source.At(1, At(2, 3, -2.0)).yaw_rate_rad_s, 1.0, 1e-12);  // clipped
  // the error is wrapped: 3.1 → −3.1 is a short step left, not most of a turn right
  h.heading.heading_rad = 3.1;
  CommandSource wrap(h, At(0, 0, 0));
  EXPECT_NEAR(wrap.At(0, At(0, 0, -3.1)).yaw_rate_rad_s, 0.5 * std::remainder(3.1 + 3.1, 2 * M_PI),
              1e-12);
  EXPECT_LT(wrap.At(0, At(0, 0, -3.1)).yaw_rate_rad_s, 0.0);
  EXPECT_EQ(ParseCommandKind("heading"), CommandKind::kHeading);
  h.heading.gain_per_s = 0;
  EXPECT_THROW(ValidateCommandSpec(h), std::invalid_argument);
}

// A unicycle that does exactly what it is told follows the square through every corner.
TEST(Commands, WaypointFollowerDrivesAUnicycleRoundASquare) {
  CommandSpec w;
  w.kind = CommandKind::kWaypoints;
  w.waypoints.points_m = {{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  w.waypoints.speed_m_s = 0.5;
  // start somewhere else, turned: the path is in the start frame
  double x = 2.0, y = -1.0, yaw = M_PI / 2;
  CommandSource src(w, At(x, y, yaw));
  const double dt = 0.02;
  double t = 0;
  for (; t < 40 && !src.finished(); t += dt) {
    const CommandSample c = src.At(t, At(x, y, yaw));
    EXPECT_LE(std::abs(c.yaw_rate_rad_s), w.waypoints.max_yaw_rate_rad_s);
    yaw += c.yaw_rate_rad_s * dt;
    x += c.vx_m_s * std::cos(yaw) * dt;
    y += c.vx_m_s * std::sin(yaw) * dt;
  }
  EXPECT_TRUE(src.finished());
  EXPECT_EQ(src.reached(), 4);
  // back at the start: the square's last corner is the origin of the start frame
  EXPECT_LT(std::hypot(x - 2.0, y + 1.0), w.waypoints.reach_radius_m + 1e-9);
  const CommandSample stop = src.At(t, At(x, y, yaw));
  EXPECT_EQ(stop.vx_m_s, 0.0);
}

}  // namespace
}  // namespace solobench::episode

// Velocity commands fed to a policy: forward speed and yaw rate, as the paper's policies take
// them (legged_gym's commands[0] and commands[2]).
//
//   constant   fixed values for the whole episode
//   schedule   piecewise constant: each segment holds from its start time until the next
//   waypoints  a path follower: pure pursuit towards the next waypoint, turning the path into
//              forward-speed and yaw-rate commands. Waypoints are given in the robot's start
//              frame (x forward, y left, origin at the spawn point, heading at spawn yaw), so
//              a course means the same thing wherever the randomized spawn puts the robot.
//   heading    legged_gym's default heading_command mode: a constant forward speed, and the
//              yaw rate clip(gain · wrap(target heading − heading), ±max) towards a heading
//              given in the start frame (0: the heading at spawn); legged_gym's gain 0.5 and
//              clip ±1 rad/s are the defaults, so its play setting can be reproduced.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "harness/sim/observation.h"

namespace solobench::episode {

struct CommandSample {
  double vx_m_s = 0;          // forward speed in the base heading frame
  double yaw_rate_rad_s = 0;  // about world z
};

enum class CommandKind { kConstant, kSchedule, kWaypoints, kHeading };
// "constant", "schedule", "waypoints", "heading"
const std::vector<std::string>& CommandKindNames();
CommandKind ParseCommandKind(const std::string& name);  // throws listing the allowed names

struct CommandSegment {
  double start_s = 0;
  double vx_m_s = 0;
  double yaw_rate_rad_s = 0;
};

struct WaypointSpec {
  std::vector<Eigen::Vector2d> points_m;  // in the start frame; at least one
  double speed_m_s = 0.5;                 // cruise forward speed
  double max_yaw_rate_rad_s = 0.5;        // clamp (Table I trains on ±0.5)
  double yaw_gain_per_s = 1.5;            // yaw rate per rad of heading error
  double reach_radius_m = 0.2;            // a waypoint counts as reached within this distance
  bool loop = false;                      // go back to the first point after the last
};

struct HeadingSpec {
  double heading_rad = 0;           // target, in the start frame (+ left of the spawn heading)
  double gain_per_s = 0.5;          // yaw rate per rad of heading error (legged_gym 0.5)
  double max_yaw_rate_rad_s = 1.0;  // clip (legged_gym ±1)
};

struct CommandSpec {
  CommandKind kind = CommandKind::kConstant;
  double vx_m_s = 0;                     // constant
  double yaw_rate_rad_s = 0;             // constant
  std::vector<CommandSegment> schedule;  // sorted by start_s; before the first: zero
  WaypointSpec waypoints;
  HeadingSpec heading;  // heading (forward speed: vx_m_s)
};

// Throws std::invalid_argument naming the field when the spec cannot be followed.
void ValidateCommandSpec(const CommandSpec& spec);

// Produces the command for each control step. Holds the follower's progress.
class CommandSource {
 public:
  // `start` is the state at spawn: it fixes the start frame of waypoint paths.
  CommandSource(const CommandSpec& spec, const sim::RobotState& start);
  CommandSample At(double t_s, const sim::RobotState& state);
  // Waypoints: how many have been reached so far (for course completion).
  int reached() const { return reached_; }
  bool finished() const { return finished_; }

 private:
  CommandSpec spec_;
  Eigen::Vector2d origin_W_;
  double start_yaw_rad_ = 0;
  size_t next_ = 0;
  int reached_ = 0;
  bool finished_ = false;
};

}  // namespace solobench::episode

#include "harness/episode/commands.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace solobench::episode {

const std::vector<std::string>& CommandKindNames() {
  static const std::vector<std::string> names = {"constant", "schedule", "waypoints", "heading"};
  return names;
}

CommandKind ParseCommandKind(const std::string& name) {
  const auto& names = CommandKindNames();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<CommandKind>(i);
  throw std::invalid_argument("unknown command kind \"" + name +
                              "\" (allowed: constant, schedule, waypoints, heading)");
}

void ValidateCommandSpec(const CommandSpec& spec) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("commands: " + what); };
  if (spec.kind == CommandKind::kSchedule) {
    if (spec.schedule.empty()) fail("schedule needs at least one segment");
    for (size_t i = 1; i < spec.schedule.size(); ++i)
      if (!(spec.schedule[i].start_s > spec.schedule[i - 1].start_s))
        fail("schedule start_s must increase, segment " + std::to_string(i));
  }
  if (spec.kind == CommandKind::kHeading) {
    if (!std::isfinite(spec.heading.heading_rad)) fail("heading heading_rad must be finite");
    if (!(spec.heading.gain_per_s > 0)) fail("heading gain_per_s must be > 0");
    if (!(spec.heading.max_yaw_rate_rad_s > 0)) fail("heading max_yaw_rate_rad_s must be > 0");
  }
  if (spec.kind == CommandKind::kWaypoints) {
    const WaypointSpec& w = spec.waypoints;
    if (w.points_m.empty()) fail("waypoints needs at least one point");
    if (!(w.speed_m_s >= 0)) fail("waypoints speed_m_s must be >= 0");
    if (!(w.max_yaw_rate_rad_s > 0)) fail("waypoints max_yaw_rate_rad_s must be > 0");
    if (!(w.reach_radius_m > 0)) fail("waypoints reach_radius_m must be > 0");
  }
}

namespace {

double Yaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

double WrapPi(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

CommandSource::CommandSource(const CommandSpec& spec, const sim::RobotState& start)
    : spec_(spec), origin_W_(start.p_WR.head<2>()), start_yaw_rad_(Yaw(start.q_WR)) {
  ValidateCommandSpec(spec_);
}

CommandSample CommandSource::At(double t_s, const sim::RobotState& state) {
  switch (spec_.kind) {
    case CommandKind::kConstant:
      return {spec_.vx_m_s, spec_.yaw_rate_rad_s};
    case CommandKind::kSchedule: {
      CommandSample c;
      for (const auto& seg : spec_.schedule)
        if (t_s + 1e-9 >= seg.start_s) c = {seg.vx_m_s, seg.yaw_rate_rad_s};
      return c;
    }
    case CommandKind::kHeading: {
      const HeadingSpec& h = spec_.heading;
      const double err = WrapPi(start_yaw_rad_ + h.heading_rad - Yaw(state.q_WR));
      return {spec_.vx_m_s,
              std::clamp(h.gain_per_s * err, -h.max_yaw_rate_rad_s, h.max_yaw_rate_rad_s)};
    }
    case CommandKind::kWaypoints:
      break;
  }
  const WaypointSpec& w = spec_.waypoints;
  const Eigen::Rotation2Dd R_WS(start_yaw_rad_);
  const Eigen::Vector2d p = state.p_WR.head<2>();
  // advance past every waypoint already within reach (several may be close together)
  while (!finished_) {
    const Eigen::Vector2d target = origin_W_ + R_WS * w.points_m[next_];
    if ((target - p).norm() > w.reach_radius_m) break;
    ++reached_;
    if (++next_ == w.points_m.size()) {
      if (w.loop) {
        next_ = 0;
      } else {
        finished_ = true;
      }
    }
  }
  if (finished_) return {0.0, 0.0};
  // pure pursuit on heading: turn towards the target, slow down while facing away from it
  const Eigen::Vector2d d = origin_W_ + R_WS * w.points_m[next_] - p;
  const double err = WrapPi(std::atan2(d.y(), d.x()) - Yaw(state.q_WR));
  const double yaw_rate =
      std::clamp(w.yaw_gain_per_s * err, -w.max_yaw_rate_rad_s, w.max_yaw_rate_rad_s);
  const double vx = w.speed_m_s * std::max(0.0, std::cos(err));
  return {vx, yaw_rate};
}

}  // namespace solobench::episode

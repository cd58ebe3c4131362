#include "harness/sim/termination.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace solobench::sim {

namespace {

std::string Format(const char* fmt, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

bool AllFinite(const Eigen::VectorXd& v) { return v.allFinite(); }

}  // namespace

Termination CheckTermination(const TerminationSpec& spec, const World& world, const RobotState& s) {
  const RobotModel& model = world.model();
  Termination t;
  auto end = [&](core::EpisodeStatus st, std::string why) {
    t.status = st;
    t.reason = std::move(why);
    return t;
  };

  // divergence first: nothing else is meaningful on NaN
  if (!s.p_WR.allFinite() || !s.q_WR.coeffs().allFinite() || !s.v_WB_W.allFinite() ||
      !s.w_WB_W.allFinite())
    return end(core::EpisodeStatus::kDiverged, "non-finite base state");
  for (int j = 0; j < model.num_dofs(); ++j)
    if (!std::isfinite(s.q[j]) || !std::isfinite(s.dq[j]))
      return end(core::EpisodeStatus::kDiverged,
                 "non-finite state of joint " + model.joints[j].name);
  if (!AllFinite(s.tau)) return end(core::EpisodeStatus::kDiverged, "non-finite joint torque");
  const double speed = s.v_WB_W.norm();
  if (speed > spec.max_base_speed_m_s)
    return end(core::EpisodeStatus::kDiverged,
               Format("base speed %.3g m/s > %.3g m/s", speed, spec.max_base_speed_m_s));
  for (int j = 0; j < model.num_dofs(); ++j)
    if (std::abs(s.dq[j]) > spec.max_joint_speed_rad_s)
      return end(core::EpisodeStatus::kDiverged,
                 model.joints[j].name +
                     Format(" speed %.3g rad/s > %.3g rad/s", s.dq[j], spec.max_joint_speed_rad_s));

  if (spec.on_contact) {
    const std::vector<LinkContact>& contacts = s.link_contacts;
    const auto set = model.termination_sets.find(spec.contacts);
    if (set == model.termination_sets.end())  // the plan refuses it before any episode
      throw std::invalid_argument(model.spec.name + " has no termination-contact set \"" +
                                  spec.contacts + "\"");
    for (int link : set->second) {
      const double f = contacts[link].force_W.norm();
      if (contacts[link].in_contact && f > spec.contact_force_N)
        return end(core::EpisodeStatus::kFell,
                   model.links[link].name + Format(" ground contact %.3g N", f));
    }
  }
  if (spec.min_base_height_m > 0) {
    const double ground = world.terrain().HeightAt(s.p_WR.x(), s.p_WR.y());
    const double h = s.p_WR.z() - ground;
    if (h < spec.min_base_height_m)
      return end(core::EpisodeStatus::kFell,
                 Format("base height %.3g m < %.3g m", h, spec.min_base_height_m));
  }
  const Eigen::Vector3d rpy = s.RollPitchYaw();
  if (spec.max_roll_rad > 0 && std::abs(rpy.x()) > spec.max_roll_rad)
    return end(core::EpisodeStatus::kFell,
               Format("|roll| %.3g rad > %.3g rad", std::abs(rpy.x()), spec.max_roll_rad));
  if (spec.max_pitch_rad > 0 && std::abs(rpy.y()) > spec.max_pitch_rad)
    return end(core::EpisodeStatus::kFell,
               Format("|pitch| %.3g rad > %.3g rad", std::abs(rpy.y()), spec.max_pitch_rad));
  return t;
}

}  // namespace solobench::sim

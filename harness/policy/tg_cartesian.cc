// The tg policy's cartesian foot space: foot paths in each leg's hip frame, solved to joint
// angles (the path shapes and their reasons are in tg_policy.h).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "harness/policy/tg_policy.h"

namespace solobench::policy {

Eigen::Vector3d TgPolicy::FootTarget(int k, double ph, const Eigen::Vector2d& d,
                                     double lift_m) const {
  const double pi = std::numbers::pi;
  const double duty = std::clamp(p_.shape.duty_factor, 0.05, 0.95);
  Eigen::Vector3d p = foot_default_H_[k];
  p.z() += p_.tg.crouch_m;
  if (ph < duty) {
    const double s = ph / duty;  // constant speed: a planted foot slides nowhere
    p.head<2>() += d * (0.5 - s);
  } else {
    const double s = (ph - duty) / (1 - duty);
    const double c = s - std::sin(2 * pi * s) / (2 * pi);  // cycloid: 0 → 1, still at both ends
    p.head<2>() += d * (c - 0.5);
    p.z() += lift_m * std::sin(pi * s);
  }
  return p;
}

Eigen::VectorXd TgPolicy::CartesianOffsets(double phase, const episode::CommandSample& command,
                                           const Eigen::Vector4d& mod, std::array<bool, 4>* swing,
                                           std::array<double, 4>* progress, double speed_extra,
                                           double w, double amplitude, const HipTilt* tilt) const {
  const double pi = std::numbers::pi;
  const double duty = std::clamp(p_.shape.duty_factor, 0.05, 0.95);
  const double f = std::max(0.2, p_.tg.frequency_hz + mod[0] * p_.modulation.frequency_hz);
  const double t_stance = duty / f;
  const double v = command.vx_m_s + speed_extra;
  const double step = p_.tg.step_m + mod[1] * p_.modulation.step_m;
  const double lift = std::max(0.0, p_.tg.lift_m + mod[2] * p_.modulation.lift_m);
  const double turn = p_.tg.turn_gain * w;
  Eigen::VectorXd q = default_q_;
  for (int k = 0; k < 4; ++k) {
    double ph = phase - p_.shape.LagOf(k, legs_[k].left, command.yaw_rate_rad_s);
    ph -= std::floor(ph);
    // The displacement of a foot planted while the body moves at v and turns at w.
    const Eigen::Vector2d r = foot_default_R_[k].head<2>();
    Eigen::Vector2d d(p_.tg.step_gain * t_stance * (v - turn * r.y()) + step,
                      p_.tg.step_gain * t_stance * turn * r.x());
    d.x() += (legs_[k].left ? -1.0 : 1.0) * mod[3] * p_.modulation.turn_m;
    Eigen::Vector3d target = FootTarget(k, ph, amplitude * d, amplitude * lift);
    const bool sw = ph >= duty;
    if (tilt && !sw) target.z() += p_.tg.level_gain * tilt->rise_m[k];
    chains_[k].Solve(target, &q);
    if (legs_[k].haa < 0) {
      // No HAA: the planted-foot path cannot turn the robot (its front and hind feet would have
      // to move sideways), so the joint-space stride split is added, which turns it by letting
      // the feet slide (tg_policy.h).
      const double a = amplitude * p_.tg.turn_per_radps * w * (legs_[k].left ? -1.0 : 1.0);
      q[legs_[k].hfe] +=
          sw ? a * std::cos(pi * (ph - duty) / (1 - duty)) : -a * std::cos(pi * ph / duty);
    }
    if (swing) (*swing)[k] = sw;
    if (progress) (*progress)[k] = sw ? (ph - duty) / (1 - duty) : 0.0;
  }
  Eigen::VectorXd off = q - default_q_;
  if (waist_ >= 0)
    off[waist_] = p_.tg.waist_twist_per_radps * w + p_.tg.waist_rad * std::sin(2 * pi * phase);
  return off;
}

}  // namespace solobench::policy

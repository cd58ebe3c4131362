#include "harness/policy/tg_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace solobench::policy {

namespace {

constexpr std::array<const char*, 4> kLegNames = {"FL", "FR", "HL", "HR"};

double Clip(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

}  // namespace

const char* ToString(Gait gait) {
  switch (gait) {
    case Gait::kTrot:
      return "trot";
    case Gait::kLeap:
      return "leap";
    case Gait::kCrawl:
      return "crawl";
  }
  return "trot";
}

Gait ParseGait(const std::string& name) {
  if (name == "trot") return Gait::kTrot;
  if (name == "leap") return Gait::kLeap;
  if (name == "crawl") return Gait::kCrawl;
  throw std::invalid_argument("unknown gait '" + name + "' (allowed: trot, leap, crawl)");
}

const char* ToString(FootSpace space) {
  return space == FootSpace::kCartesian ? "cartesian" : "joint";
}

FootSpace ParseFootSpace(const std::string& name) {
  if (name == "joint") return FootSpace::kJoint;
  if (name == "cartesian") return FootSpace::kCartesian;
  throw std::invalid_argument("unknown foot space '" + name + "' (allowed: joint, cartesian)");
}

GaitShape GaitShapeFor(Gait gait) {
  switch (gait) {
    case Gait::kTrot:
      return {{0.0, 0.5, 0.5, 0.0}, 0.6};
    case Gait::kLeap:
      return {{0.0, 0.0, 0.5, 0.5}, 0.6};
    case Gait::kCrawl:
      return {{0.0, 0.5, 0.75, 0.25}, 0.75};  // FL, HR, FR, HL: lateral sequence
  }
  return {};
}

double GaitShape::LagOf(int k, bool left, double yaw_rate_rad_s) const {
  // Positive yaw turns left, so the left legs are the inner ones.
  const bool inner = left ? yaw_rate_rad_s > 0 : yaw_rate_rad_s < 0;
  if (!inner) return phase_offset[k];
  return phase_offset[k] + turn_phase_shift[k < 2 ? 0 : 1] * std::abs(yaw_rate_rad_s);
}

std::vector<std::array<int, 2>> InPhasePairs(Gait gait) {
  switch (gait) {
    case Gait::kTrot:
      return {{0, 3}, {1, 2}};
    case Gait::kLeap:
      return {{0, 1}, {2, 3}};
    case Gait::kCrawl:
      return {};
  }
  return {};
}

TgPolicyParams DefaultTgParams(const sim::RobotModel& model, Gait gait, FootSpace space) {
  TgPolicyParams p;
  p.tg.foot_space = space;
  p.robot = model.spec.name;
  p.gait = gait;
  for (const auto& j : model.joints) p.joint_order.push_back(j.name);
  p.shape = GaitShapeFor(gait);
  // Loop gains and the turn split from open-loop trials of the TG alone (zero feedback) on solo9
  // trot under Table I: mean yaw rate within 0.1 rad/s of −0.4; odometry read 0.6 m/s while
  // the base made 0.5.
  p.tg.turn_per_radps = 0.4;
  p.tg.heading_gain = 1.0;
  p.tg.speed_kp = 0.1;
  p.tg.speed_ki = 0.3;
  p.tg.odometry_scale = 0.85;
  if (gait == Gait::kCrawl) {
    // A 1.2 Hz crawl could not reach 0.6 m/s (0.07 m/s in open-loop trials on solo9 under
    // Table I, the speed loop saturated); at 2 Hz with a higher swing it made 0.35 m/s.
    p.tg.frequency_hz = 2.0;
    p.tg.crouch_rad = 0.2;
    p.tg.lift_rad = 0.5;
    p.tg.stride_per_mps = 0.35;
  } else if (gait == Gait::kLeap) {
    p.tg.frequency_hz = 2.5;
  }
  if (space == FootSpace::kCartesian) {
    // From open-loop trials (zero feedback, 16 episodes under Table I, 0.6 m/s and −0.4 rad/s):
    // the speed loop adds m/s to the command, its gains per m/s of estimated error; with the
    // feet planted the odometry reads low (solo12 trot made 0.63 m/s at scale 1.1, 0.80 at 0.9);
    // a 2 Hz crawl needs 0.23 m strides for 0.6 m/s, at 2.5 Hz it kept all 16 up and was
    // recognised as a walk in 12. Legs without HAA cannot follow the planted-foot turn (twice
    // its split still left solo9 trot 0.22 rad/s short); the joint-space split turns them by
    // letting the feet slide, and a sliding trot rolls over onto one foot. The trot policies
    // trained with 0.3 rad per rad/s, rerun with the split alone changed (100 held-out turning
    // episodes each at 0.3 / 0.2 / 0.15 / 0.1 / 0): solo8 survived 87 / 95 / 99 / 99 / 100 % with
    // yaw-rate errors 0.045 / 0.054 / 0.054 / 0.081 / 0.206 rad/s; solo9 88 / 100 / 100 / 100 /
    // 100 % with 0.038 / 0.043 / 0.048 / 0.072 / 0.312. The heading loop makes up the rest.
    p.tg.speed_kp = 0.5;
    p.tg.speed_ki = 1.0;
    p.tg.odometry_scale = 1.15;
    p.tg.lift_m = 0.05;
    p.tg.turn_gain = 1.0;
    const bool has_haa = model.JointIndex("FL_HAA") >= 0;
    if (!has_haa) p.tg.turn_per_radps = 0.15;
    if (gait == Gait::kCrawl) {
      p.tg.frequency_hz = 2.5;
      p.tg.crouch_m = 0.04;
    }
    // Levelling (tg_policy.h) helped solo12's trot; the same trials cost the crawl survival
    // (100 → 88 % at 0.25), the leap fell either way, and on solo8 and solo9, whose trot turns
    // by letting its feet slide, it cost survival too (solo9 trot 81 → 62 %).
    p.tg.level_gain = gait == Gait::kTrot && has_haa ? 0.25 : 0.0;
  }
  const int n = model.num_dofs();
  const int in = ActorObsDim(n) + kPhaseFeatures;
  p.feedback = Eigen::MatrixXd::Zero(n + kNumModulations, in);
  p.obs_mean = Eigen::VectorXd::Zero(in);
  p.obs_std = Eigen::VectorXd::Ones(in);
  return p;
}

Eigen::VectorXd FeedbackOutputs(const TgPolicyParams& p, const Eigen::VectorXd& input) {
  const int in = p.num_inputs();
  if (input.size() != in)
    throw std::invalid_argument("tg policy: the feedback takes " + std::to_string(in) +
                                " inputs, got " + std::to_string(input.size()));
  Eigen::VectorXd z(in);
  for (int i = 0; i < in; ++i)
    z[i] = Clip((input[i] - p.obs_mean[i]) / std::max(p.obs_std[i], 1e-8), -5.0, 5.0);
  Eigen::VectorXd u = p.feedback * z;
  if (p.feedback_bias.size() != 0) u += p.feedback_bias;
  return u;
}

double HeadingOf(const Eigen::Quaterniond& q_WR) {
  const Eigen::Vector3d x = q_WR * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

TgPolicy::TgPolicy(TgPolicyParams params, const sim::RobotModel& model) : p_(std::move(params)) {
  n_ = model.num_dofs();
  if (p_.robot != model.spec.name)
    throw std::invalid_argument("tg policy for robot " + p_.robot + ", not " + model.spec.name);
  std::vector<std::string> order;
  for (const auto& j : model.joints) order.push_back(j.name);
  if (p_.joint_order != order)
    throw std::invalid_argument("tg policy: joint_order differs from robot " + model.spec.name);
  if (p_.num_outputs() != n_ + kNumModulations ||
      p_.num_inputs() != ActorObsDim(n_) + kPhaseFeatures)
    throw std::invalid_argument("tg policy: feedback matrix must be " +
                                std::to_string(n_ + kNumModulations) + " × " +
                                std::to_string(ActorObsDim(n_) + kPhaseFeatures));
  if (p_.feedback_bias.size() != 0 && p_.feedback_bias.size() != p_.num_outputs())
    throw std::invalid_argument("tg policy: feedback bias must have " +
                                std::to_string(p_.num_outputs()) + " values");
  default_q_.resize(n_);
  for (int i = 0; i < n_; ++i) default_q_[i] = model.joints[i].default_rad;
  waist_ = model.JointIndex("waist");
  for (int k = 0; k < 4; ++k) {
    const std::string leg = kLegNames[k];
    legs_[k].haa = model.JointIndex(leg + "_HAA");
    legs_[k].hfe = model.JointIndex(leg + "_HFE");
    legs_[k].kfe = model.JointIndex(leg + "_KFE");
    legs_[k].left = leg[1] == 'L';
    if (legs_[k].hfe < 0 || legs_[k].kfe < 0)
      throw std::invalid_argument("tg policy: robot lacks " + leg + "_HFE / " + leg + "_KFE");
    legs_[k].knee_sign = default_q_[legs_[k].kfe] >= 0 ? 1.0 : -1.0;
    int foot = model.LinkIndex(leg + "_FOOT");
    for (size_t f = 0; f < model.spec.feet.size() && foot < 0; ++f)
      if (model.spec.feet[f].link.rfind(leg, 0) == 0) foot = model.foot_links[f];
    if (foot < 0) throw std::invalid_argument("tg policy: robot lacks a foot for " + leg);
    std::vector<int> joints;
    for (int j : {legs_[k].haa, legs_[k].hfe, legs_[k].kfe})
      if (j >= 0) joints.push_back(j);
    chains_[k] = LegChain(model, foot, joints);
    foot_default_H_[k] = chains_[k].FootInHip(default_q_);
    foot_default_R_[k] = chains_[k].HipInRoot() + foot_default_H_[k];
  }
}

double TgPolicy::OdometrySpeed(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                               const std::array<bool, 4>& stance) const {
  // Foot velocity relative to the root by a forward difference of the kinematics along dq;
  // a planted foot moves backwards under the root as fast as the root moves forwards.
  constexpr double kEps = 1e-3;  // s
  const Eigen::VectorXd q1 = q + kEps * dq;
  double sum = 0;
  int count = 0;
  for (int k = 0; k < 4; ++k) {
    if (!stance[k]) continue;
    sum -= (chains_[k].FootInRoot(q1).x() - chains_[k].FootInRoot(q).x()) / kEps;
    ++count;
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

std::unique_ptr<episode::PolicyState> TgPolicy::NewEpisode() const {
  auto s = std::make_unique<TgState>();
  s->prev_target = default_q_;
  return s;
}

Eigen::VectorXd TgPolicy::TgOffsets(double phase, const episode::CommandSample& command,
                                    const Eigen::Vector4d& mod, std::array<bool, 4>* swing,
                                    std::array<double, 4>* progress, double speed_extra,
                                    double turn_signal_rad_s, double amplitude,
                                    const HipTilt* tilt) const {
  const double w = std::isnan(turn_signal_rad_s) ? command.yaw_rate_rad_s : turn_signal_rad_s;
  if (p_.tg.foot_space == FootSpace::kCartesian)
    return CartesianOffsets(phase, command, mod, swing, progress, speed_extra, w, amplitude, tilt);
  Eigen::VectorXd off = Eigen::VectorXd::Zero(n_);
  const double pi = std::numbers::pi;
  const double duty = Clip(p_.shape.duty_factor, 0.05, 0.95);
  const double stride = p_.tg.stride_rad + p_.tg.stride_per_mps * command.vx_m_s +
                        p_.tg.stride_per_turn_radps * std::abs(command.yaw_rate_rad_s) +
                        mod[1] * p_.modulation.stride_rad + speed_extra;
  const double turn = p_.tg.turn_per_radps * w + mod[3] * p_.modulation.turn_rad;
  const double lift = std::max(0.0, p_.tg.lift_rad + mod[2] * p_.modulation.lift_rad);
  for (int k = 0; k < 4; ++k) {
    const Leg& leg = legs_[k];
    double ph = phase - p_.shape.LagOf(k, leg.left, command.yaw_rate_rad_s);
    ph -= std::floor(ph);
    // Positive yaw (turn left): right legs take longer strides.
    const double a = stride + (leg.left ? -turn : turn);
    double hfe = 0, bend = p_.tg.crouch_rad;
    bool sw = false;
    double s = 0;
    if (ph < duty) {
      hfe = -a * std::cos(pi * ph / duty);
    } else {
      sw = true;
      s = (ph - duty) / (1 - duty);
      hfe = a * std::cos(pi * s);
      bend += lift * std::sin(pi * s);
    }
    // Bend the knee further (its default sign) and let the hip follow by half.
    off[leg.hfe] += hfe - leg.knee_sign * 0.5 * bend;
    off[leg.kfe] += leg.knee_sign * bend;
    if (!sw && p_.tg.stance_hold > 0) HoldStanceHeight(k, hfe, &off);
    if (swing) (*swing)[k] = sw;
    if (progress) (*progress)[k] = s;
  }
  if (waist_ >= 0)
    off[waist_] += p_.tg.waist_twist_per_radps * w + p_.tg.waist_rad * std::sin(2 * pi * phase);
  return off;
}

void TgPolicy::HoldStanceHeight(int k, double hfe, Eigen::VectorXd* off) const {
  const Leg& leg = legs_[k];
  Eigen::VectorXd q = default_q_ + *off;
  Eigen::VectorXd mid = q;
  mid[leg.hfe] -= hfe;  // the same knee at mid-stance (no sweep)
  Eigen::Vector3d target = chains_[k].FootInHip(q);
  target.z() += p_.tg.stance_hold * (chains_[k].FootInHip(mid).z() - target.z());
  chains_[k].Solve(target, &q);
  for (int j : {leg.haa, leg.hfe, leg.kfe})
    if (j >= 0) (*off)[j] = q[j] - default_q_[j];
}

void TgPolicy::Act(episode::PolicyState& state, const sim::RobotState& observed,
                   const episode::CommandSample& command,
                   std::vector<sim::JointCommand>* out) const {
  auto& s = static_cast<TgState&>(state);
  const double pi = std::numbers::pi;
  // Actor observation, then the TG phase.
  const int in = p_.num_inputs();
  Eigen::VectorXd x(in);
  x.segment<4>(0) = observed.QuaternionXyzw();
  x[4] = command.vx_m_s;
  x[5] = command.yaw_rate_rad_s;
  x.segment(6, n_) = observed.q - default_q_;
  x.segment(6 + n_, n_) = observed.dq;
  x.segment(6 + 2 * n_, n_) = s.prev_target - default_q_;
  x[in - 2] = std::sin(2 * pi * s.phase);
  x[in - 1] = std::cos(2 * pi * s.phase);
  s.last_input = x;
  const Eigen::VectorXd u = FeedbackOutputs(p_, x);
  Eigen::Vector4d mod;
  for (int m = 0; m < kNumModulations; ++m) mod[m] = Clip(u[n_ + m], -1.0, 1.0);

  // Advance the phase over the time since the last step (none on the first).
  const double dt = s.started ? std::max(0.0, observed.t_s - s.last_t_s) : 0.0;
  const double heading = HeadingOf(observed.q_WR);
  if (!s.started) s.heading_target_rad = heading;
  s.started = true;
  s.elapsed_s += dt;
  s.last_t_s = observed.t_s;

  // Heading loop: integrate the command, never let the target run away from the base.
  s.heading_target_rad += command.yaw_rate_rad_s * dt;
  double e_heading = std::remainder(s.heading_target_rad - heading, 2 * pi);
  e_heading = Clip(e_heading, -kMaxHeadingErrorRad, kMaxHeadingErrorRad);
  s.heading_target_rad = heading + e_heading;

  // Speed loop on leg odometry over the feet the TG had in stance.
  std::array<bool, 4> stance;
  for (int k = 0; k < 4; ++k) stance[k] = !s.swing[k];
  const double v_odo = OdometrySpeed(observed.q, observed.dq, stance);
  if (std::isfinite(v_odo) && dt > 0)
    s.speed_estimate_m_s +=
        dt / (kSpeedFilterS + dt) * (p_.tg.odometry_scale * v_odo - s.speed_estimate_m_s);
  const double e_speed = command.vx_m_s - s.speed_estimate_m_s;
  const double max_integral =
      p_.tg.foot_space == FootSpace::kCartesian ? kMaxSpeedIntegralMps : kMaxSpeedIntegralRad;
  s.speed_integral_rad =
      Clip(s.speed_integral_rad + p_.tg.speed_ki * e_speed * dt, -max_integral, max_integral);
  const double f = std::max(0.2, p_.tg.frequency_hz + mod[0] * p_.modulation.frequency_hz);
  s.phase += f * dt;
  s.phase -= std::floor(s.phase);

  const double speed_extra = p_.tg.speed_kp * e_speed + s.speed_integral_rad;
  const double w = command.yaw_rate_rad_s + p_.tg.heading_gain * e_heading;
  const double amplitude = std::min(1.0, s.elapsed_s / kStartRampS);
  // Levelling: how far the tilt has raised each leg over an upright base (yaw does not enter
  // the rotation's z row).
  HipTilt tilt;
  if (p_.tg.foot_space == FootSpace::kCartesian) {
    const Eigen::RowVector3d z_row = observed.q_WR.toRotationMatrix().row(2);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& r = foot_default_R_[k];
      tilt.rise_m[k] = z_row.dot(r) - r.z();
    }
  }
  const Eigen::VectorXd tg = TgOffsets(s.phase, command, mod, &s.swing, &s.swing_progress,
                                       speed_extra, w, amplitude, &tilt);
  // Cartesian paths also give the joints their velocity (a finite difference along the phase),
  // so the PD's damping does not drag the swing foot behind its path and land it late.
  Eigen::VectorXd dq_target = Eigen::VectorXd::Zero(n_);
  if (p_.tg.foot_space == FootSpace::kCartesian) {
    constexpr double kDt = 1e-3;  // s
    dq_target = (TgOffsets(s.phase + f * kDt, command, mod, nullptr, nullptr, speed_extra, w,
                           amplitude, &tilt) -
                 tg) /
                kDt;
  }
  out->resize(n_);
  for (int i = 0; i < n_; ++i) {
    const double q = default_q_[i] + tg[i] + p_.feedback_scale_rad * Clip(u[i], -1.0, 1.0);
    (*out)[i] = {q, dq_target[i], p_.kp_Nm_per_rad, p_.kd_Nm_s_per_rad, 0.0};
    s.prev_target[i] = q;
  }
}

void RegisterTgBackend() {
  episode::RegisterPolicyBackend(
      "tg", [](const episode::PolicySpec& spec, const sim::RobotModel& model) {
        if (spec.file.empty()) throw std::invalid_argument("tg policy: 'file' is required");
        return std::make_unique<TgPolicy>(LoadTgPolicy(spec.file), model);
      });
}

}  // namespace solobench::policy

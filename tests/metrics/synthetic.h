// Synthetic trajectories for the metric tests: motions with known answers, built sample by
// sample in the tests themselves (no simulator).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>

#include "metrics/trajectory.h"

namespace solobench::metrics::synthetic {

inline constexpr double kDt_s = 0.02;  // the harness's control step

// A survived episode sampled every dt_s from 0 to duration_s: base at rest 0.25 m up, four
// feet planted at rest, eight joints at rest; fill then sets what a test needs at each sample.
inline Trajectory MakeTrajectory(double duration_s,
                                 const std::function<void(TrajectorySample&)>& fill = {},
                                 double dt_s = kDt_s) {
  Trajectory traj;
  traj.control_dt_s = dt_s;
  traj.duration_s = duration_s;
  traj.mass_kg = 2.5;
  traj.foot_names = {"FL", "FR", "HL", "HR"};
  traj.status = core::EpisodeStatus::kSurvived;
  traj.reason = "time limit";
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i <= steps; ++i) {
    TrajectorySample s;
    s.t_s = i * dt_s;  // rounded: 0.02 has no exact binary form
    s.p_WR = Eigen::Vector3d(0, 0, 0.25);
    s.q = s.dq = s.tau = Eigen::VectorXd::Zero(8);
    s.foot_contact.assign(4, true);
    s.p_WF.assign(4, Eigen::Vector3d::Zero());
    s.v_WF_W.assign(4, Eigen::Vector3d::Zero());
    if (fill) fill(s);
    traj.samples.push_back(s);
  }
  traj.end_time_s = traj.samples.back().t_s;
  return traj;
}

// The base on a circle about center_W, heading along the path, at speed_m_s and a constant
// yaw rate (negative: clockwise); the radius is speed / |yaw rate|. Commands match the motion.
inline void OnCircle(TrajectorySample& s, double speed_m_s, double yaw_rate_rad_s,
                     const Eigen::Vector2d& center_W = Eigen::Vector2d::Zero()) {
  const double yaw = yaw_rate_rad_s * s.t_s;
  const double signed_radius = speed_m_s / yaw_rate_rad_s;
  s.p_WR.head<2>() = center_W + signed_radius * Eigen::Vector2d(std::sin(yaw), -std::cos(yaw));
  s.q_WR = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  s.v_WB_W = speed_m_s * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
  s.w_WB_W = Eigen::Vector3d(0, 0, yaw_rate_rad_s);
  s.cmd_vx_m_s = speed_m_s;
  s.cmd_yaw_rate_rad_s = yaw_rate_rad_s;
}

// Sets the heading to yaw_rad (about world z) and ω_z to yaw_rate_rad_s, leaving the rest.
inline void Heading(TrajectorySample& s, double yaw_rad, double yaw_rate_rad_s) {
  s.q_WR = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  s.w_WB_W.z() = yaw_rate_rad_s;
}

// Drives working at a constant power_w since t = 0: drive_work_j = P·t, and the first joint
// carries τ = P at q̇ = 1, as a sample of such a motion would show.
inline void ConstantPower(TrajectorySample& s, double power_w) {
  s.drive_work_j = power_w * s.t_s;
  s.tau(0) = power_w;
  s.dq(0) = 1.0;
}

// Periodic contacts: foot k (FL, FR, HL, HR) lands at phase offset[k] of each period and stays
// down for duty[k] of it.
inline void Gait(TrajectorySample& s, double period_s, const std::array<double, 4>& duty,
                 const std::array<double, 4>& offset) {
  for (int k = 0; k < 4; ++k) {
    const double phase = s.t_s / period_s - offset[k] + 1e-9;  // 1e-9: grid rounding
    s.foot_contact[k] = phase - std::floor(phase) < duty[k];
  }
}

}  // namespace solobench::metrics::synthetic

// Trajectory: what an episode records, one sample per control step, for metrics and plots.
//
// Metrics are pure functions of a Trajectory; nothing here refers to Bullet, so metrics can be
// tested on synthetic trajectories with known answers. Frames: W world (z up), R root link
// (solo9: front base); base velocities are those of the root body's COM. SI units.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "harness/core/status.h"

namespace solobench::metrics {

struct TrajectorySample {
  double t_s = 0;                                            // simulated time
  Eigen::Vector3d p_WR = Eigen::Vector3d::Zero();            // root position, m
  Eigen::Quaterniond q_WR = Eigen::Quaterniond::Identity();  // root orientation
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();          // base linear velocity, world, m/s
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();          // base angular velocity, world, rad/s
  Eigen::VectorXd q, dq, tau;  // joints in joint order: rad, rad/s, drive torque N·m
  // The drives' work since the episode began, Σ|τ·Δq| summed at the physics rate, J; energy
  // metrics take differences of it, so work between control steps is not lost.
  double drive_work_j = 0;
  std::vector<bool> foot_contact;       // per foot (FL, FR, HL, HR)
  std::vector<Eigen::Vector3d> p_WF;    // foot centres, m
  std::vector<Eigen::Vector3d> v_WF_W;  // foot centre velocities, m/s
  double cmd_vx_m_s = 0;                // commanded forward speed (base heading frame)
  double cmd_yaw_rate_rad_s = 0;        // commanded yaw rate
};

struct Trajectory {
  double control_dt_s = 0.02;             // spacing of the samples
  double duration_s = 0;                  // the episode's time limit
  double mass_kg = 0;                     // simulated total mass (cost of transport)
  std::vector<std::string> joint_names;   // joint order
  int waist_joint = -1;                   // index of solo9's waist in joint order, -1 if none
  std::vector<std::string> foot_names;    // "FL", "FR", "HL", "HR"
  std::vector<TrajectorySample> samples;  // samples[0] at t = 0, then one per control step
  core::EpisodeStatus status = core::EpisodeStatus::kRunning;  // how it ended
  std::string reason;     // the rule that ended it, or the error message
  double end_time_s = 0;  // time of the last sample
};

}  // namespace solobench::metrics

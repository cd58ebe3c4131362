// RobotState: everything a policy or a metric may observe at one instant.
//
// Frames: W world, R root link (solo9: front base). Base velocities are those of the root
// body's COM (see world.h). "Projected gravity" is the unit gravity direction in R, as
// legged_gym's projected_gravity. Quaternions are stored as Eigen's; legged_gym's (x, y, z, w)
// order is produced by QuaternionXyzw().
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "harness/sim/world.h"

namespace solobench::sim {

struct RobotState {
  double t_s = 0;                                            // simulated time
  Eigen::Vector3d p_WR = Eigen::Vector3d::Zero();            // root link origin, m
  Eigen::Quaterniond q_WR = Eigen::Quaterniond::Identity();  // root link orientation
  // q_WR's sign as the simulator carries it: +1 or -1 so that q_WR_sign · q_WR is the
  // quaternion Bullet integrates (World::q_WR_integrated), which is continuous in time. q_WR
  // itself is rebuilt from the rotation matrix and may flip sign mid-turn (e.g. between yaw
  // -119.9 and -120.1 degrees); the rotation, and every number computed from it, is the same.
  double q_WR_sign = 1;
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();  // base linear velocity, world, m/s
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();  // base angular velocity, world, rad/s
  Eigen::Vector3d v_WB_R = Eigen::Vector3d::Zero();  // same, in the base frame
  Eigen::Vector3d w_WB_R = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_R{0, 0, -1};  // projected gravity (unit vector in R)
  Eigen::VectorXd q, dq, tau;           // joints in joint_order: rad, rad/s, N·m (drive torque)
  double drive_work_j = 0;              // World::drive_work_j: Σ|τ·Δq| since reset, J
  std::vector<bool> foot_contact;       // per foot (FL, FR, HL, HR)
  std::vector<Eigen::Vector3d> foot_force_W;  // ground reaction per foot, N
  std::vector<Eigen::Vector3d> p_WF;          // foot centres, m
  std::vector<Eigen::Vector3d> v_WF_W;        // foot centre velocities, m/s
  std::vector<LinkContact> link_contacts;     // ground contact per model link

  // Roll, pitch, yaw (ZYX Tait-Bryan angles of R in W), rad.
  Eigen::Vector3d RollPitchYaw() const;
  // (x, y, z, w), legged_gym's and Isaac Gym's quaternion order, with q_WR's sign: what the
  // tg backend reads (its shipped policies were trained on it).
  Eigen::Vector4d QuaternionXyzw() const { return {q_WR.x(), q_WR.y(), q_WR.z(), q_WR.w()}; }
  // The same with the simulator's continuous sign (q_WR_sign · q_WR).
  Eigen::Vector4d ContinuousQuaternionXyzw() const { return q_WR_sign * QuaternionXyzw(); }
};

// Reads the full state from the world (after its last step).
RobotState Observe(const World& world);

}  // namespace solobench::sim

// Joint drive: PD around a target with the actuator's torque and velocity limits.
//
// Evaluated at the physics rate (1 kHz by default) so that a 50 Hz policy sees the same
// low-level loop as legged_gym's decimated PD.
#pragma once

#include <limits>

#include "robots/robot_spec.h"

namespace solobench::sim {

// What the controller asks of one joint for the coming physics steps.
struct JointCommand {
  double q_target_rad = 0;     // position target
  double dq_target_rad_s = 0;  // velocity target
  double kp_Nm_per_rad = 0;    // stiffness
  double kd_Nm_s_per_rad = 0;  // damping gain on the velocity error
  double tau_ff_Nm = 0;        // feed-forward torque added before limits
  // A lower clip than the motors' (the one a policy was trained with), N·m; the motors'
  // TorqueLimit() still holds when this is higher.
  double torque_limit_Nm = std::numeric_limits<double>::infinity();
  bool velocity_cutoff = true;  // false: no velocity-limit cutoff (legged_gym has none)
};

// Drive torque for joint state (q, dq), N·m, before passive damping and friction:
//   tau = kp (q* − q) + kd (dq* − dq) + tau_ff, clipped to ±min(TorqueLimit(), torque_limit_Nm);
// with velocity_cutoff, a motor at or past its velocity limit gives no torque that would drive
// it faster.
double DriveTorque(const robots::ActuatorSpec& actuator, const JointCommand& cmd, double q,
                   double dq);

// Viscous damping torque, N·m (opposes dq).
inline double DampingTorque(const robots::ActuatorSpec& a, double dq) {
  return -a.damping_Nm_s_per_rad * dq;
}

}  // namespace solobench::sim

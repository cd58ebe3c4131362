#include "harness/sim/actuator.h"

#include <algorithm>
#include <cmath>

namespace solobench::sim {

double DriveTorque(const robots::ActuatorSpec& actuator, const JointCommand& cmd, double q,
                   double dq) {
  const double limit = std::min(actuator.TorqueLimit(), cmd.torque_limit_Nm);
  double tau = cmd.kp_Nm_per_rad * (cmd.q_target_rad - q) +
               cmd.kd_Nm_s_per_rad * (cmd.dq_target_rad_s - dq) + cmd.tau_ff_Nm;
  tau = std::clamp(tau, -limit, limit);
  // past the velocity limit the back-EMF leaves no voltage to push harder in that direction;
  // braking torque is still available
  const double vmax = actuator.velocity_limit_rad_s;
  if (cmd.velocity_cutoff && vmax > 0 && std::abs(dq) >= vmax && tau * dq > 0) tau = 0;
  return tau;
}

}  // namespace solobench::sim

// Robot poses for tests: a robot's default joint angles as one vector, in joint order (rad).
#pragma once

#include <Eigen/Core>

#include "harness/sim/robot_model.h"

namespace solobench::testing {

inline Eigen::VectorXd DefaultPose(const sim::RobotModel& m) {
  Eigen::VectorXd q(m.num_dofs());
  for (int i = 0; i < m.num_dofs(); ++i) q[i] = m.joints[i].default_rad;
  return q;
}

}  // namespace solobench::testing

#include "harness/sim/observation.h"

#include <algorithm>
#include <cmath>

namespace solobench::sim {

Eigen::Vector3d RobotState::RollPitchYaw() const {
  const Eigen::Matrix3d R = q_WR.toRotationMatrix();
  // ZYX convention, written out so the pitch singularity behaves predictably
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

RobotState Observe(const World& world) {
  const RobotModel& model = world.model();
  RobotState s;
  s.t_s = world.time_s();
  const Eigen::Isometry3d X_WR = world.X_WR();
  s.p_WR = X_WR.translation();
  s.q_WR = Eigen::Quaterniond(X_WR.linear()).normalized();
  // Only the sign is taken from the integrated quaternion, so q_WR's bits (and the rotation
  // every metric reads) stay those of the rotation matrix.
  s.q_WR_sign = s.q_WR.coeffs().dot(world.q_WR_integrated().coeffs()) < 0 ? -1.0 : 1.0;
  s.v_WB_W = world.v_WB_W();
  s.w_WB_W = world.w_WB_W();
  const Eigen::Matrix3d R_RW = X_WR.linear().transpose();
  s.v_WB_R = R_RW * s.v_WB_W;
  s.w_WB_R = R_RW * s.w_WB_W;
  s.gravity_R = R_RW * Eigen::Vector3d(0, 0, -1);
  s.q = world.q();
  s.dq = world.dq();
  s.tau = world.tau();
  s.drive_work_j = world.drive_work_j();

  const std::vector<Eigen::Isometry3d> X_WL = world.LinkPoses();
  s.link_contacts = world.Contacts();
  const auto& contacts = s.link_contacts;
  std::vector<std::pair<int, Eigen::Vector3d>> feet;
  for (int link : model.foot_links) {
    feet.emplace_back(link, X_WL[link].translation());
    s.p_WF.push_back(X_WL[link].translation());
    s.foot_contact.push_back(contacts[link].in_contact);
    s.foot_force_W.push_back(contacts[link].force_W);
  }
  s.v_WF_W = world.LinkPointVelocities(feet);
  return s;
}

}  // namespace solobench::sim

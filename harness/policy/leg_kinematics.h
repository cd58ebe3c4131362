// One leg's kinematic chain from the robot's root link to its foot, with forward kinematics and
// a numerical inverse: what the tg policy needs for leg odometry and for Cartesian foot paths.
//
// Frames: R is the root link (robot.json's base; solo9: base_front). H, the leg's hip frame, is
// the parent link frame of the leg's first driven joint (solo8, solo9: the body half carrying
// HFE; solo12: the base, carrying HAA), so on solo9 a rear leg's H turns with the waist. At zero
// joint angles every solo URDF has H parallel to R (x forward, y left, z up). Lengths are in m,
// angles in rad.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "harness/sim/robot_model.h"

namespace solobench::policy {

class LegChain {
 public:
  LegChain() = default;
  // The chain from the root to `foot_link`. A revolute joint along it that is not in
  // `leg_joints` (the waist) is held at the angle q gives it; leg_joints are this leg's driven
  // joints (indices into the model's joint order). Throws std::invalid_argument when a leg
  // joint is not on the chain.
  LegChain(const sim::RobotModel& model, int foot_link, const std::vector<int>& leg_joints);

  // Foot position in R for joint angles q (joint order), the same values bit for bit as
  // RobotModel::LinkPoses gives with the root at the identity.
  Eigen::Vector3d FootInRoot(const Eigen::VectorXd& q) const;
  // Foot position in H: only the leg's joints matter.
  Eigen::Vector3d FootInHip(const Eigen::VectorXd& q) const;
  // H's origin in R with zero angles above H: FootInRoot = HipInRoot + FootInHip there.
  Eigen::Vector3d HipInRoot() const;

  // Sets the leg's joints in *q so the foot reaches target_H (in H) as closely as the leg can:
  // damped Gauss-Newton from the angles *q holds (so the knee stays on the side it starts on).
  // Directions the leg cannot move in (a 2-joint leg's sideways) are left as they are. Returns
  // the remaining distance to the target, m (what the leg could not reach, or 0).
  double Solve(const Eigen::Vector3d& target_H, Eigen::VectorXd* q) const;

 private:
  struct Link {
    Eigen::Isometry3d X_PL_zero;
    Eigen::Vector3d axis_L;
    bool revolute = false;
    int joint = -1;  // index into joint order; -1: not driven (angle 0)
  };
  Eigen::Isometry3d Product(size_t begin, const Eigen::VectorXd& q) const;
  std::vector<Link> links_;  // root's child first, foot last
  size_t hip_ = 0;           // links_[hip_] carries the leg's first joint
  std::vector<int> leg_joints_;
};

}  // namespace solobench::policy

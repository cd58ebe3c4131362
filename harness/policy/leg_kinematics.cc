#include "harness/policy/leg_kinematics.h"

#include <algorithm>
#include <stdexcept>

namespace solobench::policy {

LegChain::LegChain(const sim::RobotModel& model, int foot_link, const std::vector<int>& leg_joints)
    : leg_joints_(leg_joints) {
  const int n = model.num_dofs();
  for (int l = foot_link; l >= 0 && model.links[l].parent >= 0; l = model.links[l].parent) {
    const sim::LinkModel& link = model.links[l];
    Link c{link.X_PL_zero, link.axis_L, link.joint_type == sim::JointType::kRevolute, -1};
    for (int j = 0; j < n; ++j)
      if (model.joints[j].link == l) c.joint = j;
    links_.insert(links_.begin(), c);
  }
  hip_ = links_.size();
  for (int j : leg_joints_) {
    size_t found = links_.size();
    for (size_t i = 0; i < links_.size(); ++i)
      if (links_[i].joint == j) found = i;
    if (found == links_.size())
      throw std::invalid_argument("LegChain: joint " + std::to_string(j) +
                                  " is not on the chain to link " + std::to_string(foot_link));
    hip_ = std::min(hip_, found);
  }
  if (hip_ == links_.size()) hip_ = 0;
}

Eigen::Isometry3d LegChain::Product(size_t begin, const Eigen::VectorXd& q) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (size_t i = begin; i < links_.size(); ++i) {
    const Link& c = links_[i];
    Eigen::Isometry3d X_PL = c.X_PL_zero;
    if (c.revolute) X_PL.rotate(Eigen::AngleAxisd(c.joint >= 0 ? q[c.joint] : 0.0, c.axis_L));
    X = X * X_PL;
  }
  return X;
}

Eigen::Vector3d LegChain::FootInRoot(const Eigen::VectorXd& q) const {
  return Product(0, q).translation();
}

Eigen::Vector3d LegChain::FootInHip(const Eigen::VectorXd& q) const {
  return Product(hip_, q).translation();
}

Eigen::Vector3d LegChain::HipInRoot() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < hip_; ++i) X = X * links_[i].X_PL_zero;
  return X.translation();
}

double LegChain::Solve(const Eigen::Vector3d& target_H, Eigen::VectorXd* q) const {
  // Damped least squares; the damping (in m) keeps the step bounded where the leg is nearly
  // straight, and a few iterations suffice because targets stay near the default pose.
  constexpr int kMaxIterations = 20;
  constexpr double kDamping = 1e-3;
  constexpr double kEps = 1e-6;  // rad, finite-difference step
  const int m = static_cast<int>(leg_joints_.size());
  Eigen::Vector3d error = target_H - FootInHip(*q);
  for (int it = 0; it < kMaxIterations && m > 0; ++it) {
    Eigen::MatrixXd J(3, m);
    const Eigen::Vector3d p = target_H - error;
    for (int c = 0; c < m; ++c) {
      Eigen::VectorXd q1 = *q;
      q1[leg_joints_[c]] += kEps;
      J.col(c) = (FootInHip(q1) - p) / kEps;
    }
    const Eigen::MatrixXd A =
        J.transpose() * J + kDamping * kDamping * Eigen::MatrixXd::Identity(m, m);
    const Eigen::VectorXd step = A.ldlt().solve(J.transpose() * error);
    for (int c = 0; c < m; ++c) (*q)[leg_joints_[c]] += step[c];
    error = target_H - FootInHip(*q);
    if (step.norm() < 1e-10) break;
  }
  // What remains is what the leg cannot reach (for a 2-joint leg, at least the sideways part).
  return error.norm();
}

}  // namespace solobench::policy

#include "harness/sim/merged_bodies.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace solobench::sim {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Mass, COM (in L) and inertia about that COM (axes of L) of the links of body b.
struct Composite {
  double mass_kg = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

Composite CompositeOf(const std::vector<LinkModel>& links, const BodyPartition& partition, int b) {
  const int nl = static_cast<int>(links.size());
  double m = 0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  for (int i = 0; i < nl; ++i) {
    if (partition.link_body[i] != b) continue;
    m += links[i].mass_kg;
    mc += links[i].mass_kg * (partition.X_BodyL[i] * links[i].X_LB).translation();
  }
  Eigen::Vector3d com = mc / m;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (int i = 0; i < nl; ++i) {
    if (partition.link_body[i] != b) continue;
    const Eigen::Isometry3d X = partition.X_BodyL[i] * links[i].X_LB;
    const Eigen::Vector3d d = X.translation() - com;
    I += X.linear() * links[i].inertia_B.asDiagonal() * X.linear().transpose() -
         links[i].mass_kg * Skew(d) * Skew(d);
  }
  return {m, com, I};
}

}  // namespace

BodyPartition PartitionLinks(const std::vector<LinkModel>& links, const std::vector<bool>& locked,
                             const std::vector<double>& locked_angle) {
  const int nl = static_cast<int>(links.size());
  BodyPartition out;
  out.link_body.assign(nl, -1);
  out.X_BodyL.assign(nl, Eigen::Isometry3d::Identity());
  for (int i = 0; i < nl; ++i) {
    const LinkModel& l = links[i];
    const bool starts_body = l.parent < 0 || (l.joint_type == JointType::kRevolute && !locked[i]);
    if (starts_body) {
      MergedBody b;
      b.first_link = i;
      b.parent_body = l.parent < 0 ? -1 : out.link_body[l.parent];
      out.link_body[i] = static_cast<int>(out.bodies.size());
      out.bodies.push_back(b);
    } else {
      Eigen::Isometry3d X_PL = l.X_PL_zero;
      if (locked[i]) X_PL.rotate(Eigen::AngleAxisd(locked_angle[i], l.axis_L));
      out.link_body[i] = out.link_body[l.parent];
      out.X_BodyL[i] = out.X_BodyL[l.parent] * X_PL;
    }
  }
  return out;
}

void SetMassProperties(const RobotModel& model, double added_base_mass_kg,
                       const Eigen::Vector3d& base_com_shift_m, BodyPartition& partition) {
  const auto& links = model.links;
  for (size_t b = 0; b < partition.bodies.size(); ++b) {
    MergedBody& body = partition.bodies[b];
    auto [m, com, I] = CompositeOf(links, partition, static_cast<int>(b));
    if (b == 0) {
      // legged_gym's randomization: extra payload mass and a COM shift, inertia unchanged
      m += added_base_mass_kg;
      com += base_com_shift_m;
      if (!(m > 0))
        throw std::invalid_argument("added_base_mass_kg leaves a non-positive base mass");
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    Eigen::Matrix3d R = eig.eigenvectors();
    if (R.determinant() < 0) R.col(2) = -R.col(2);
    body.mass_kg = m;
    body.inertia_B = eig.eigenvalues().cwiseMax(1e-9);
    body.X_LB.setIdentity();
    body.X_LB.linear() = R;
    body.X_LB.translation() = com;
  }
}

}  // namespace solobench::sim

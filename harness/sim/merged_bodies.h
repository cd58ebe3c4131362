// Merged bodies: the model's links grouped into the rigid bodies that World hands to Bullet.
//
// A body starts at the root link or at a simulated revolute joint and takes in every link
// hanging below it through fixed or locked joints: fewer Featherstone links is faster and
// exactly equivalent for rigid attachments. Nothing here touches Bullet.
//
// Frames: L = the URDF frame of a body's first link (the body frame), B = the body's centre of
// mass with its axes along the principal axes of the merged inertia. Units: kg, m, kg·m², rad.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "harness/sim/robot_model.h"

namespace solobench::sim {

struct MergedBody {
  int first_link = -1;   // model link whose frame is the body frame L
  int parent_body = -1;  // -1 for the base
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();  // COM principal frame in L (merged)
  double mass_kg = 0;
  Eigen::Vector3d inertia_B = Eigen::Vector3d::Zero();  // principal moments about B, kg·m²
};

struct BodyPartition {
  std::vector<MergedBody> bodies;          // bodies[0] is the base; parents before children
  std::vector<int> link_body;              // model link -> body
  std::vector<Eigen::Isometry3d> X_BodyL;  // model link frame in its body's frame L
};

// Groups model links (ordered parents first) into bodies. locked[i] welds link i's joint at
// locked_angle[i] (rad about its axis); both are indexed by model link. Mass properties are
// left unset: see SetMassProperties.
BodyPartition PartitionLinks(const std::vector<LinkModel>& links, const std::vector<bool>& locked,
                             const std::vector<double>& locked_angle);

// Fills each body's mass, COM principal frame X_LB and principal moments from its links. The
// base also gets legged_gym's randomization: added_base_mass_kg and a COM shift (in L, inertia
// unchanged); throws std::invalid_argument when that leaves a non-positive base mass. Armature
// is not a body inertia: the world adds it in joint space (joint_armature.h). Moments are
// clamped to at least 1e-9 kg·m².
void SetMassProperties(const RobotModel& model, double added_base_mass_kg,
                       const Eigen::Vector3d& base_com_shift_m, BodyPartition& partition);

}  // namespace solobench::sim

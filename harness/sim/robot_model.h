// RobotModel: the constant description of one robot, read once from its URDF and robot.json and
// shared by every episode (MuJoCo's mjModel, Drake's System). Nothing here changes while a
// simulation runs; per-episode state lives in World.
//
// Frames (monogram notation): L = a URDF link frame, B = that link's Bullet body frame, which
// sits at the link's centre of mass with its axes along the principal axes of inertia. Bullet's
// btMultiBody works in B frames; URDF, observations and rendering speak of L frames, so each
// link stores X_LB (the pose of B in L) to go between them.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "robots/robot_spec.h"

namespace solobench::sim {

// A primitive shape attached to a link, posed in the link's URDF frame L.
struct Primitive {
  enum class Kind { kBox, kSphere, kCylinder };
  Kind kind = Kind::kBox;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // shape pose in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full extents x y z, m; sphere: (r,·,·);
                                                   // cylinder: (r, length along z, ·)
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};        // visual colour
};

enum class JointType { kRoot, kRevolute, kFixed };

struct LinkModel {
  std::string name;
  int parent = -1;  // index into RobotModel::links; -1 for the root
  JointType joint_type = JointType::kRoot;
  std::string joint_name;  // the joint from the parent ("" for the root)
  Eigen::Isometry3d X_PL_zero = Eigen::Isometry3d::Identity();  // L in parent's L at q = 0
  Eigen::Vector3d axis_L = Eigen::Vector3d::UnitZ();            // revolute axis in L, unit
  double lower_rad = 0, upper_rad = 0;  // position limits; continuous joints: -inf, +inf
  bool continuous = false;

  double mass_kg = 0;
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();  // COM principal frame B in L
  Eigen::Vector3d inertia_B = Eigen::Vector3d::Zero();     // principal moments about B, kg·m²
  std::vector<Primitive> collisions;                       // in L
  std::vector<Primitive> visuals;                          // in L
};

// The joint named in robot.json's joint_order, with its drive model.
struct JointModel {
  std::string name;
  int link = -1;  // index of the child link in RobotModel::links
  robots::ActuatorSpec actuator;
  double default_rad = 0;
};

struct RobotModel {
  robots::RobotSpec spec;
  std::vector<LinkModel> links;    // parents before children; links[0] is the root
  std::vector<JointModel> joints;  // robot.json joint_order (observation / action order)
  std::vector<int> foot_links;     // per spec.feet, indices into links
  std::map<std::string, std::vector<int>> termination_sets;  // per termination_contact_sets

  int num_dofs() const { return static_cast<int>(joints.size()); }
  double TotalMass() const;
  int LinkIndex(const std::string& name) const;   // -1 when absent
  int JointIndex(const std::string& name) const;  // index into joints, -1 when absent

  // Link frames in the world for the given root pose X_WR (root link frame) and joint angles in
  // joint_order; locked joints use `q` too. Returns X_WL per link.
  std::vector<Eigen::Isometry3d> LinkPoses(const Eigen::Isometry3d& X_WR,
                                           const Eigen::VectorXd& q) const;
};

// Reads the URDF named by `spec` and builds the model. A bad URDF (unreadable, not XML, a link
// without <inertial>, mass ≤ 0, a joint type other than revolute/continuous/fixed, more than one
// root or a disconnected tree, a robot.json joint that the URDF lacks) throws
// std::runtime_error naming the file and the offending element.
RobotModel BuildRobotModel(const robots::RobotSpec& spec);

// Convenience: LoadRobotByName + BuildRobotModel.
RobotModel LoadRobotModel(const std::filesystem::path& robots_dir, const std::string& name);

}  // namespace solobench::sim

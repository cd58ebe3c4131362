// World: one robot on one terrain in a btMultiBodyDynamicsWorld, owned by one episode.
//
// The RobotModel is shared and const; everything mutable (Bullet objects, joint commands, the
// clock) lives here. A World is used from one thread at a time; independent Worlds run in
// parallel.
//
// Frames: W world (z up), R the root link's URDF frame (solo9: the front base). "Base velocity"
// is the velocity of the root body's centre of mass, as PhysX (legged_gym) reports and
// overwrites it; for solo8/solo12 that COM sits at R's origin.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "harness/sim/actuator.h"
#include "harness/sim/robot_model.h"
#include "harness/sim/terrain.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace solobench::sim {

// Per-episode physical parameters (the domain randomization of the paper's Table I lands here).
struct WorldOptions {
  double physics_dt_s = 0.001;      // fixed physics step
  std::string variant = "default";  // robot.json variant (solo9: fixed, free)
  double friction = 1.0;            // ground and foot Coulomb friction coefficient
  double restitution = 0.0;         // ground restitution
  double added_base_mass_kg = 0.0;  // added to the root link's mass
  Eigen::Vector3d base_com_shift_m = Eigen::Vector3d::Zero();  // root COM shift, in R
  int solver_iterations = 10;              // sequential-impulse iterations (Bullet default)
  Eigen::Vector3d gravity_W{0, 0, -9.81};  // m/s²
  bool fixed_base = false;                 // the root welded to the world (tests, a hung robot)
};

// Contact of one robot link with the ground, summed over its contact points.
struct LinkContact {
  bool in_contact = false;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // ground reaction on the link, N
};

class World {
 public:
  World(const RobotModel& model, const WorldOptions& options, const TerrainSpec& terrain_spec,
        const HeightField& terrain);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const RobotModel& model() const { return model_; }
  const WorldOptions& options() const { return options_; }
  const HeightField& terrain() const { return terrain_; }
  double time_s() const { return time_s_; }
  long steps() const { return steps_; }

  // Places the robot: root link pose, base COM velocities, joint angles/velocities in
  // joint_order. Locked joints ignore the given values and stay at their locked angle.
  void Reset(const Eigen::Isometry3d& X_WR, const Eigen::Vector3d& v_WB_W,
             const Eigen::Vector3d& w_WB_W, const Eigen::VectorXd& q, const Eigen::VectorXd& dq);

  // Commands held for the following physics steps, one per joint in joint_order. Passive and
  // locked joints ignore theirs.
  void SetCommand(const std::vector<JointCommand>& commands);
  const std::vector<JointCommand>& command() const { return commands_; }

  // A force on the root body's COM, world frame, applied during the next physics step only.
  void ApplyBaseForce(const Eigen::Vector3d& f_W);

  // Overwrites the base COM linear velocity, world frame (pushes, resets).
  void SetBaseLinearVelocity(const Eigen::Vector3d& v_WB_W);

  // One physics step: drive torques at the current state, passive damping, then Bullet.
  void Step();

  // --- state (after the last step) ---
  Eigen::Isometry3d X_WR() const;  // root link pose
  // The root link's orientation from the quaternion Bullet integrates (btMultiBody keeps it
  // as m_baseQuat, world to base): the same rotation as X_WR() to rounding, but its sign
  // changes only continuously over a run, where one rebuilt from the rotation matrix jumps
  // between q and -q (Eigen's conversion picks the largest component's branch).
  Eigen::Quaterniond q_WR_integrated() const;
  Eigen::Vector3d p_WBcm_W() const;                    // root body COM position
  Eigen::Vector3d v_WB_W() const;                      // base COM linear velocity
  Eigen::Vector3d w_WB_W() const;                      // base angular velocity
  Eigen::VectorXd q() const;                           // joint angles, joint_order, rad
  Eigen::VectorXd dq() const;                          // joint velocities, rad/s
  const Eigen::VectorXd& tau() const { return tau_; }  // drive torque of the last step, N·m
  // Σ over physics steps and joints of |τ·Δq| since the last Reset, J: the drives' work at
  // the physics rate (τ holds over a step; Δq is the step's own, so this is ∫|τ q̇|dt of the
  // integrator exactly). Negative work counts positive: the motors do not recover it.
  double drive_work_j() const { return drive_work_j_; }
  std::vector<Eigen::Isometry3d> LinkPoses() const;  // X_WL per model link
  // World velocity of points fixed to model links, (link, p_W) pairs: one tree pass for all.
  std::vector<Eigen::Vector3d> LinkPointVelocities(
      const std::vector<std::pair<int, Eigen::Vector3d>>& points_W) const;
  // Ground contact per model link (feet, bases, ...), from the last step's contact manifolds.
  std::vector<LinkContact> Contacts() const;
  // Whether joint j of joint_order is simulated as a degree of freedom (not locked).
  bool IsDof(int j) const { return joint_dof_[j] >= 0; }
  // The robot's total mass as simulated (model plus randomization), kg.
  double SimulatedMass() const;
  // btMultiBody link index of joint j (-1 when locked).
  int BulletDof(int j) const { return joint_dof_[j]; }

  // The Bullet objects themselves, for the benchmark's bare loop and for tests; stepping them
  // directly bypasses the actuator model.
  btMultiBody& bullet_multibody();
  btMultiBodyDynamicsWorld& bullet_world();

 private:
  struct Body;  // one btMultiBody link (several model links merged over fixed joints)
  struct Impl;
  const RobotModel& model_;
  WorldOptions options_;
  HeightField terrain_;
  std::unique_ptr<Impl> impl_;
  std::vector<int> joint_dof_;      // per joint: btMultiBody link index, -1 when locked
  std::vector<bool> passive_;       // per joint: no drive torque (variant "free" waist)
  std::vector<double> locked_rad_;  // per joint: the welded angle of a locked joint
  std::vector<JointCommand> commands_;
  Eigen::VectorXd tau_;
  std::vector<double> q_before_;  // per joint: its angle when the current step began
  double drive_work_j_ = 0;
  double time_s_ = 0;
  long steps_ = 0;
};

}  // namespace solobench::sim

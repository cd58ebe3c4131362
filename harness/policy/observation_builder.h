// The observation vector a trained policy reads, built from the observed RobotState, the
// velocity command and the policy's previous output, as the manifest lays it out.
//
// Terms (legged_gym names; widths for n joints; R = root link frame, see observation.h):
//   base_lin_vel       3  v_WB_R, base linear velocity in R            (legged_gym scale 2.0)
//   base_ang_vel       3  w_WB_R, base angular velocity in R           (legged_gym scale 0.25)
//   projected_gravity  3  gravity_R, unit gravity direction in R       (1.0)
//   base_quat          4  q_WR, by default (x, y, z, w) with the sign the simulator integrates
//                         (continuous in time, as Isaac Gym's root state): "order" "wxyz"
//                         gives Isaac Lab's order, "sign" "w_nonnegative" the representative
//                         with w >= 0 (Isaac Lab's quat_unique; it jumps at 180 degrees of
//                         yaw). The paper's solo9 actor reads the quaternion
//   commands           c  the command's components the manifest lists, default (vx, yaw_rate):
//                         vx forward speed m/s, vy lateral speed m/s (solobench commands none:
//                         always 0), yaw_rate rad/s. Stock legged_gym observes (vx, vy,
//                         yaw_rate) scaled (2, 2, 0.25); Isaac Lab the same three
//   constant           k  fixed values: a skill or gait one-hot (the solo8 fork's 6-value skill
//                         vector), a bias input
//   dof_pos            n  q − q_default, joint order                   (1.0)
//   dof_vel            n  dq                                           (0.05)
//   actions            n  previous action, after clipping, before scaling (0 at episode start)
//   previous_targets   n  previous joint position targets q*, rad = q_default + action_scale ·
//                         previous action (the paper's "previous joint targets"; q_default at
//                         episode start)
//   previous_positions n  the joint angles measured at the previous control step, rad,
//                         absolute (the angles of this step at episode start). Papers say
//                         "previous positions" for either this or previous_targets: the
//                         targets are what the policy asked for, these what the joints did
// Each term is multiplied by its scale (one number, or one per component), the terms are
// concatenated in manifest order, and the result is clipped to ±clip_observations.
//
// Widths: the paper's actor (base_quat, commands, dof_pos, dof_vel, previous_targets) is
// 30 values for solo8, 33 for solo9, 42 for solo12.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "harness/episode/commands.h"
#include "harness/sim/observation.h"

namespace solobench::policy {

enum class ObsTerm {
  kBaseLinVel,
  kBaseAngVel,
  kProjectedGravity,
  kBaseQuat,
  kCommands,
  kDofPos,
  kDofVel,
  kActions,
  kPreviousTargets,
  kPreviousPositions,
  kConstant,
};

// How the base_quat term writes the quaternion.
enum class QuatOrder { kXyzw, kWxyz };
enum class QuatSign { kContinuous, kWNonnegative };
const std::vector<std::string>& QuatOrderNames();  // "xyzw", "wxyz"
const std::vector<std::string>& QuatSignNames();   // "continuous", "w_nonnegative"

// Components of the commands term.
enum class CommandComponent { kVx, kVy, kYawRate };
const std::vector<std::string>& CommandComponentNames();  // "vx", "vy", "yaw_rate"

// Names in ObsTerm order: "base_lin_vel", ..., "previous_targets".
const std::vector<std::string>& ObsTermNames();
const std::string& ObsTermName(ObsTerm term);
struct ObsTermSpec {
  ObsTermSpec() = default;
  ObsTermSpec(ObsTerm t, std::vector<double> s) : term(t), scale(std::move(s)) {}

  ObsTerm term = ObsTerm::kBaseQuat;
  std::vector<double> scale{1.0};  // one value for every component, or one per component
  // commands: which components, in order
  std::vector<CommandComponent> components{CommandComponent::kVx, CommandComponent::kYawRate};
  std::vector<double> values;               // constant: the values, before scaling
  QuatOrder quat_order = QuatOrder::kXyzw;  // base_quat only
  QuatSign quat_sign = QuatSign::kContinuous;
};

// Values the term contributes for a robot with `num_dofs` joints: fixed for the base terms, the
// listed components for commands, the values for constant, else num_dofs.
int ObsTermWidth(const ObsTermSpec& spec, int num_dofs);

// One term's place in the vector, for `policy info`: values [begin, end).
struct ObsSlice {
  std::string name;
  int begin = 0, end = 0;
};
std::vector<ObsSlice> ObservationLayout(const std::vector<ObsTermSpec>& terms, int num_dofs);
int ObservationWidth(const std::vector<ObsTermSpec>& terms, int num_dofs);

// What the observation reads besides the robot state.
struct ObsInputs {
  episode::CommandSample command;
  const Eigen::VectorXd* previous_action = nullptr;     // n values
  const Eigen::VectorXd* previous_targets = nullptr;    // n values, rad
  const Eigen::VectorXd* previous_positions = nullptr;  // n values, rad
};

class ObservationBuilder {
 public:
  // q_default: the network's joint order. joint_map[i]: the robot joint (index into the
  // state's q and dq) of network joint i; empty means the same order. Throws
  // std::invalid_argument when a scale has neither 1 nor the term's width values, or
  // q_default or joint_map has the wrong size.
  ObservationBuilder(std::vector<ObsTermSpec> terms, Eigen::VectorXd q_default,
                     double clip_observations, std::vector<int> joint_map = {});

  int size() const { return size_; }
  int num_dofs() const { return static_cast<int>(q_default_.size()); }
  std::vector<ObsSlice> Layout() const { return ObservationLayout(terms_, num_dofs()); }

  // Writes size() values to `obs`. No allocation. dof_pos and dof_vel read the state's joints
  // through joint_map; the previous action, targets and positions are in the network's order.
  // Throws std::invalid_argument when the state's joint vectors or the previous
  // action/targets do not have num_dofs() values.
  void Build(const sim::RobotState& state, const ObsInputs& inputs, double* obs) const;

 private:
  std::vector<ObsTermSpec> terms_;
  std::vector<Eigen::VectorXd> scales_;  // per term, expanded to its width
  Eigen::VectorXd q_default_;
  std::vector<int> joint_map_;  // empty: identity
  double clip_ = 100;
  int size_ = 0;
};

}  // namespace solobench::policy

// The "onnx" policy backend: a trained network plus its manifest (manifest.h), run at the
// control rate.
//
// PolicySpec.file names either the manifest (a .json file) or the network (an .onnx file), in
// which case the manifest is `policy.json` in the same folder and its "file" must name that
// network. The manifest's robot must be the simulated robot and its joint order hold the
// robot's joints (in any order: the network's), the model's input width must equal the
// manifest's observation, and its output width the robot's DOF; all checked at load.
// PolicySpec gains, when > 0, override the manifest's PD gains on every joint (for gain
// studies); PolicySpec.params takes no keys.
//
// Each control step: build the observation in the network's joint order
// (observation_builder.h), normalize it when the manifest has a normalizer, evaluate the
// network, clip the action to ±clip_actions, then for network joint i driving robot joint
// map[i]:
//   position_offset: q* = q_default + action_scale · a with the manifest's kp, kd per joint;
//   torque:          tau_ff = action_scale · a with kp = kd = 0.
// The manifest's torque_limit_Nm (never above the motors') and velocity_cutoff go with every
// command.
// The episode state keeps the clipped action and the targets for the next observation
// (zeros and q_default at episode start, as legged_gym's reset).
#pragma once

#include <filesystem>
#include <memory>

#include "harness/episode/policy.h"
#include "harness/policy/manifest.h"
#include "harness/policy/observation_builder.h"
#include "harness/policy/onnx_model.h"

namespace solobench::policy {

// A manifest and its network, with the model's input width checked against the manifest.
struct PolicyFiles {
  PolicyManifest manifest;
  std::shared_ptr<const OnnxModel> model;
};
// `file`: a manifest, or an .onnx with policy.json beside it (see above). Throws
// std::runtime_error naming the file at fault.
PolicyFiles LoadPolicyFiles(const std::filesystem::path& file);
// The manifest path for `file`: itself for .json, policy.json beside it for anything else.
std::filesystem::path ManifestPathFor(const std::filesystem::path& file);

class OnnxPolicy : public episode::Policy {
 public:
  OnnxPolicy(const episode::PolicySpec& spec, const sim::RobotModel& robot);
  OnnxPolicy(PolicyFiles files, const sim::RobotModel& robot);

  std::string name() const override { return "onnx"; }
  std::unique_ptr<episode::PolicyState> NewEpisode() const override;
  void Act(episode::PolicyState& state, const sim::RobotState& observed,
           const episode::CommandSample& command,
           std::vector<sim::JointCommand>* out) const override;

  const PolicyManifest& manifest() const { return files_.manifest; }
  const OnnxModel& model() const { return *files_.model; }
  const ObservationBuilder& observation() const { return builder_; }
  // The rate the policy was trained at (the manifest's control_hz).
  std::optional<Eigen::VectorXd> default_pose_rad() const override {
    if (files_.manifest.default_pose_rad.empty()) return std::nullopt;
    return q_default_;
  }
  std::optional<double> control_hz() const override { return files_.manifest.control_hz; }
  std::optional<double> physics_hz() const override { return files_.manifest.physics_hz(); }
  // Per robot joint (robot order): the gains and torque clip the policy drives with.
  const Eigen::VectorXd& kp_Nm_per_rad() const { return kp_; }
  const Eigen::VectorXd& kd_Nm_s_per_rad() const { return kd_; }
  const Eigen::VectorXd& torque_limit_Nm() const { return torque_limit_; }
  // For each network joint, its robot joint.
  const std::vector<int>& joint_map() const { return map_; }

 private:
  PolicyFiles files_;
  std::vector<int> map_;           // network joint -> robot joint
  Eigen::VectorXd q_default_;      // robot order
  Eigen::VectorXd q_default_net_;  // network order
  ObservationBuilder builder_;
  Eigen::VectorXd kp_, kd_, torque_limit_;  // robot order
  Eigen::VectorXd norm_mean_, norm_div_;    // normalizer: (obs - mean) / (std + eps)
};

// Registers "onnx" with episode::RegisterPolicyBackend; call once at program start.
void RegisterOnnxBackend();

}  // namespace solobench::policy

// The policy manifest: a JSON file beside a trained network saying how to feed it and how to
// read its output. Loading is strict, like robot.json: unknown keys, missing keys, duplicate
// keys, wrong types and out-of-range values are all reported at once, one per line, as
//   FILE: /json/pointer: expected ..., got ...
//
// Format (legged_gym's solo8 values shown; every key is required unless marked optional):
//   {
//     "robot": "solo8",                  // robot the policy was trained for
//     "gait": "trot",                    // free text (the paper: leap, crawl, trot)
//     "backend": "onnx",                 // one of: onnx
//     "file": "policy.onnx",             // the network, relative to the manifest's folder
//     "joint_order": ["FL_HFE", ...],    // the network's DOF order: the robot's joints, in any
//                                        // order (Isaac Lab's is breadth-first); observations
//                                        // and actions are mapped to the robot's order
//     "observation": [                   // terms in order (observation_builder.h)
//       {"term": "base_lin_vel", "scale": 2.0},
//       {"term": "commands", "scale": [2.0, 0.25]},  // commands: one scale per component;
//                                        // "components" (optional) picks and orders them,
//                                        // default ["vx", "yaw_rate"]; also "vy" (always 0)
//       {"term": "constant", "one_hot": {"size": 6, "index": 2}},  // or "values": [...];
//                                        // "scale" optional, default 1
//       {"term": "dof_vel", "scale": 0.05}, ...      // others: a number or one per component
//     ],
//     "clip_observations": 100,          // > 0
//     "action": "position_offset",       // position_offset: q* = q_default + scale · a
//                                        // torque: tau_ff = scale · a, kp = kd = 0
//     "action_scale": 0.5,               // > 0 (legged_gym 0.5; Aractingi solo12 0.3)
//     "clip_actions": 100,               // > 0; actions are clipped before scaling
//     "control_hz": 50,                  // > 0; rate the policy was trained at
//     "physics_dt_s": 0.005,             // optional: its simulation step (legged_gym sim.dt)
//     "decimation": 4,                   // optional: physics steps per action; with both,
//                                        // control_hz must be 1 / (physics_dt_s · decimation)
//     "pd": {"kp_Nm_per_rad": 5, "kd_Nm_s_per_rad": 0.1},  // position_offset only (required
//                                        // there, not allowed with torque); each gain a number
//                                        // or legged_gym's {"HFE": 5, "KFE": 6} (PerJoint)
//     "torque_limit_Nm": 2.5,            // optional: the clip the policy was trained with, a
//                                        // number or PerJoint; never above the robot's motors
//     "velocity_cutoff": false,          // optional, default true: the motors' velocity-limit
//                                        // cutoff (actuator.h), which legged_gym does not have
//     "recurrent": [{"input": "h_in", "output": "h_out"}, {"input": "c_in", "output": "c_out"}],
//                                        // optional: a recurrent actor's carried state, as
//                                        // rsl_rl exports it (zeros at an episode's start)
//     "normalizer": {"file": "normalizer.json"},  // optional: rsl_rl's empirical normalizer
//                                        // outside the graph, obs' = (obs - mean) / (std + eps);
//                                        // or inline {"mean": [...], "std": [...], "epsilon": e}
//     "default_pose_rad": {"FL_HFE": 0.8, ...}  // optional: every joint; else robot.json's
//   }
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/policy/observation_builder.h"
#include "harness/sim/robot_model.h"

namespace solobench::policy {

enum class ActionMeaning { kPositionOffset, kTorque };
const std::vector<std::string>& ActionMeaningNames();      // "position_offset", "torque"
const std::vector<std::string>& PolicyFileBackendNames();  // "onnx"

// A value per joint: one number for all, or legged_gym's {name substring: value} map, where
// each joint takes the value of the last key its name contains, in file order (legged_gym's
// loop). Reading refuses a joint no key matches (legged_gym would set 0 with a print) and a key
// that matches no joint (a misspelling).
struct PerJoint {
  double value = 0;
  std::vector<std::pair<std::string, double>> patterns;  // empty: `value` for every joint

  bool uniform() const { return patterns.empty(); }
  // The joint's value; nullopt when no pattern matches it.
  std::optional<double> For(const std::string& joint) const;
};

// rsl_rl's EmpiricalNormalization as it stands after training: obs' = (obs - mean) / (std +
// epsilon), one mean and std per observation value.
struct ObsNormalizer {
  std::vector<double> mean, std;
  double epsilon = 1e-2;  // rsl_rl's default
  std::string file;       // as written; empty when given inline
};

struct PolicyManifest {
  std::filesystem::path path;        // the manifest file itself
  std::string robot;                 // "solo8", "solo9", "solo12"
  std::string gait;                  // "trot", ...
  std::string backend = "onnx";      // network format
  std::string file;                  // as written: relative to the manifest's folder
  std::filesystem::path model_path;  // `file` resolved against path's folder
  std::vector<std::string> joint_order;
  std::vector<ObsTermSpec> observation;
  double clip_observations = 100;
  ActionMeaning action = ActionMeaning::kPositionOffset;
  double action_scale = 0.5;
  double clip_actions = 100;
  double control_hz = 50;
  std::optional<double> physics_dt_s;
  std::optional<int> decimation;
  PerJoint kp_Nm_per_rad{5, {}};  // position_offset only
  PerJoint kd_Nm_s_per_rad{0.1, {}};
  std::optional<PerJoint> torque_limit_Nm;  // none: the robot's motor limits
  bool velocity_cutoff = true;
  std::optional<ObsNormalizer> normalizer;
  std::vector<std::pair<std::string, std::string>> recurrent;  // (graph input, graph output)
  std::map<std::string, double> default_pose_rad;              // empty: the robot's default pose

  int num_dofs() const { return static_cast<int>(joint_order.size()); }
  // The physics rate it was trained at: 1 / physics_dt_s, else control_hz · decimation.
  std::optional<double> physics_hz() const {
    if (physics_dt_s) return 1.0 / *physics_dt_s;
    if (decimation) return control_hz * *decimation;
    return std::nullopt;
  }
  int observation_width() const { return ObservationWidth(observation, num_dofs()); }
};

// Reads and validates a manifest; throws std::runtime_error with every error of the file.
PolicyManifest LoadPolicyManifest(const std::filesystem::path& file);
// Same for text already read; `file` names it in errors and anchors "file".
PolicyManifest ParsePolicyManifest(const std::string& text, const std::filesystem::path& file);

// The manifest as JSON, in the file's key order (round-trips through ParsePolicyManifest).
nlohmann::ordered_json PolicyManifestToJson(const PolicyManifest& manifest);

// Reads the normalizer file a manifest names (relative to the manifest's folder) into
// manifest.normalizer, strictly: {"mean": [...], "std": [...], "epsilon": e}, every std > 0
// (std + epsilon divides) and both of the observation's width. A manifest with an inline
// normalizer is only checked. Throws std::runtime_error naming the file and pointer.
void LoadNormalizer(PolicyManifest& manifest);

// Checks the manifest against the simulated robot: the robot's name, and a joint_order that
// holds each of the robot's joints once (in any order). Throws std::runtime_error in the
// loader's format, one line per mismatch, naming both sides.
void CheckManifestAgainstRobot(const PolicyManifest& manifest, const sim::RobotModel& robot);

// For each network joint (manifest joint_order), the index of the same joint in the robot's
// joint order. Call after CheckManifestAgainstRobot.
std::vector<int> NetworkToRobotJoints(const PolicyManifest& manifest, const sim::RobotModel& robot);

// Joint angles the actions are offsets from and dof_pos is measured against, in the robot's
// joint order: the manifest's default_pose_rad when given, else the robot's default pose.
Eigen::VectorXd ManifestDefaultPose(const PolicyManifest& manifest, const sim::RobotModel& robot);

// What the manifest's layout looks like, in words, for `policy info`: "stock legged_gym
// (base velocities, gravity, 3 commands, joints, actions)", "the solo8 fork of legged_gym (one
// command and a skill one-hot)", "Isaac Lab (...)", "the paper's solo9 actor", with notes on a
// remapped joint order and a separate normalizer; "custom" when it matches none.
std::vector<std::string> DescribeLayout(const PolicyManifest& manifest);

}  // namespace solobench::policy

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
//     "joint_order": ["FL_HFE", ...],    // training DOF order; must equal the robot's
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
//     "pd": {"kp_Nm_per_rad": 5, "kd_Nm_s_per_rad": 0.1},  // position_offset only (required
//                                        // there, not allowed with torque)
//     "default_pose_rad": {"FL_HFE": 0.8, ...}  // optional: every joint; else robot.json's
//   }
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/policy/observation_builder.h"
#include "harness/sim/robot_model.h"

namespace solobench::policy {

enum class ActionMeaning { kPositionOffset, kTorque };
const std::vector<std::string>& ActionMeaningNames();      // "position_offset", "torque"
const std::vector<std::string>& PolicyFileBackendNames();  // "onnx"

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
  double kp_Nm_per_rad = 5;  // position_offset only
  double kd_Nm_s_per_rad = 0.1;
  std::map<std::string, double> default_pose_rad;  // empty: the robot's default pose

  int num_dofs() const { return static_cast<int>(joint_order.size()); }
  int observation_width() const { return ObservationWidth(observation, num_dofs()); }
};

// Reads and validates a manifest; throws std::runtime_error with every error of the file.
PolicyManifest LoadPolicyManifest(const std::filesystem::path& file);
// Same for text already read; `file` names it in errors and anchors "file".
PolicyManifest ParsePolicyManifest(const std::string& text, const std::filesystem::path& file);

// The manifest as JSON, in the file's key order (round-trips through ParsePolicyManifest).
nlohmann::ordered_json PolicyManifestToJson(const PolicyManifest& manifest);

// Checks the manifest against the simulated robot (robot name, joint order); throws
// std::runtime_error in the loader's format, one line per mismatch.
void CheckManifestAgainstRobot(const PolicyManifest& manifest, const sim::RobotModel& robot);

// Joint angles the actions are offsets from and dof_pos is measured against, joint order:
// the manifest's default_pose_rad when given, else the robot's default pose.
Eigen::VectorXd ManifestDefaultPose(const PolicyManifest& manifest, const sim::RobotModel& robot);

}  // namespace solobench::policy

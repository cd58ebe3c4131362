// Policies: backends registered by name, each making a per-episode state and mapping the
// observed state and the command to joint commands at the control rate.
//
// This is the interface and the registry; the backends themselves (pd_hold, replay, onnx, tg)
// live together in harness/policy (backends.h), which registers them.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/episode/commands.h"
#include "harness/sim/actuator.h"
#include "harness/sim/observation.h"
#include "harness/sim/robot_model.h"

namespace solobench::episode {

struct PolicySpec {
  std::string backend = "pd_hold";  // registered backend name
  std::string file;                 // backend's file (manifest, recording), relative paths are
                                    // resolved against the scenario's folder
  double kp_Nm_per_rad = 0;         // pd_hold / replay: 0 means the robot's standing gains
  double kd_Nm_s_per_rad = 0;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();  // backend extras
  // Run at the scenario's rates even where the policy's files name others (a study of rate
  // sensitivity); decides nothing in the episode beyond what the rates already do.
  bool ignore_trained_rates = false;
};

// Per-episode mutable state of a policy (history, previous action).
struct PolicyState {
  virtual ~PolicyState() = default;
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  virtual std::unique_ptr<PolicyState> NewEpisode() const = 0;
  // The control rate the policy was made for (Hz), when its files say: a scenario at another
  // rate is refused before any episode, since the policy's dynamics assume its own.
  virtual std::optional<double> control_hz() const { return std::nullopt; }
  // The physics rate it was trained at (Hz), when its files say (a manifest's physics_dt_s, or
  // its decimation times control_hz): refused likewise, since the PD loop between two actions
  // runs that many times.
  virtual std::optional<double> physics_hz() const { return std::nullopt; }
  // The joint angles (joint order, rad) the policy's observations and actions are relative to,
  // when its files name them instead of robot.json's: episodes spawn in them, so that the first
  // observation and targets are the ones the policy was trained to see.
  virtual std::optional<Eigen::VectorXd> default_pose_rad() const { return std::nullopt; }
  // Fills `out` (one per joint, joint order). Must not keep references to its arguments.
  virtual void Act(PolicyState& state, const sim::RobotState& observed,
                   const CommandSample& command, std::vector<sim::JointCommand>* out) const = 0;
};

using PolicyFactory =
    std::function<std::unique_ptr<Policy>(const PolicySpec&, const sim::RobotModel&)>;

// Registers a backend (policy::RegisterBackends registers the project's).
void RegisterPolicyBackend(const std::string& name, PolicyFactory factory);
std::vector<std::string> PolicyBackendNames();
// Throws std::invalid_argument listing the registered backends for an unknown name.
std::unique_ptr<Policy> MakePolicy(const PolicySpec& spec, const sim::RobotModel& model);

}  // namespace solobench::episode

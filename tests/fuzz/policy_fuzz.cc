// Fuzz target: the policy loaders. An input is a policy file (an onnx manifest or a tg policy),
// then (after fuzz_support.h's kNextFile line) the network the manifest names as
// "policy.onnx". The file is made into a policy by each file backend, as a plan makes one for
// the robot it names, and a policy that loads takes one control step; the network is also
// loaded and evaluated on its own, so that every input reaches the ONNX reader.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "harness/episode/policy.h"
#include "harness/policy/backends.h"
#include "harness/policy/onnx_model.h"
#include "harness/sim/robot_model.h"
#include "robots/robot_spec.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace solobench;

// Every shipped robot's model, loaded once; a policy is checked against the robot it is for.
const std::map<std::string, sim::RobotModel>& Robots() {
  static const std::map<std::string, sim::RobotModel> models = [] {
    std::map<std::string, sim::RobotModel> m;
    for (const std::string& name : robots::ListRobots(testing::kRobots))
      m.emplace(name, sim::LoadRobotModel(testing::kRobots, name));
    return m;
  }();
  return models;
}

// The robot whose name the policy file mentions first (its "robot" key, in a well-formed one),
// found without parsing: the loaders themselves are what parse the file.
const sim::RobotModel& RobotNamedIn(std::string_view text) {
  const sim::RobotModel* best = &Robots().begin()->second;
  size_t best_at = std::string_view::npos;
  for (const auto& [name, model] : Robots()) {
    const size_t at = text.find("\"" + name + "\"");
    if (at < best_at) {
      best_at = at;
      best = &model;
    }
  }
  return *best;
}

// One control step from the default pose, standing still on four feet.
void Step(const episode::Policy& policy, const sim::RobotModel& robot) {
  sim::RobotState state;
  const int n = robot.num_dofs();
  state.q = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) state.q[j] = robot.joints[j].default_rad;
  state.dq = state.tau = Eigen::VectorXd::Zero(n);
  const size_t feet = robot.foot_links.size();
  state.foot_contact.assign(feet, true);
  state.foot_force_W.assign(feet, Eigen::Vector3d::Zero());
  state.p_WF.assign(feet, Eigen::Vector3d::Zero());
  state.v_WF_W.assign(feet, Eigen::Vector3d::Zero());
  const std::unique_ptr<episode::PolicyState> episode = policy.NewEpisode();
  std::vector<sim::JointCommand> commands;
  policy.Act(*episode, state, {0.5, 0.1}, &commands);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool registered = (policy::RegisterBackends(), true);
  (void)registered;
  const auto [file, network] = fuzz::SplitInput(fuzz::AsText(data, size));
  const std::filesystem::path dir = fuzz::WorkDir("policy");
  fuzz::WriteFile(dir / "policy.json", file);
  fuzz::WriteFile(dir / "policy.onnx", network);
  const sim::RobotModel& robot = RobotNamedIn(file);
  for (const char* backend : {"onnx", "tg"}) {
    try {
      episode::PolicySpec spec;
      spec.backend = backend;
      spec.file = (dir / "policy.json").string();
      Step(*episode::MakePolicy(spec, robot), robot);
    } catch (const std::exception&) {
      // a policy the backend refuses, with a message: what it is meant to do
    }
  }
  try {
    const auto model = policy::OnnxModel::Load(dir / "policy.onnx");
    policy::OnnxModel::Workspace workspace = model->NewWorkspace();
    const Eigen::VectorXd obs = Eigen::VectorXd::Zero(model->input_width());
    Eigen::VectorXd actions(model->output_width());
    model->Evaluate(workspace, obs, &actions);
  } catch (const std::exception&) {
  }
  return 0;
}

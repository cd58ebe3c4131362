#include "harness/policy/onnx_policy.h"

#include <algorithm>
#include <stdexcept>

namespace solobench::policy {

namespace fs = std::filesystem;

fs::path ManifestPathFor(const fs::path& file) {
  if (file.extension() == ".json") return file;
  return file.parent_path() / "policy.json";
}

PolicyFiles LoadPolicyFiles(const fs::path& file) {
  PolicyFiles files;
  const fs::path manifest_path = ManifestPathFor(file);
  files.manifest = LoadPolicyManifest(manifest_path);
  const PolicyManifest& m = files.manifest;
  std::error_code ec;
  if (manifest_path != file && !fs::equivalent(m.model_path, file, ec))
    throw std::runtime_error(manifest_path.string() + ": /file: expected the network " +
                             file.filename().string() + " that the policy names, got \"" + m.file +
                             "\"");
  LoadNormalizer(files.manifest);
  files.model = OnnxModel::Load(m.model_path, m.observation_width(), m.recurrent);
  return files;
}

namespace {

// Per-episode state: the network's buffers and what the next observation reads.
struct OnnxState : episode::PolicyState {
  OnnxModel::Workspace workspace;
  Eigen::VectorXd obs, raw, action, previous_action, previous_targets, previous_positions;
  bool first_step = true;  // previous_positions is this step's angles until one has passed
};

PolicyFiles FilesFor(const episode::PolicySpec& spec) {
  if (spec.file.empty())
    throw std::invalid_argument("onnx: policy file is empty (a manifest .json or an .onnx)");
  if (!spec.params.is_null() && !spec.params.empty())
    throw std::invalid_argument("onnx: params: expected no keys, got " + spec.params.dump());
  return LoadPolicyFiles(spec.file);
}

// Robot name and joint order first: every later size check assumes them.
PolicyFiles Checked(PolicyFiles files, const sim::RobotModel& robot) {
  CheckManifestAgainstRobot(files.manifest, robot);
  return files;
}

Eigen::VectorXd InNetworkOrder(const Eigen::VectorXd& robot_order, const std::vector<int>& map) {
  Eigen::VectorXd out(map.size());
  for (size_t i = 0; i < map.size(); ++i) out[i] = robot_order[map[i]];
  return out;
}

// The identity map is left empty, so that the builder reads the state as before.
std::vector<int> BuilderMap(const std::vector<int>& map) {
  for (size_t i = 0; i < map.size(); ++i) {
    if (map[i] != static_cast<int>(i)) return map;
  }
  return {};
}

}  // namespace

OnnxPolicy::OnnxPolicy(const episode::PolicySpec& spec, const sim::RobotModel& robot)
    : OnnxPolicy(FilesFor(spec), robot) {
  if (spec.kp_Nm_per_rad > 0 && manifest().action == ActionMeaning::kPositionOffset)
    kp_.setConstant(spec.kp_Nm_per_rad);
  if (spec.kd_Nm_s_per_rad > 0 && manifest().action == ActionMeaning::kPositionOffset)
    kd_.setConstant(spec.kd_Nm_s_per_rad);
}

OnnxPolicy::OnnxPolicy(PolicyFiles files, const sim::RobotModel& robot)
    : files_(Checked(std::move(files), robot)),
      map_(NetworkToRobotJoints(files_.manifest, robot)),
      q_default_(ManifestDefaultPose(files_.manifest, robot)),
      q_default_net_(InNetworkOrder(q_default_, map_)),
      builder_(files_.manifest.observation, q_default_net_, files_.manifest.clip_observations,
               BuilderMap(map_)) {
  const OnnxModel& model = *files_.model;
  if (model.input_width() != builder_.size())
    throw std::runtime_error(model.file().string() + ": input '" + model.input_name() + "' has " +
                             std::to_string(model.input_width()) + " values, the manifest's " +
                             "observation has " + std::to_string(builder_.size()));
  if (model.output_width() != robot.num_dofs())
    throw std::runtime_error(model.file().string() + ": output '" + model.output_name() + "' has " +
                             std::to_string(model.output_width()) + " values, " + robot.spec.name +
                             " has " + std::to_string(robot.num_dofs()) + " joints");
  const PolicyManifest& m = files_.manifest;
  const int n = robot.num_dofs();
  kp_ = kd_ = Eigen::VectorXd::Zero(n);
  torque_limit_.resize(n);
  for (int j = 0; j < n; ++j) {
    const std::string& name = robot.joints[j].name;
    const double motors = robot.joints[j].actuator.TorqueLimit();
    // CheckManifestAgainstRobot and the reader make every joint's value exist
    if (m.action == ActionMeaning::kPositionOffset) {
      kp_[j] = m.kp_Nm_per_rad.For(name).value();
      kd_[j] = m.kd_Nm_s_per_rad.For(name).value();
    }
    torque_limit_[j] =
        m.torque_limit_Nm ? std::min(motors, m.torque_limit_Nm->For(name).value()) : motors;
  }
  if (m.normalizer) {
    const int w = builder_.size();
    norm_mean_ = Eigen::Map<const Eigen::VectorXd>(m.normalizer->mean.data(), w);
    norm_div_ = Eigen::Map<const Eigen::VectorXd>(m.normalizer->std.data(), w).array() +
                m.normalizer->epsilon;
  }
}

std::unique_ptr<episode::PolicyState> OnnxPolicy::NewEpisode() const {
  auto s = std::make_unique<OnnxState>();
  const int n = builder_.num_dofs();
  s->workspace = files_.model->NewWorkspace();
  s->obs = Eigen::VectorXd::Zero(builder_.size());
  s->raw = s->action = s->previous_action = Eigen::VectorXd::Zero(n);
  s->previous_targets = q_default_net_;
  return s;
}

void OnnxPolicy::Act(episode::PolicyState& state, const sim::RobotState& observed,
                     const episode::CommandSample& command,
                     std::vector<sim::JointCommand>* out) const {
  auto& s = static_cast<OnnxState&>(state);
  const PolicyManifest& m = files_.manifest;
  const int n = builder_.num_dofs();
  if (s.first_step) s.previous_positions.resize(n);
  if (s.first_step) {
    for (int i = 0; i < n; ++i) s.previous_positions[i] = observed.q[map_[i]];
  }
  builder_.Build(observed,
                 {command, &s.previous_action, &s.previous_targets, &s.previous_positions},
                 s.obs.data());
  for (int i = 0; i < n; ++i) s.previous_positions[i] = observed.q[map_[i]];
  s.first_step = false;
  if (m.normalizer) s.obs = (s.obs - norm_mean_).cwiseQuotient(norm_div_);
  files_.model->Evaluate(s.workspace, s.obs.data(), s.raw.data());
  s.action = s.raw.cwiseMax(-m.clip_actions).cwiseMin(m.clip_actions);
  out->resize(n);
  if (m.action == ActionMeaning::kPositionOffset) {
    s.previous_targets = q_default_net_ + m.action_scale * s.action;
    for (int i = 0; i < n; ++i) {
      const int j = map_[i];
      (*out)[j] = {s.previous_targets[i], 0.0, kp_[j], kd_[j], 0.0};
    }
  } else {
    for (int i = 0; i < n; ++i) {
      const int j = map_[i];
      (*out)[j] = {0.0, 0.0, 0.0, 0.0, m.action_scale * s.action[i]};
    }
  }
  for (int j = 0; j < n; ++j) {
    (*out)[j].torque_limit_Nm = torque_limit_[j];
    (*out)[j].velocity_cutoff = m.velocity_cutoff;
  }
  s.previous_action = s.action;
}

void RegisterOnnxBackend() {
  episode::RegisterPolicyBackend(
      "onnx", [](const episode::PolicySpec& spec, const sim::RobotModel& robot) {
        return std::unique_ptr<episode::Policy>(new OnnxPolicy(spec, robot));
      });
}

}  // namespace solobench::policy

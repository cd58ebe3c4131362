#include "harness/policy/onnx_policy.h"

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
  files.model = OnnxModel::Load(m.model_path, m.observation_width());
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

}  // namespace

OnnxPolicy::OnnxPolicy(const episode::PolicySpec& spec, const sim::RobotModel& robot)
    : OnnxPolicy(FilesFor(spec), robot) {
  if (spec.kp_Nm_per_rad > 0 && manifest().action == ActionMeaning::kPositionOffset)
    kp_ = spec.kp_Nm_per_rad;
  if (spec.kd_Nm_s_per_rad > 0 && manifest().action == ActionMeaning::kPositionOffset)
    kd_ = spec.kd_Nm_s_per_rad;
}

OnnxPolicy::OnnxPolicy(PolicyFiles files, const sim::RobotModel& robot)
    : files_(Checked(std::move(files), robot)),
      builder_(files_.manifest.observation, ManifestDefaultPose(files_.manifest, robot),
               files_.manifest.clip_observations),
      q_default_(ManifestDefaultPose(files_.manifest, robot)) {
  const OnnxModel& model = *files_.model;
  if (model.input_width() != builder_.size())
    throw std::runtime_error(model.file().string() + ": input '" + model.input_name() + "' has " +
                             std::to_string(model.input_width()) + " values, the manifest's " +
                             "observation has " + std::to_string(builder_.size()));
  if (model.output_width() != robot.num_dofs())
    throw std::runtime_error(model.file().string() + ": output '" + model.output_name() + "' has " +
                             std::to_string(model.output_width()) + " values, " + robot.spec.name +
                             " has " + std::to_string(robot.num_dofs()) + " joints");
  if (files_.manifest.action == ActionMeaning::kPositionOffset) {
    kp_ = files_.manifest.kp_Nm_per_rad;
    kd_ = files_.manifest.kd_Nm_s_per_rad;
  }
}

std::unique_ptr<episode::PolicyState> OnnxPolicy::NewEpisode() const {
  auto s = std::make_unique<OnnxState>();
  const int n = builder_.num_dofs();
  s->workspace = files_.model->NewWorkspace();
  s->obs = Eigen::VectorXd::Zero(builder_.size());
  s->raw = s->action = s->previous_action = Eigen::VectorXd::Zero(n);
  s->previous_targets = q_default_;
  return s;
}

void OnnxPolicy::Act(episode::PolicyState& state, const sim::RobotState& observed,
                     const episode::CommandSample& command,
                     std::vector<sim::JointCommand>* out) const {
  auto& s = static_cast<OnnxState&>(state);
  const PolicyManifest& m = files_.manifest;
  if (s.first_step) s.previous_positions = observed.q;
  builder_.Build(observed,
                 {command, &s.previous_action, &s.previous_targets, &s.previous_positions},
                 s.obs.data());
  s.previous_positions = observed.q;
  s.first_step = false;
  files_.model->Evaluate(s.workspace, s.obs.data(), s.raw.data());
  s.action = s.raw.cwiseMax(-m.clip_actions).cwiseMin(m.clip_actions);
  const int n = builder_.num_dofs();
  out->resize(n);
  if (m.action == ActionMeaning::kPositionOffset) {
    s.previous_targets = q_default_ + m.action_scale * s.action;
    for (int j = 0; j < n; ++j) (*out)[j] = {s.previous_targets[j], 0.0, kp_, kd_, 0.0};
  } else {
    for (int j = 0; j < n; ++j) (*out)[j] = {0.0, 0.0, 0.0, 0.0, m.action_scale * s.action[j]};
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

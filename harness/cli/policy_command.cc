// `solobench policy info FILE` and `solobench policy eval FILE --obs OBS.json`: look inside a
// trained policy (an .onnx network, or its manifest) without running an episode.
//
// FILE is a manifest (.json) or an .onnx; for an .onnx the manifest policy.json beside it is
// read when there is one (onnx_policy.h).
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "harness/cli/cli.h"
#include "harness/policy/onnx_policy.h"
#include "reports/text_table.h"

namespace solobench::cli {

namespace {

namespace fs = std::filesystem;
using reports::Fmt;
using reports::TextTable;

std::string ShapeText(const std::vector<int64_t>& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

// The manifest (when there is one) and the network; `width` fills a symbolic input width when
// there is no manifest.
struct Loaded {
  std::optional<policy::PolicyManifest> manifest;
  std::shared_ptr<const policy::OnnxModel> model;
};

Loaded Load(const fs::path& file, int width = -1) {
  std::error_code ec;
  if (file.extension() == ".json" || fs::exists(policy::ManifestPathFor(file), ec)) {
    policy::PolicyFiles f = policy::LoadPolicyFiles(file);
    return {std::move(f.manifest), f.model};
  }
  return {std::nullopt, policy::OnnxModel::Load(file, width)};
}

std::string ScaleText(const std::vector<double>& scale) {
  std::string out;
  for (double s : scale) out += (out.empty() ? "" : ", ") + Fmt("%g", s);
  return scale.size() == 1 ? out : "[" + out + "]";
}

void PrintInfo(const fs::path& file) {
  const Loaded l = Load(file);
  const policy::OnnxModel& m = *l.model;
  std::cout << "model: " << m.file().string() << " (opset " << m.opset()
            << (m.producer().empty() ? "" : ", producer " + m.producer()) << ")\n"
            << "input: " << m.input_name() << " [1, " << m.input_width() << "]\n"
            << "output: " << m.output_name() << " " << ShapeText(m.output_shape()) << "\n\n";
  TextTable layers({"#", "node", "op", "output shape", "detail"});
  layers.SetAlign(1, TextTable::Align::kLeft);
  layers.SetAlign(2, TextTable::Align::kLeft);
  layers.SetAlign(4, TextTable::Align::kLeft);
  for (size_t i = 0; i < m.layers().size(); ++i) {
    const auto& layer = m.layers()[i];
    layers.AddRow({std::to_string(i), layer.node, layer.op, ShapeText(layer.output_shape),
                   layer.detail + (layer.folded ? (layer.detail.empty() ? "" : ", ") +
                                                      std::string("folded at load")
                                                : "")});
  }
  layers.Print(std::cout);
  if (!l.manifest) {
    std::cout << "\nno manifest (" << policy::ManifestPathFor(file).string() << ")\n";
    return;
  }
  const policy::PolicyManifest& p = *l.manifest;
  std::cout << "\nmanifest: " << p.path.string() << "\n"
            << "robot " << p.robot << ", gait " << p.gait << ", " << Fmt("%g", p.control_hz)
            << " Hz, " << p.num_dofs() << " joints\n\n"
            << "observation (" << p.observation_width() << " values, clipped to ±"
            << Fmt("%g", p.clip_observations) << "):\n";
  TextTable obs({"term", "index", "values", "scale"});
  obs.SetAlign(3, TextTable::Align::kLeft);
  const auto layout = policy::ObservationLayout(p.observation, p.num_dofs());
  for (size_t i = 0; i < layout.size(); ++i) {
    const auto& s = layout[i];
    obs.AddRow({s.name, std::to_string(s.begin) + "-" + std::to_string(s.end - 1),
                std::to_string(s.end - s.begin), ScaleText(p.observation[i].scale)});
  }
  obs.Print(std::cout);
  const std::string clip = "clip(a, ±" + Fmt("%g", p.clip_actions) + ")";
  if (p.action == policy::ActionMeaning::kPositionOffset) {
    std::cout << "\naction: position_offset: q* = q_default + " << Fmt("%g", p.action_scale)
              << " · " << clip << ", PD kp " << Fmt("%g", p.kp_Nm_per_rad) << " N·m/rad, kd "
              << Fmt("%g", p.kd_Nm_s_per_rad) << " N·m·s/rad\n";
  } else {
    std::cout << "\naction: torque: tau = " << Fmt("%g", p.action_scale) << " · " << clip
              << " N·m, kp = kd = 0\n";
  }
  std::cout << "default pose: " << (p.default_pose_rad.empty() ? "robot.json's" : "the manifest's")
            << "\n";
}

void PrintEval(const fs::path& file, const fs::path& obs_file) {
  std::ifstream in(obs_file);
  if (!in) throw std::runtime_error(obs_file.string() + ": cannot read");
  nlohmann::json rows;
  try {
    rows = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(obs_file.string() + ": expected JSON, got a parse error: " + e.what());
  }
  if (rows.is_array() && !rows.empty() && rows[0].is_number()) rows = {rows};  // one vector
  if (!rows.is_array() || rows.empty() || !rows[0].is_array())
    throw std::runtime_error(obs_file.string() + ": expected a JSON array of observation vectors");
  const Loaded l = Load(file, static_cast<int>(rows[0].size()));
  const policy::OnnxModel& m = *l.model;
  auto ws = m.NewWorkspace();
  Eigen::VectorXd obs(m.input_width()), y(m.output_width());
  for (size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    bool ok = row.is_array() && static_cast<int>(row.size()) == m.input_width();
    for (size_t i = 0; ok && i < row.size(); ++i) ok = row[i].is_number();
    if (!ok)
      throw std::runtime_error(obs_file.string() + ": /" + std::to_string(r) + ": expected " +
                               std::to_string(m.input_width()) + " numbers, got " + row.dump());
    for (int i = 0; i < m.input_width(); ++i) obs[i] = row[i].get<double>();
    m.Evaluate(ws, obs.data(), y.data());
    std::string line = "[";
    char buf[32];
    for (int i = 0; i < y.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.9g", y[i]);
      line += (i ? ", " : "") + std::string(buf);
    }
    std::cout << line << "]\n";
  }
}

}  // namespace

void AddPolicyCommand(CLI::App& app, const GlobalOptions& /*global*/, int& exit_code) {
  auto* cmd = app.add_subcommand("policy", "Inspect or evaluate a trained policy network");
  cmd->require_subcommand(1);

  auto* info = cmd->add_subcommand(
      "info", "Inputs, outputs, layers, the manifest's observation layout and action meaning");
  auto info_file = std::make_shared<std::string>();
  info->add_option("file", *info_file, "policy manifest (.json) or network (.onnx)")
      ->required()
      ->check(CLI::ExistingFile);
  info->callback([&exit_code, info_file] {
    PrintInfo(*info_file);
    exit_code = 0;
  });

  auto* eval = cmd->add_subcommand(
      "eval", "Print the network's raw outputs for given observations, one JSON array per line");
  auto eval_file = std::make_shared<std::string>();
  auto obs_file = std::make_shared<std::string>();
  eval->add_option("file", *eval_file, "policy manifest (.json) or network (.onnx)")
      ->required()
      ->check(CLI::ExistingFile);
  eval->add_option("--obs", *obs_file, "JSON array of observation vectors")
      ->required()
      ->check(CLI::ExistingFile);
  eval->callback([&exit_code, eval_file, obs_file] {
    PrintEval(*eval_file, *obs_file);
    exit_code = 0;
  });
}

}  // namespace solobench::cli

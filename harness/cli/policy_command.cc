// `solobench policy info FILE` and `solobench policy eval FILE --obs OBS.json`: look inside a
// trained policy (an .onnx network, or its manifest) without running an episode.
//
// FILE is a manifest (.json) or an .onnx; for an .onnx the manifest policy.json beside it is
// read when there is one (onnx_policy.h). A solobench tg policy file (the shipped policies,
// tg_policy.h) is read as one: info prints its gait schedule, TG parameters, feedback layout and
// provenance; eval prints its feedback's raw outputs for raw inputs (the actor observation, then
// sin and cos of the TG phase), which is all of it that is a function of the inputs alone.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "harness/cli/cli.h"
#include "harness/core/json_reader.h"
#include "harness/policy/onnx_policy.h"
#include "harness/policy/tg_policy.h"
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

// A per-joint value as written: "5", or "HFE 5, KFE 6" (each joint takes its last match).
std::string PerJointText(const policy::PerJoint& v) {
  if (v.uniform()) return Fmt("%g", v.value);
  std::string out;
  for (const auto& [part, x] : v.patterns)
    out += (out.empty() ? "" : ", ") + ("'" + part + "' ") + Fmt("%g", x);
  return out;
}

// The tg policy in `file` when it is one rather than an ONNX manifest (both are JSON): the
// file is parsed once and read from that parse.
std::optional<policy::TgPolicyParams> TgPolicyIn(const fs::path& file) {
  if (file.extension() != ".json") return std::nullopt;
  std::string error;
  core::Json j;
  try {
    j = core::ParseJson(core::ReadText(file.string(), &error));
  } catch (const core::JsonTextError&) {
    return std::nullopt;  // not JSON at all: the manifest reader says why
  }
  if (!j.is_object() || j.value("format", "") != "solobench-tg-policy") return std::nullopt;
  try {
    return policy::TgParamsFromJson(j);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

std::string Range(int begin, int count) {
  return count == 1 ? std::to_string(begin)
                    : std::to_string(begin) + "-" + std::to_string(begin + count - 1);
}

void PrintTgInfo(const fs::path& file, const policy::TgPolicyParams& p) {
  const int n = static_cast<int>(p.joint_order.size());
  const auto j = policy::TgParamsToJson(p);
  std::cout << "tg policy: " << file.string() << "\n"
            << "robot " << p.robot << ", gait " << policy::ToString(p.gait) << ", foot space "
            << policy::ToString(p.tg.foot_space) << ", " << n << " joints\n"
            << "schedule: lag behind FL (cycles) FL " << Fmt("%g", p.shape.phase_offset[0])
            << ", FR " << Fmt("%g", p.shape.phase_offset[1]) << ", HL "
            << Fmt("%g", p.shape.phase_offset[2]) << ", HR " << Fmt("%g", p.shape.phase_offset[3])
            << "; duty factor " << Fmt("%g", p.shape.duty_factor) << "\n\n";
  TextTable tg({"tg parameter", "value"});
  tg.SetAlign(0, TextTable::Align::kLeft);
  for (const auto& [name, value] : j.at("tg").items())
    if (value.is_number()) tg.AddRow({name, Fmt("%.6g", value.get<double>())});
  tg.Print(std::cout);

  std::cout << "\nfeedback: " << p.num_outputs() << " outputs × " << p.num_inputs() << " inputs, "
            << (p.feedback_bias.size() ? "with" : "without")
            << " a bias; inputs normalized (mean, std) and clipped to ±5\n";
  TextTable in({"input", "index", "values"});
  in.SetAlign(0, TextTable::Align::kLeft);
  in.AddRow({"base quaternion (x, y, z, w)", Range(0, 4), "4"});
  in.AddRow({"commands (vx m/s, yaw rate rad/s)", Range(4, 2), "2"});
  in.AddRow({"q - q_default (rad)", Range(6, n), std::to_string(n)});
  in.AddRow({"dq (rad/s)", Range(6 + n, n), std::to_string(n)});
  in.AddRow({"previous targets - q_default (rad)", Range(6 + 2 * n, n), std::to_string(n)});
  in.AddRow({"TG phase (sin, cos of 2π·phase)", Range(6 + 3 * n, 2), "2"});
  in.Print(std::cout);
  const auto& mod = j.at("modulation");
  std::string scales;
  for (const auto& [name, value] : mod.items())
    scales += (scales.empty() ? "" : ", ") + name + " " + Fmt("%g", value.get<double>());
  std::cout << "\noutputs (each clipped to ±1): " << Range(0, n)
            << " joint target offsets in joint order, times " << Fmt("%g", p.feedback_scale_rad)
            << " rad; " << Range(n, policy::kNumModulations)
            << " TG modulations Δf, Δstride, Δlift, Δturn, times their scales (" << scales << ")\n"
            << "joint order: ";
  for (int i = 0; i < n; ++i) std::cout << (i ? ", " : "") << p.joint_order[i];
  std::cout << "\nPD: kp " << Fmt("%g", p.kp_Nm_per_rad) << " N·m/rad, kd "
            << Fmt("%g", p.kd_Nm_s_per_rad) << " N·m·s/rad\n";
  const auto& pv = p.provenance;
  if (pv.is_object() && !pv.empty()) {
    std::cout << "\nprovenance:";
    for (const char* key :
         {"trainer", "seed", "iteration", "eval_reward", "wall_s", "git_commit", "git_dirty"})
      if (pv.contains(key)) std::cout << "\n  " << key << ": " << pv[key].dump();
    if (pv.contains("command") && pv["command"].is_string())
      std::cout << "\n  command: " << pv["command"].get<std::string>();
    std::cout << "\n";
  }
}

// The --obs file: a JSON array of observation vectors, or a single vector (Row checks each).
nlohmann::json ReadObservations(const fs::path& obs_file) {
  nlohmann::json rows = core::ReadJsonFile(obs_file.string());
  if (rows.is_array() && !rows.empty() && rows[0].is_number()) rows = {rows};  // one vector
  if (!rows.is_array() || rows.empty() || !rows[0].is_array())
    throw std::runtime_error(obs_file.string() + ": expected a JSON array of observation vectors");
  return rows;
}

Eigen::VectorXd Row(const nlohmann::json& rows, size_t r, int width, const fs::path& obs_file) {
  const auto& row = rows[r];
  bool ok = row.is_array() && static_cast<int>(row.size()) == width;
  for (size_t i = 0; ok && i < row.size(); ++i) ok = row[i].is_number();
  if (!ok)
    throw std::runtime_error(obs_file.string() + ": /" + std::to_string(r) + ": expected " +
                             std::to_string(width) + " numbers, got " + row.dump());
  Eigen::VectorXd v(width);
  for (int i = 0; i < width; ++i) v[i] = row[i].get<double>();
  return v;
}

void PrintVector(const Eigen::VectorXd& y) {
  std::string line = "[";
  char buf[32];
  for (int i = 0; i < y.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", y[i]);
    line += (i ? ", " : "") + std::string(buf);
  }
  std::cout << line << "]\n";
}

void PrintInfo(const fs::path& file) {
  if (const auto tg = TgPolicyIn(file)) return PrintTgInfo(file, *tg);
  const Loaded l = Load(file);
  const policy::OnnxModel& m = *l.model;
  std::cout << "model: " << m.file().string() << " (opset " << m.opset()
            << (m.producer().empty() ? "" : ", producer " + m.producer()) << ")\n"
            << "input: " << m.input_name() << " [1, " << m.input_width() << "]\n"
            << "output: " << m.output_name() << " " << ShapeText(m.output_shape()) << "\n";
  for (const auto& [in, out] : m.state())
    std::cout << "recurrent state: " << in << " -> " << out << " (zeros at an episode's start)\n";
  std::cout << "\n";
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
              << " · " << clip << ", PD kp " << PerJointText(p.kp_Nm_per_rad) << " N·m/rad, kd "
              << PerJointText(p.kd_Nm_s_per_rad) << " N·m·s/rad\n";
  } else {
    std::cout << "\naction: torque: tau = " << Fmt("%g", p.action_scale) << " · " << clip
              << " N·m, kp = kd = 0\n";
  }
  std::cout << "torque limit: "
            << (p.torque_limit_Nm ? PerJointText(*p.torque_limit_Nm) +
                                        " N·m (the manifest's; the motors' where lower)"
                                  : std::string("the robot's motors"))
            << "; velocity-limit cutoff " << (p.velocity_cutoff ? "on" : "off") << "\n"
            << "default pose: " << (p.default_pose_rad.empty() ? "robot.json's" : "the manifest's")
            << "\njoint order (the network's): ";
  for (int i = 0; i < p.num_dofs(); ++i) std::cout << (i ? ", " : "") << p.joint_order[i];
  std::cout << "\n\nlayout:\n";
  for (const auto& line : policy::DescribeLayout(p)) std::cout << "  " << line << "\n";
}

void PrintEval(const fs::path& file, const fs::path& obs_file) {
  const nlohmann::json rows = ReadObservations(obs_file);
  if (const auto tg = TgPolicyIn(file)) {
    for (size_t r = 0; r < rows.size(); ++r)
      PrintVector(policy::FeedbackOutputs(*tg, Row(rows, r, tg->num_inputs(), obs_file)));
    return;
  }
  const Loaded l = Load(file, static_cast<int>(rows[0].size()));
  const policy::OnnxModel& m = *l.model;
  auto ws = m.NewWorkspace();
  Eigen::VectorXd y(m.output_width());
  for (size_t r = 0; r < rows.size(); ++r) {
    const Eigen::VectorXd obs = Row(rows, r, m.input_width(), obs_file);
    m.Evaluate(ws, obs.data(), y.data());
    PrintVector(y);
  }
}

}  // namespace

void AddPolicyCommand(CLI::App& app, const GlobalOptions& /*global*/, int& exit_code) {
  auto* cmd = app.add_subcommand("policy", "Inspect or evaluate a trained policy network");
  cmd->require_subcommand(1);

  auto* info = cmd->add_subcommand(
      "info", "Inputs, outputs, layers, the manifest's observation layout and action meaning");
  auto info_file = std::make_shared<std::string>();
  info->add_option("file", *info_file, "policy manifest (.json), network (.onnx) or tg policy file")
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
  eval->add_option("file", *eval_file, "policy manifest (.json), network (.onnx) or tg policy file")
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

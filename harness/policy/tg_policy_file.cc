// The tg policy's parameter file: JSON in and out (the format is in tg_policy.h).
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "harness/core/json_reader.h"
#include "harness/core/output_file.h"
#include "harness/policy/tg_fields.h"
#include "harness/policy/tg_policy.h"

namespace solobench::policy {

namespace {

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd ToEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

template <typename T>
T Field(const nlohmann::ordered_json& j, const char* key, const char* where) {
  if (!j.contains(key))
    throw std::runtime_error(std::string("tg policy: missing field ") + where + "." + key);
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("tg policy: bad field ") + where + "." + key + ": " +
                             e.what());
  }
}

// Which files carry a field: every one; those since the feedback loops (absent in older files:
// the default, off); cartesian ones only (required there, never written otherwise); those that
// set it (written only when not 0, so files without it keep their text).
enum class Presence { kAlways, kSinceLoops, kCartesian, kWhenSet };

template <typename Params>
struct NumberField {
  const char* name;
  double Params::*member;
  Presence presence;
};

// In the order files hold them.
constexpr NumberField<TgParams> kTgFields[] = {
    {"frequency_hz", &TgParams::frequency_hz, Presence::kAlways},
    {"stride_rad", &TgParams::stride_rad, Presence::kAlways},
    {"stride_per_mps", &TgParams::stride_per_mps, Presence::kAlways},
    {"lift_rad", &TgParams::lift_rad, Presence::kAlways},
    {"turn_per_radps", &TgParams::turn_per_radps, Presence::kAlways},
    {"waist_rad", &TgParams::waist_rad, Presence::kAlways},
    {"crouch_rad", &TgParams::crouch_rad, Presence::kAlways},
    {"heading_gain", &TgParams::heading_gain, Presence::kSinceLoops},
    {"speed_kp", &TgParams::speed_kp, Presence::kSinceLoops},
    {"speed_ki", &TgParams::speed_ki, Presence::kSinceLoops},
    {"waist_twist_per_radps", &TgParams::waist_twist_per_radps, Presence::kSinceLoops},
    {"odometry_scale", &TgParams::odometry_scale, Presence::kSinceLoops},
    {"stride_per_turn_radps", &TgParams::stride_per_turn_radps, Presence::kWhenSet},
    {"stance_hold", &TgParams::stance_hold, Presence::kWhenSet},
    {"step_m", &TgParams::step_m, Presence::kCartesian},
    {"step_gain", &TgParams::step_gain, Presence::kCartesian},
    {"lift_m", &TgParams::lift_m, Presence::kCartesian},
    {"turn_gain", &TgParams::turn_gain, Presence::kCartesian},
    {"crouch_m", &TgParams::crouch_m, Presence::kCartesian},
    {"level_gain", &TgParams::level_gain, Presence::kCartesian},
};
constexpr NumberField<ModulationScales> kModulationFields[] = {
    {"frequency_hz", &ModulationScales::frequency_hz, Presence::kAlways},
    {"stride_rad", &ModulationScales::stride_rad, Presence::kAlways},
    {"lift_rad", &ModulationScales::lift_rad, Presence::kAlways},
    {"turn_rad", &ModulationScales::turn_rad, Presence::kAlways},
    {"step_m", &ModulationScales::step_m, Presence::kCartesian},
    {"lift_m", &ModulationScales::lift_m, Presence::kCartesian},
    {"turn_m", &ModulationScales::turn_m, Presence::kCartesian},
};

template <typename Params, size_t N>
void WriteFields(const Params& p, const NumberField<Params> (&fields)[N], bool cartesian,
                 nlohmann::ordered_json* j) {
  for (const auto& f : fields) {
    if (f.presence == Presence::kCartesian && !cartesian) continue;
    if (f.presence == Presence::kWhenSet && p.*f.member == 0) continue;
    (*j)[f.name] = p.*f.member;
  }
}

template <typename Params, size_t N>
void ReadFields(const nlohmann::ordered_json& j, const NumberField<Params> (&fields)[N],
                bool cartesian, const char* where, Params* p) {
  for (const auto& f : fields) {
    if (f.presence == Presence::kCartesian && !cartesian) continue;
    if ((f.presence == Presence::kSinceLoops || f.presence == Presence::kWhenSet) &&
        !j.contains(f.name))
      continue;
    p->*f.member = Field<double>(j, f.name, where);
  }
}

}  // namespace

void SetTgParam(TgParams* tg, const std::string& name, double value) {
  for (const auto& f : kTgFields) {
    if (name == f.name) {
      tg->*f.member = value;
      return;
    }
  }
  throw std::invalid_argument("unknown tg parameter '" + name +
                              "' (allowed: " + core::Join(TgParamNames(), ", ") + ")");
}

const std::vector<std::string>& TgParamNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& f : kTgFields) out.push_back(f.name);
    return out;
  }();
  return names;
}

nlohmann::ordered_json GaitShapeToJson(const GaitShape& shape) {
  nlohmann::ordered_json j = {{"phase_offset_cycle", shape.phase_offset},
                              {"duty_factor", shape.duty_factor}};
  // Written only when used, so the files made before it keep their text.
  if (shape.turn_phase_shift[0] != 0 || shape.turn_phase_shift[1] != 0)
    j["turn_phase_shift_cycle_per_radps"] = shape.turn_phase_shift;
  return j;
}

GaitShape GaitShapeFromJson(const nlohmann::ordered_json& j, const std::string& file,
                            const std::string& ptr) {
  core::JsonReader r(file);
  GaitShape g;
  core::ReadObject(r, j, ptr, g);
  r.ThrowIfErrors<std::invalid_argument>();
  return g;
}

nlohmann::ordered_json TgParamsToJson(const TgPolicyParams& p) {
  nlohmann::ordered_json j;
  j["format"] = "solobench-tg-policy";
  j["robot"] = p.robot;
  j["gait"] = ToString(p.gait);
  j["joint_order"] = p.joint_order;
  j["gait_shape"] = GaitShapeToJson(p.shape);
  const bool cartesian = p.tg.foot_space == FootSpace::kCartesian;
  j["tg"] = {{"foot_space", ToString(p.tg.foot_space)}};
  WriteFields(p.tg, kTgFields, cartesian, &j["tg"]);
  j["modulation"] = nlohmann::ordered_json::object();
  WriteFields(p.modulation, kModulationFields, cartesian, &j["modulation"]);
  j["feedback_scale_rad"] = p.feedback_scale_rad;
  std::vector<double> m;
  for (int r = 0; r < p.feedback.rows(); ++r)
    for (int c = 0; c < p.feedback.cols(); ++c) m.push_back(p.feedback(r, c));
  j["feedback"] = {{"rows", p.feedback.rows()}, {"cols", p.feedback.cols()}, {"matrix", m}};
  // Written only where there is a bias, so files trained without one keep their text.
  if (p.feedback_bias.size() != 0) j["feedback"]["bias"] = ToStd(p.feedback_bias);
  j["normalizer"] = {{"mean", ToStd(p.obs_mean)}, {"std", ToStd(p.obs_std)}};
  j["pd"] = {{"kp_Nm_per_rad", p.kp_Nm_per_rad}, {"kd_Nm_s_per_rad", p.kd_Nm_s_per_rad}};
  j["provenance"] = p.provenance;
  return j;
}

TgPolicyParams TgParamsFromJson(const nlohmann::ordered_json& j) {
  if (!j.is_object() || j.value("format", "") != "solobench-tg-policy")
    throw std::runtime_error("tg policy: not a solobench-tg-policy file");
  TgPolicyParams p;
  p.robot = Field<std::string>(j, "robot", "");
  p.gait = ParseGait(Field<std::string>(j, "gait", ""));
  p.joint_order = Field<std::vector<std::string>>(j, "joint_order", "");
  if (!j.contains("gait_shape")) throw std::runtime_error("tg policy: missing field gait_shape");
  try {
    p.shape = GaitShapeFromJson(j["gait_shape"], "tg policy", "/gait_shape");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  const auto& tg = j.at("tg");
  // Files from before the cartesian foot space have no foot_space: joint space.
  if (tg.contains("foot_space")) {
    try {
      p.tg.foot_space = ParseFootSpace(Field<std::string>(tg, "foot_space", "tg"));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("tg policy: tg.foot_space: ") + e.what());
    }
  }
  const bool cartesian = p.tg.foot_space == FootSpace::kCartesian;
  ReadFields(tg, kTgFields, cartesian, "tg", &p.tg);
  ReadFields(j.at("modulation"), kModulationFields, cartesian, "modulation", &p.modulation);
  p.feedback_scale_rad = Field<double>(j, "feedback_scale_rad", "");
  const auto& fb = j.at("feedback");
  const int rows = Field<int>(fb, "rows", "feedback"), cols = Field<int>(fb, "cols", "feedback");
  const auto m = Field<std::vector<double>>(fb, "matrix", "feedback");
  if (rows < 0 || cols < 0 || m.size() != static_cast<size_t>(rows) * cols)
    throw std::runtime_error("tg policy: feedback.matrix must hold rows × cols values");
  p.feedback.resize(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) p.feedback(r, c) = m[static_cast<size_t>(r) * cols + c];
  if (fb.contains("bias")) {
    p.feedback_bias = ToEigen(Field<std::vector<double>>(fb, "bias", "feedback"));
    if (p.feedback_bias.size() != rows)
      throw std::runtime_error("tg policy: feedback.bias must hold rows values");
  }
  const auto& nz = j.at("normalizer");
  p.obs_mean = ToEigen(Field<std::vector<double>>(nz, "mean", "normalizer"));
  p.obs_std = ToEigen(Field<std::vector<double>>(nz, "std", "normalizer"));
  if (p.obs_mean.size() != cols || p.obs_std.size() != cols)
    throw std::runtime_error("tg policy: normalizer mean/std must have feedback.cols values");
  const auto& pd = j.at("pd");
  p.kp_Nm_per_rad = Field<double>(pd, "kp_Nm_per_rad", "pd");
  p.kd_Nm_s_per_rad = Field<double>(pd, "kd_Nm_s_per_rad", "pd");
  if (j.contains("provenance")) p.provenance = j.at("provenance");
  return p;
}

void SaveTgPolicy(const TgPolicyParams& p, const std::filesystem::path& file) {
  core::WriteFileAtomically(file, TgParamsToJson(p).dump(1) + "\n");
}

TgPolicyParams LoadTgPolicy(const std::filesystem::path& file) {
  const core::Json doc = core::ReadJsonFile(file.string());
  try {
    return TgParamsFromJson(doc);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace solobench::policy

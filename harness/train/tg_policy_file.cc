// The tg policy's parameter file: JSON in and out (the format is in tg_policy.h).
#include <fstream>
#include <stdexcept>

#include "harness/train/tg_policy.h"

namespace solobench::train {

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

}  // namespace

nlohmann::ordered_json TgParamsToJson(const TgPolicyParams& p) {
  nlohmann::ordered_json j;
  j["format"] = "solobench-tg-policy";
  j["robot"] = p.robot;
  j["gait"] = ToString(p.gait);
  j["joint_order"] = p.joint_order;
  j["gait_shape"] = {{"phase_offset_cycle", p.shape.phase_offset},
                     {"duty_factor", p.shape.duty_factor}};
  j["tg"] = {{"foot_space", ToString(p.tg.foot_space)},
             {"frequency_hz", p.tg.frequency_hz},
             {"stride_rad", p.tg.stride_rad},
             {"stride_per_mps", p.tg.stride_per_mps},
             {"lift_rad", p.tg.lift_rad},
             {"turn_per_radps", p.tg.turn_per_radps},
             {"waist_rad", p.tg.waist_rad},
             {"crouch_rad", p.tg.crouch_rad},
             {"heading_gain", p.tg.heading_gain},
             {"speed_kp", p.tg.speed_kp},
             {"speed_ki", p.tg.speed_ki},
             {"waist_twist_per_radps", p.tg.waist_twist_per_radps},
             {"odometry_scale", p.tg.odometry_scale}};
  j["modulation"] = {{"frequency_hz", p.modulation.frequency_hz},
                     {"stride_rad", p.modulation.stride_rad},
                     {"lift_rad", p.modulation.lift_rad},
                     {"turn_rad", p.modulation.turn_rad}};
  if (p.tg.foot_space == FootSpace::kCartesian) {
    j["tg"]["step_m"] = p.tg.step_m;
    j["tg"]["step_gain"] = p.tg.step_gain;
    j["tg"]["lift_m"] = p.tg.lift_m;
    j["tg"]["turn_gain"] = p.tg.turn_gain;
    j["tg"]["crouch_m"] = p.tg.crouch_m;
    j["tg"]["level_gain"] = p.tg.level_gain;

    j["modulation"]["step_m"] = p.modulation.step_m;
    j["modulation"]["lift_m"] = p.modulation.lift_m;
    j["modulation"]["turn_m"] = p.modulation.turn_m;
  }
  j["feedback_scale_rad"] = p.feedback_scale_rad;
  std::vector<double> m;
  for (int r = 0; r < p.feedback.rows(); ++r)
    for (int c = 0; c < p.feedback.cols(); ++c) m.push_back(p.feedback(r, c));
  j["feedback"] = {{"rows", p.feedback.rows()}, {"cols", p.feedback.cols()}, {"matrix", m}};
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
  const auto& gs = j.at("gait_shape");
  const auto off = Field<std::vector<double>>(gs, "phase_offset_cycle", "gait_shape");
  if (off.size() != 4) throw std::runtime_error("tg policy: gait_shape.phase_offset_cycle: 4");
  std::copy(off.begin(), off.end(), p.shape.phase_offset.begin());
  p.shape.duty_factor = Field<double>(gs, "duty_factor", "gait_shape");
  const auto& tg = j.at("tg");
  p.tg.frequency_hz = Field<double>(tg, "frequency_hz", "tg");
  p.tg.stride_rad = Field<double>(tg, "stride_rad", "tg");
  p.tg.stride_per_mps = Field<double>(tg, "stride_per_mps", "tg");
  p.tg.lift_rad = Field<double>(tg, "lift_rad", "tg");
  p.tg.turn_per_radps = Field<double>(tg, "turn_per_radps", "tg");
  p.tg.waist_rad = Field<double>(tg, "waist_rad", "tg");
  p.tg.crouch_rad = Field<double>(tg, "crouch_rad", "tg");
  // Feedback loops added after the first policies were shipped: absent means off.
  if (tg.contains("heading_gain")) p.tg.heading_gain = Field<double>(tg, "heading_gain", "tg");
  if (tg.contains("speed_kp")) p.tg.speed_kp = Field<double>(tg, "speed_kp", "tg");
  if (tg.contains("speed_ki")) p.tg.speed_ki = Field<double>(tg, "speed_ki", "tg");
  if (tg.contains("odometry_scale"))
    p.tg.odometry_scale = Field<double>(tg, "odometry_scale", "tg");
  if (tg.contains("waist_twist_per_radps"))
    p.tg.waist_twist_per_radps = Field<double>(tg, "waist_twist_per_radps", "tg");
  const auto& mod = j.at("modulation");
  p.modulation.frequency_hz = Field<double>(mod, "frequency_hz", "modulation");
  p.modulation.stride_rad = Field<double>(mod, "stride_rad", "modulation");
  p.modulation.lift_rad = Field<double>(mod, "lift_rad", "modulation");
  p.modulation.turn_rad = Field<double>(mod, "turn_rad", "modulation");
  // Cartesian foot space came later still: files without it are joint space.
  if (tg.contains("foot_space")) {
    try {
      p.tg.foot_space = ParseFootSpace(Field<std::string>(tg, "foot_space", "tg"));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("tg policy: tg.foot_space: ") + e.what());
    }
  }
  if (p.tg.foot_space == FootSpace::kCartesian) {
    p.tg.step_m = Field<double>(tg, "step_m", "tg");
    p.tg.step_gain = Field<double>(tg, "step_gain", "tg");
    p.tg.lift_m = Field<double>(tg, "lift_m", "tg");
    p.tg.turn_gain = Field<double>(tg, "turn_gain", "tg");
    p.tg.crouch_m = Field<double>(tg, "crouch_m", "tg");
    p.tg.level_gain = Field<double>(tg, "level_gain", "tg");
    p.modulation.step_m = Field<double>(mod, "step_m", "modulation");
    p.modulation.lift_m = Field<double>(mod, "lift_m", "modulation");
    p.modulation.turn_m = Field<double>(mod, "turn_m", "modulation");
  }
  p.feedback_scale_rad = Field<double>(j, "feedback_scale_rad", "");
  const auto& fb = j.at("feedback");
  const int rows = Field<int>(fb, "rows", "feedback"), cols = Field<int>(fb, "cols", "feedback");
  const auto m = Field<std::vector<double>>(fb, "matrix", "feedback");
  if (rows < 0 || cols < 0 || m.size() != static_cast<size_t>(rows) * cols)
    throw std::runtime_error("tg policy: feedback.matrix must hold rows × cols values");
  p.feedback.resize(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) p.feedback(r, c) = m[static_cast<size_t>(r) * cols + c];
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
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    out << TgParamsToJson(p).dump(1) << "\n";
  }
  std::filesystem::rename(tmp, file);
}

TgPolicyParams LoadTgPolicy(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read tg policy");
  try {
    return TgParamsFromJson(nlohmann::ordered_json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace solobench::train

#include "harness/policy/manifest.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "harness/core/json_reader.h"

namespace solobench::policy {

namespace {

namespace fs = std::filesystem;
using core::Describe;
using core::Join;
using core::Json;
using core::Pointer;
using core::Quote;
using core::QuotedList;
using core::Range;
using Names = std::vector<std::string>;

// Reads one manifest, collecting errors in file order.
class ManifestReader {
 public:
  ManifestReader(std::string file, PolicyManifest& m) : r_(std::move(file)), m_(m) {}

  core::JsonReader& reader() { return r_; }

  void Root(const Json& root) {
    if (!r_.Is(root, "", root.is_object(), "a JSON object at the top level")) return;
    // joint_order fixes the widths of per-joint scales and default_pose_rad, wherever it is
    if (const auto it = root.find("joint_order"); it != root.end() && it->is_array()) {
      joints_.emplace();
      for (const auto& j : *it) {
        if (j.is_string()) joints_->push_back(j.get<std::string>());
      }
    }
    if (const auto it = root.find("action"); it != root.end() && it->is_string())
      torque_action_ = it->get<std::string>() == "torque";
    core::FieldCollector c(r_);
    auto custom = [&](const char* key, const std::string& expected, core::ReadFn read,
                      bool required = true) { c.Custom(key, required, expected, std::move(read)); };
    custom("robot", "a non-empty string", String(&m_.robot));
    custom("gait", "a non-empty string", String(&m_.gait));
    custom("backend", "one of " + QuotedList(PolicyFileBackendNames()), [this](auto& v, auto& p) {
      if (r_.OneOf(v, p, PolicyFileBackendNames())) m_.backend = "onnx";
    });
    custom("file", "a non-empty string", String(&m_.file));
    custom("joint_order", "an array", [this](auto& v, auto& p) { JointOrder(v, p); });
    custom("observation", "an array", [this](auto& v, auto& p) { Observation(v, p); });
    c.Required("clip_observations", m_.clip_observations, Range::Positive());
    custom("action", "one of " + QuotedList(ActionMeaningNames()), [this](auto& v, auto& p) {
      if (auto i = r_.OneOf(v, p, ActionMeaningNames())) m_.action = static_cast<ActionMeaning>(*i);
    });
    c.Required("action_scale", m_.action_scale, Range::Positive());
    c.Required("clip_actions", m_.clip_actions, Range::Positive());
    c.Required("control_hz", m_.control_hz, Range::Positive());
    custom(
        "pd", "an object", [this](auto& v, auto& p) { Pd(v, p); }, !torque_action_);
    custom(
        "default_pose_rad", "an object", [this](auto& v, auto& p) { DefaultPose(v, p); }, false);
    r_.Object(root, "", c.fields());
  }

 private:
  core::ReadFn String(std::string* out) {
    return [this, out](const Json& v, const std::string& p) {
      if (auto s = r_.String(v, p, true)) *out = *s;
    };
  }

  void JointOrder(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_array() && !v.empty(), "a non-empty array of joint names")) return;
    r_.Array(v, p, [this](const Json& e, const std::string& ep) {
      if (!r_.String(e, ep)) return;
      const std::string name = e.get<std::string>();
      if (std::count(m_.joint_order.begin(), m_.joint_order.end(), name))
        r_.Error(ep, "a joint name not listed before", "duplicate " + Quote(name));
      m_.joint_order.push_back(name);
    });
  }

  void Observation(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_array() && !v.empty(), "a non-empty array of terms")) return;
    r_.Array(v, p, [this](const Json& e, const std::string& ep) { Term(e, ep); });
  }

  // The term is read first, wherever it is, since it decides what the scale must be.
  void Term(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_object(), "an object {\"term\": ..., \"scale\": ...}")) return;
    ObsTermSpec spec;
    std::optional<size_t> term;
    if (const auto it = v.find("term"); it != v.end())
      term = r_.OneOf(*it, Pointer(p, "term"), ObsTermNames());
    if (term) spec.term = static_cast<ObsTerm>(*term);
    const bool commands = term && spec.term == ObsTerm::kCommands;
    core::FieldCollector c(r_);
    c.Custom("term", true, "one of " + QuotedList(ObsTermNames()), [](auto&, auto&) {});
    c.Custom("scale", true, commands ? "an array of 2 numbers" : "a number or an array",
             [&](const Json& s, const std::string& sp) {
               if (term) Scale(s, sp, spec);
             });
    r_.Object(v, p, c.fields());
    if (term && spec.term == ObsTerm::kPreviousTargets && torque_action_)
      r_.Error(Pointer(p, "term"), "a term other than \"previous_targets\" with action \"torque\"",
               Quote("previous_targets"));
    if (term) m_.observation.push_back(spec);
  }

  // One number, or one per component; commands must say both (forward speed, yaw rate).
  void Scale(const Json& v, const std::string& p, ObsTermSpec& spec) {
    const bool per_joint = ObsTermWidth(spec.term, 0) == 0;
    const int width = ObsTermWidth(spec.term, joints_ ? static_cast<int>(joints_->size()) : -1);
    const bool commands = spec.term == ObsTerm::kCommands;
    if (v.is_number() && !commands) {
      spec.scale = {v.get<double>()};
      return;
    }
    const std::string expected =
        commands ? "an array of 2 numbers (forward speed, yaw rate)"
                 : "a number or an array of " + (per_joint && !joints_
                                                     ? std::string("one number per joint")
                                                     : std::to_string(width) + " numbers");
    const bool sized = v.is_array() && (width < 0 || static_cast<int>(v.size()) == width);
    if (!r_.Is(v, p, sized, expected)) return;
    spec.scale.clear();
    r_.Array(v, p, [&](const Json& x, const std::string& xp) {
      if (auto n = r_.Number(x, xp)) spec.scale.push_back(*n);
    });
    if (spec.scale.size() != v.size()) spec.scale = {1.0};
  }

  void Pd(const Json& v, const std::string& p) {
    if (torque_action_) {
      r_.Error(p, "no \"pd\" with action \"torque\" (kp = kd = 0)", Describe(v));
      return;
    }
    core::FieldCollector c(r_);
    c.Required("kp_Nm_per_rad", m_.kp_Nm_per_rad, Range::AtLeast(0));
    c.Required("kd_Nm_s_per_rad", m_.kd_Nm_s_per_rad, Range::AtLeast(0));
    r_.Object(v, p, c.fields());
  }

  void DefaultPose(const Json& v, const std::string& p) {
    r_.Map(v, p, [this](const std::string& joint, const Json& value, const std::string& jp) {
      if (joints_ && !std::count(joints_->begin(), joints_->end(), joint)) {
        r_.Error(jp, "a joint of joint_order (" + Join(*joints_, ", ") + ")", Quote(joint));
      } else if (auto x = r_.Number(value, jp)) {
        m_.default_pose_rad[joint] = *x;
      }
    });
    for (const auto& joint : joints_.value_or(Names{})) {
      if (v.is_object() && !v.contains(joint)) r_.Error(Pointer(p, joint), "number", "missing key");
    }
  }

  bool torque_action_ = false;
  core::JsonReader r_;
  PolicyManifest& m_;
  std::optional<Names> joints_;
};

}  // namespace

const std::vector<std::string>& ActionMeaningNames() {
  static const std::vector<std::string> names = {"position_offset", "torque"};
  return names;
}

const std::vector<std::string>& PolicyFileBackendNames() {
  static const std::vector<std::string> names = {"onnx"};
  return names;
}

PolicyManifest ParsePolicyManifest(const std::string& text, const fs::path& file) {
  PolicyManifest m;
  m.path = file;
  const std::string name = file.string();
  Json root;
  std::vector<std::string> duplicates;
  try {
    root = core::ParseJson(text, &duplicates);
  } catch (const core::JsonTextError& e) {
    throw std::runtime_error(name + ": expected valid JSON, got " + e.what());
  }
  ManifestReader reader(name, m);
  for (const auto& d : duplicates) reader.reader().Error(d, "a key given once", "a duplicate");
  reader.Root(root);
  reader.reader().ThrowIfErrors();
  m.model_path = (file.parent_path() / m.file).lexically_normal();
  return m;
}

PolicyManifest LoadPolicyManifest(const fs::path& file) {
  std::string error;
  const std::string text = core::ReadText(file.string(), &error);
  if (!error.empty())
    throw std::runtime_error(file.string() + ": expected a readable file, got " + error);
  return ParsePolicyManifest(text, file);
}

Json PolicyManifestToJson(const PolicyManifest& m) {
  Json j;
  j["robot"] = m.robot;
  j["gait"] = m.gait;
  j["backend"] = m.backend;
  j["file"] = m.file;
  j["joint_order"] = m.joint_order;
  j["observation"] = Json::array();
  for (const auto& t : m.observation) {
    Json scale =
        t.scale.size() == 1 && t.term != ObsTerm::kCommands ? Json(t.scale[0]) : Json(t.scale);
    if (t.term == ObsTerm::kCommands && t.scale.size() == 1) scale = {t.scale[0], t.scale[0]};
    j["observation"].push_back({{"term", ObsTermName(t.term)}, {"scale", scale}});
  }
  j["clip_observations"] = m.clip_observations;
  j["action"] = ActionMeaningNames().at(static_cast<size_t>(m.action));
  j["action_scale"] = m.action_scale;
  j["clip_actions"] = m.clip_actions;
  j["control_hz"] = m.control_hz;
  if (m.action == ActionMeaning::kPositionOffset)
    j["pd"] = {{"kp_Nm_per_rad", m.kp_Nm_per_rad}, {"kd_Nm_s_per_rad", m.kd_Nm_s_per_rad}};
  if (!m.default_pose_rad.empty()) {
    Json pose = Json::object();
    for (const auto& joint : m.joint_order) {
      if (m.default_pose_rad.count(joint)) pose[joint] = m.default_pose_rad.at(joint);
    }
    j["default_pose_rad"] = pose;
  }
  return j;
}

void CheckManifestAgainstRobot(const PolicyManifest& m, const sim::RobotModel& robot) {
  std::vector<std::string> errors;
  const std::string file = m.path.string() + ": ";
  if (m.robot != robot.spec.name)
    errors.push_back(file + "/robot: expected " + Quote(robot.spec.name) +
                     " (the simulated robot), got " + Quote(m.robot));
  if (m.joint_order != robot.spec.joint_order)
    errors.push_back(file + "/joint_order: expected " + robot.spec.name + "'s joint order [" +
                     Join(robot.spec.joint_order, ", ") + "], got [" + Join(m.joint_order, ", ") +
                     "]");
  if (!errors.empty()) throw std::runtime_error(Join(errors, "\n"));
}

Eigen::VectorXd ManifestDefaultPose(const PolicyManifest& m, const sim::RobotModel& robot) {
  Eigen::VectorXd q(robot.num_dofs());
  for (int j = 0; j < robot.num_dofs(); ++j) {
    const auto it = m.default_pose_rad.find(robot.joints[j].name);
    q[j] = it != m.default_pose_rad.end() ? it->second : robot.joints[j].default_rad;
  }
  return q;
}

}  // namespace solobench::policy

#include "harness/policy/manifest.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <stdexcept>

#include "robots/file_checks.h"

namespace solobench::policy {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;
using robots::detail::Pointer;

std::string Join(const Names& items, const std::string& sep) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

std::string Quote(const std::string& s) { return Json(s).dump(); }

std::string QuotedList(const Names& names) {
  Names quoted;
  for (const auto& n : names) quoted.push_back(Quote(n));
  return Join(quoted, ", ");
}

std::string Describe(const Json& v) {
  if (v.is_string()) return "string " + v.dump();
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_boolean()) return "boolean " + v.dump();
  return v.dump();
}

// Reads one manifest, collecting errors in file order.
class ManifestReader {
 public:
  ManifestReader(std::string file, PolicyManifest& m) : file_(std::move(file)), m_(m) {}

  void Error(const std::string& ptr, const std::string& expected, const std::string& got) {
    errors_.push_back(file_ + ": " + (ptr.empty() ? "" : ptr + ": ") + "expected " + expected +
                      ", got " + got);
  }
  void ThrowIfErrors() const {
    if (!errors_.empty()) throw std::runtime_error(Join(errors_, "\n"));
  }

  void Root(const Json& root) {
    if (!Is(root, "", root.is_object(), "a JSON object at the top level")) return;
    // joint_order fixes the widths of per-joint scales and default_pose_rad, wherever it is
    if (const auto it = root.find("joint_order"); it != root.end() && it->is_array()) {
      joints_.emplace();
      for (const auto& j : *it) {
        if (j.is_string()) joints_->push_back(j.get<std::string>());
      }
    }
    std::string action;
    if (const auto it = root.find("action"); it != root.end() && it->is_string())
      action = it->get<std::string>();
    const bool torque = torque_action_ = action == "torque";
    using Read = std::function<void(const Json&, const std::string&)>;
    const std::vector<std::pair<std::string, Read>> fields = {
        {"robot", String(&m_.robot)},
        {"gait", String(&m_.gait)},
        {"backend", Enum(PolicyFileBackendNames(), [this](int) { m_.backend = "onnx"; })},
        {"file", String(&m_.file)},
        {"joint_order", [this](auto& v, auto& p) { JointOrder(v, p); }},
        {"observation", [this](auto& v, auto& p) { Observation(v, p); }},
        {"clip_observations", Positive(&m_.clip_observations)},
        {"action",
         Enum(ActionMeaningNames(), [this](int i) { m_.action = static_cast<ActionMeaning>(i); })},
        {"action_scale", Positive(&m_.action_scale)},
        {"clip_actions", Positive(&m_.clip_actions)},
        {"control_hz", Positive(&m_.control_hz)},
        {"pd", [this, torque](auto& v, auto& p) { Pd(v, p, torque); }},
        {"default_pose_rad", [this](auto& v, auto& p) { DefaultPose(v, p); }},
    };
    Names keys;
    for (const auto& f : fields) keys.push_back(f.first);
    for (const auto& [key, value] : root.items()) {
      const auto f =
          std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == key; });
      if (f == fields.end())
        Error(Pointer("", key), "one of the keys " + Join(keys, ", "), "unknown key " + Quote(key));
      else
        f->second(value, Pointer("", key));
    }
    for (const auto& key : keys) {
      const bool optional = key == "default_pose_rad" || (key == "pd" && torque);
      if (!optional && !root.contains(key)) Error(Pointer("", key), Expected(key), "missing key");
    }
  }

 private:
  static std::string Expected(const std::string& key) {
    if (key == "joint_order" || key == "observation") return "an array";
    if (key == "pd") return "an object";
    if (key == "backend") return "one of " + QuotedList(PolicyFileBackendNames());
    if (key == "action") return "one of " + QuotedList(ActionMeaningNames());
    if (key == "robot" || key == "gait" || key == "file") return "a non-empty string";
    return "number > 0";
  }

  bool Is(const Json& v, const std::string& ptr, bool ok, const std::string& expected) {
    if (!ok) Error(ptr, expected, Describe(v));
    return ok;
  }

  std::optional<double> Number(const Json& v, const std::string& p, bool positive) {
    const char* expected = positive ? "number > 0" : "number";
    if (!Is(v, p, v.is_number() && (!positive || v.get<double>() > 0), expected))
      return std::nullopt;
    return v.get<double>();
  }

  std::function<void(const Json&, const std::string&)> String(std::string* out) {
    return [this, out](const Json& v, const std::string& p) {
      if (Is(v, p, v.is_string() && !v.get<std::string>().empty(), "a non-empty string"))
        *out = v.get<std::string>();
    };
  }

  std::function<void(const Json&, const std::string&)> Positive(double* out) {
    return [this, out](const Json& v, const std::string& p) {
      if (auto x = Number(v, p, true)) *out = *x;
    };
  }

  std::function<void(const Json&, const std::string&)> Enum(const Names& names,
                                                            std::function<void(int)> set) {
    return [this, names, set](const Json& v, const std::string& p) {
      const auto it =
          v.is_string() ? std::find(names.begin(), names.end(), v.get<std::string>()) : names.end();
      if (Is(v, p, it != names.end(), "one of " + QuotedList(names)))
        set(static_cast<int>(it - names.begin()));
    };
  }

  void JointOrder(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_array() && !v.empty(), "a non-empty array of joint names")) return;
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string ep = Pointer(p, std::to_string(i));
      if (!Is(v[i], ep, v[i].is_string(), "string")) continue;
      const std::string name = v[i].get<std::string>();
      if (std::count(m_.joint_order.begin(), m_.joint_order.end(), name))
        Error(ep, "a joint name not listed before", "duplicate " + Quote(name));
      m_.joint_order.push_back(name);
    }
  }

  void Observation(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_array() && !v.empty(), "a non-empty array of terms")) return;
    for (size_t i = 0; i < v.size(); ++i) Term(v[i], Pointer(p, std::to_string(i)));
  }

  void Term(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_object(), "an object {\"term\": ..., \"scale\": ...}")) return;
    ObsTermSpec spec;
    bool term_ok = false;
    const auto term = v.find("term");
    if (term != v.end()) {
      const Names& names = ObsTermNames();
      const auto it = term->is_string()
                          ? std::find(names.begin(), names.end(), term->get<std::string>())
                          : names.end();
      term_ok = Is(*term, Pointer(p, "term"), it != names.end(), "one of " + QuotedList(names));
      if (term_ok) spec.term = static_cast<ObsTerm>(it - names.begin());
    }
    for (const auto& [key, value] : v.items()) {
      if (key == "term") continue;
      if (key != "scale") {
        Error(Pointer(p, key), "one of the keys term, scale", "unknown key " + Quote(key));
      } else if (term_ok) {
        Scale(value, Pointer(p, key), spec);
      }
    }
    if (term == v.end())
      Error(Pointer(p, "term"), "one of " + QuotedList(ObsTermNames()), "missing key");
    if (!v.contains("scale")) {
      const bool commands = term_ok && spec.term == ObsTerm::kCommands;
      Error(Pointer(p, "scale"), commands ? "an array of 2 numbers" : "a number or an array",
            "missing key");
    }
    if (term_ok && spec.term == ObsTerm::kPreviousTargets && torque_action_)
      Error(Pointer(p, "term"), "a term other than \"previous_targets\" with action \"torque\"",
            Quote("previous_targets"));
    if (term_ok) m_.observation.push_back(spec);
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
    if (!Is(v, p, sized, expected)) return;
    spec.scale.clear();
    for (size_t i = 0; i < v.size(); ++i) {
      if (auto x = Number(v[i], Pointer(p, std::to_string(i)), false)) spec.scale.push_back(*x);
    }
    if (spec.scale.size() != v.size()) spec.scale = {1.0};
  }

  void Pd(const Json& v, const std::string& p, bool torque) {
    if (torque) {
      Error(p, "no \"pd\" with action \"torque\" (kp = kd = 0)", Describe(v));
      return;
    }
    if (!Is(v, p, v.is_object(), "an object")) return;
    const Names keys = {"kp_Nm_per_rad", "kd_Nm_s_per_rad"};
    for (const auto& [key, value] : v.items()) {
      const std::string kp = Pointer(p, key);
      if (key == keys[0] || key == keys[1]) {
        if (Is(value, kp, value.is_number() && value.get<double>() >= 0, "number >= 0"))
          (key == keys[0] ? m_.kp_Nm_per_rad : m_.kd_Nm_s_per_rad) = value.get<double>();
      } else {
        Error(kp, "one of the keys " + Join(keys, ", "), "unknown key " + Quote(key));
      }
    }
    for (const auto& key : keys) {
      if (!v.contains(key)) Error(Pointer(p, key), "number >= 0", "missing key");
    }
  }

  void DefaultPose(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_object(), "an object")) return;
    for (const auto& [joint, value] : v.items()) {
      const std::string jp = Pointer(p, joint);
      if (joints_ && !std::count(joints_->begin(), joints_->end(), joint)) {
        Error(jp, "a joint of joint_order (" + Join(*joints_, ", ") + ")", Quote(joint));
      } else if (auto x = Number(value, jp, false)) {
        m_.default_pose_rad[joint] = *x;
      }
    }
    for (const auto& joint : joints_.value_or(Names{})) {
      if (!v.contains(joint)) Error(Pointer(p, joint), "number", "missing key");
    }
  }

  bool torque_action_ = false;
  std::string file_;
  PolicyManifest& m_;
  std::optional<Names> joints_;
  std::vector<std::string> errors_;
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
    root = robots::detail::ParseListingDuplicates(text, &duplicates);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(name + ": expected JSON, got a parse error: " + e.what());
  }
  ManifestReader reader(name, m);
  for (const auto& d : duplicates) reader.Error(d, "a key given once", "a duplicate");
  reader.Root(root);
  reader.ThrowIfErrors();
  m.model_path = (file.parent_path() / m.file).lexically_normal();
  return m;
}

PolicyManifest LoadPolicyManifest(const fs::path& file) {
  std::string error;
  const std::string text = robots::detail::ReadText(file, &error);
  if (!error.empty()) throw std::runtime_error(file.string() + ": cannot read (" + error + ")");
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

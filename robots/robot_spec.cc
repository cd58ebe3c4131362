#include "robots/robot_spec.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "harness/core/json_reader.h"
#include "robots/file_checks.h"

namespace solobench::robots {

// An actuator model's keys, in the order robot.json gives them.
template <class V>
void Visit(ActuatorSpec& a, V& v) {
  using core::Range;
  v.Required("torque_constant_Nm_per_A", a.torque_constant_Nm_per_A, Range::Positive());
  v.Required("gear_ratio", a.gear_ratio, Range::Positive());
  v.Required("max_current_A", a.max_current_A, Range::Positive());
  v.Required("motors", a.motors, Range::AtLeast(1));
  v.Required("velocity_limit_rad_s", a.velocity_limit_rad_s, Range::Positive());
  v.Required("armature_kg_m2", a.armature_kg_m2, Range::AtLeast(0));
  v.Required("damping_Nm_s_per_rad", a.damping_Nm_s_per_rad, Range::AtLeast(0));
  v.Required("friction_Nm", a.friction_Nm, Range::AtLeast(0));
}

namespace {

namespace fs = std::filesystem;
using namespace detail;
using core::Describe;
using core::Join;
using core::Json;
using core::Pointer;
using core::Quote;
using core::Range;
using Names = std::vector<std::string>;

// Mode names in JointMode order.
const Names kModeNames = {"actuated", "locked", "passive"};

// Reads one robot.json into a RobotSpec, collecting every error in the order it meets them,
// which is file order: objects are walked member by member as written.
class SpecReader {
 public:
  SpecReader(std::string file, RobotSpec& spec) : r_(std::move(file)), spec_(spec) {}

  core::JsonReader& reader() { return r_; }

  void ReadRoot(const Json& root) {
    if (!r_.Is(root, "", root.is_object(), "a JSON object at the top level")) return;
    Peek(root);
    core::FieldCollector c(r_);
    auto custom = [&](const char* key, void (SpecReader::*read)(const Json&, const std::string&),
                      const char* expected, bool required = true) {
      c.Custom(key, required, expected, [=, this](auto& v, auto& p) { (this->*read)(v, p); });
    };
    c.Required("name", spec_.name);
    custom("urdf", &SpecReader::Urdf, "string");
    c.Required("source", spec_.source);
    custom("joint_order", &SpecReader::JointOrder, "an array");
    custom("actuator_models", &SpecReader::Models, "an object");
    custom("actuators", &SpecReader::Actuators, "an object");
    custom("default_pose_rad", &SpecReader::Pose, "an object");
    c.Required("default_base_height_m", spec_.default_base_height_m, Range::Positive());
    custom("standing_pd", &SpecReader::StandingPd, "an object");
    custom("feet", &SpecReader::Feet, "an array");
    custom("termination_contacts", &SpecReader::Contacts, "an array or an object");
    custom("variants", &SpecReader::Variants, "an object", false);
    c.Required("assumptions", spec_.assumptions);
    r_.Object(root, "", c.fields());
    for (const auto& [joint, model] : model_of_) spec_.actuators[joint] = models_[model];
  }

 private:
  // joint_order, the model names and the URDF's names are needed by checks of keys that may
  // come before them in the file, so they are looked at first; their own errors come later.
  void Peek(const Json& root) {
    if (const auto it = root.find("joint_order"); it != root.end() && it->is_array()) {
      joints_.emplace();
      for (const auto& j : *it) {
        if (j.is_string()) joints_->push_back(j.get<std::string>());
      }
    }
    if (const auto it = root.find("actuator_models"); it != root.end() && it->is_object()) {
      for (const auto& [name, model] : it->items()) models_[name];
    }
    if (const auto it = root.find("urdf"); it != root.end() && it->is_string()) {
      spec_.urdf = (spec_.dir / it->get<std::string>()).lexically_normal();
      std::string error;
      const std::string text = core::ReadText(spec_.urdf.string(), &error);
      if (error.empty()) urdf_ = ScanUrdf(spec_.urdf, text);
    }
  }

  void Urdf(const Json& v, const std::string& p) {
    std::error_code ec;
    if (r_.String(v, p) && !fs::is_regular_file(spec_.urdf, ec)) {
      r_.Error(p, "an existing URDF file", Describe(v) + " (no file " + spec_.urdf.string() + ")");
    }
  }

  void JointOrder(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_array() && !v.empty(), "a non-empty array of joint names")) return;
    r_.Array(v, p, [this](const Json& e, const std::string& ep) {
      if (!r_.String(e, ep)) return;
      const std::string name = e.get<std::string>();
      const bool in_urdf = !urdf_ || urdf_->joint_types.count(name) > 0;
      if (std::count(spec_.joint_order.begin(), spec_.joint_order.end(), name) > 0) {
        r_.Error(ep, "a joint name not listed before", "duplicate " + Quote(name));
      } else if (!in_urdf) {
        r_.Error(ep, "a joint of " + urdf_->file_name, Quote(name));
      } else if (urdf_ && urdf_->joint_types.at(name) == "fixed") {
        r_.Error(ep, "a movable joint of " + urdf_->file_name, "fixed joint " + Quote(name));
      }
      spec_.joint_order.push_back(name);
    });
  }

  void Models(const Json& v, const std::string& p) {
    r_.Map(v, p, [this](const std::string& name, const Json& m, const std::string& mp) {
      core::ReadObject(r_, m, mp, models_[name]);
    });
  }

  // A key naming a joint must be in joint_order (unchecked when joint_order itself is broken).
  bool IsJoint(const std::string& name, const std::string& p) {
    if (!joints_ || std::count(joints_->begin(), joints_->end(), name) > 0) return true;
    r_.Error(p, "a joint of joint_order (" + Join(*joints_, ", ") + ")", Quote(name));
    return false;
  }

  // Every joint of joint_order needs an entry in the per-joint object `v` at `p`.
  void EveryJoint(const Json& v, const std::string& p, const std::string& expected) {
    for (const auto& name : joints_.value_or(Names{})) {
      if (v.is_object() && !v.contains(name)) r_.Error(Pointer(p, name), expected, "missing key");
    }
  }

  void Actuators(const Json& v, const std::string& p) {
    Names known;
    for (const auto& [name, model] : models_) known.push_back(Quote(name));
    r_.Map(v, p, [&](const std::string& joint, const Json& m, const std::string& mp) {
      if (!IsJoint(joint, mp) || !r_.String(m, mp)) return;
      if (r_.Is(m, mp, models_.count(m.get<std::string>()) > 0,
                "one of the actuator_models " + Join(known, ", "))) {
        model_of_[joint] = m.get<std::string>();
      }
    });
    EveryJoint(v, p, "an actuator model name");
  }

  void Pose(const Json& v, const std::string& p) {
    r_.Map(v, p, [this](const std::string& joint, const Json& a, const std::string& ap) {
      if (!IsJoint(joint, ap)) return;
      if (auto x = r_.Number(a, ap)) spec_.default_pose_rad[joint] = *x;
    });
    EveryJoint(v, p, "number");
  }

  void StandingPd(const Json& v, const std::string& p) {
    core::FieldCollector c(r_);
    c.Required("kp_Nm_per_rad", spec_.standing_kp_Nm_per_rad, Range::AtLeast(0));
    c.Required("kd_Nm_s_per_rad", spec_.standing_kd_Nm_s_per_rad, Range::AtLeast(0));
    r_.Object(v, p, c.fields());
  }

  bool IsLink(const Json& v, const std::string& p) {
    if (!r_.String(v, p)) return false;
    const bool in_urdf = !urdf_ || urdf_->links.count(v.get<std::string>()) > 0;
    return r_.Is(v, p, in_urdf, "a link of " + (urdf_ ? urdf_->file_name : ""));
  }

  // One array (the "base" set), or an object of named arrays that includes "base".
  void Contacts(const Json& v, const std::string& p) {
    auto& sets = spec_.termination_contact_sets;
    if (v.is_array()) {
      ContactSet(v, p, sets["base"]);
    } else if (r_.Is(v, p, v.is_object() && v.contains("base"),
                     "an array of links, or an object of named arrays with a \"base\" set")) {
      r_.Map(v, p, [&](const std::string& name, const Json& links, const std::string& lp) {
        if (r_.Is(Json(name), lp, IsSetName(name),
                  "a set name of lowercase letters, digits and '_'"))
          ContactSet(links, lp, sets[name]);
      });
    }
  }

  static bool IsSetName(const std::string& name) {
    return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char ch) {
      return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
    });
  }

  void ContactSet(const Json& v, const std::string& p, std::vector<std::string>& out) {
    r_.Array(v, p, [&](const Json& e, const std::string& ep) {
      if (IsLink(e, ep)) out.push_back(e.get<std::string>());
    });
  }

  void Feet(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_array() && !v.empty(), "a non-empty array of feet")) return;
    r_.Array(v, p, [this](const Json& e, const std::string& ep) {
      FootSpec foot;
      core::FieldCollector c(r_);
      c.Custom("link", true, "string", [&](const Json& l, const std::string& lp) {
        if (IsLink(l, lp)) foot.link = l.get<std::string>();
      });
      c.Required("radius_m", foot.radius_m, Range::Positive());
      r_.Object(e, ep, c.fields());
      spec_.feet.push_back(foot);
    });
  }

  void Variants(const Json& v, const std::string& p) {
    r_.Map(v, p, [this](const std::string& name, const Json& var, const std::string& vp) {
      if (!r_.Is(var, vp, name != "default", "a variant name other than \"default\" (implicit)"))
        return;
      // it names render and trajectory files: "../x" would write outside the results folder
      if (!r_.Is(Json(name), vp, core::IsFileSafeName(name),
                 "a variant name of letters, digits and _ . - (not starting with . or -)"))
        return;
      VariantSpec variant{name, "", {}};
      core::FieldCollector c(r_);
      c.Required("description", variant.description);
      c.Custom("joints", true, "an object", [&](const Json& js, const std::string& jsp) {
        r_.Map(js, jsp, [&](auto& joint, auto& o, auto& op) {
          if (IsJoint(joint, op)) variant.joints[joint] = Override(o, op);
        });
      });
      r_.Object(var, vp, c.fields());
      spec_.variants.push_back(variant);
    });
  }

  JointOverride Override(const Json& v, const std::string& p) {
    std::optional<size_t> mode;
    std::optional<double> angle;
    core::FieldCollector c(r_);
    c.Custom("mode", true, "one of " + core::QuotedList(kModeNames),
             [&](const Json& m, const std::string& mp) { mode = r_.OneOf(m, mp, kModeNames); });
    c.Custom("angle_rad", false, "number",
             [&](const Json& a, const std::string& ap) { angle = r_.Number(a, ap); });
    r_.Object(v, p, c.fields());
    const std::string angle_ptr = Pointer(p, "angle_rad");
    const auto locked = static_cast<size_t>(JointMode::kLocked);
    if (mode == locked && !v.contains("angle_rad")) {
      r_.Error(angle_ptr, "number (required with mode \"locked\")", "missing key");
    } else if (mode && mode != locked && v.contains("angle_rad")) {
      r_.Error(angle_ptr, "no angle_rad unless mode is \"locked\"", Describe(v.at("angle_rad")));
    }
    return {static_cast<JointMode>(mode.value_or(0)), angle.value_or(0)};
  }

  core::JsonReader r_;
  RobotSpec& spec_;
  std::optional<Names> joints_;                  // joint_order as peeked at
  std::map<std::string, ActuatorSpec> models_;   // actuator_models by name
  std::map<std::string, std::string> model_of_;  // joint -> model name
  std::optional<UrdfNames> urdf_;                // when the URDF could be read
};

}  // namespace

const VariantSpec& RobotSpec::Variant(const std::string& variant_name) const {
  Names known;
  for (const auto& v : variants) {
    if (v.name == variant_name) return v;
    known.push_back(v.name);
  }
  throw std::runtime_error("robot " + Quote(name) + " has no variant " + Quote(variant_name) +
                           "; its variants: " + Join(known, ", "));
}

RobotSpec LoadRobotSpec(const fs::path& robot_json) {
  const std::string file = robot_json.string();
  std::string error;
  const std::string text = core::ReadText(file, &error);
  if (!error.empty()) throw std::runtime_error(file + ": expected a readable file, got " + error);

  RobotSpec spec;
  spec.dir = fs::absolute(robot_json).parent_path().lexically_normal();
  spec.variants.push_back({"default", "every joint actuated", {}});
  SpecReader reader(file, spec);
  Json root;
  Names duplicates;
  try {
    root = core::ParseJson(text, &duplicates);
  } catch (const core::JsonTextError& e) {
    throw std::runtime_error(file + ": expected valid JSON, got " + e.what());
  }
  for (const auto& ptr : duplicates)
    reader.reader().Error(ptr, "each key once per object", "a duplicate key");
  reader.reader().ThrowIfErrors();
  reader.ReadRoot(root);
  reader.reader().ThrowIfErrors();
  return spec;
}

RobotSpec LoadRobotByName(const fs::path& robots_dir, const std::string& name) {
  const fs::path file = robots_dir / name / "robot.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    const Names found = ListRobots(robots_dir);
    throw std::runtime_error("no robot " + Quote(name) + " under " + robots_dir.string() +
                             " (robots found: " + (found.empty() ? "none" : Join(found, ", ")) +
                             ")");
  }
  RobotSpec spec = LoadRobotSpec(file);
  if (spec.name != name) {
    throw std::runtime_error(file.string() + ": /name: expected " + Quote(name) +
                             " (the folder's name), got " + Quote(spec.name));
  }
  return spec;
}

std::vector<std::string> ListRobots(const fs::path& robots_dir) {
  Names names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(robots_dir, ec)) {
    if (fs::is_regular_file(entry.path() / "robot.json", ec)) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

fs::path DefaultRobotsDir() {
  if (const char* env = std::getenv("SOLOBENCH_ROBOTS_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
#ifdef SOLOBENCH_ROBOTS_DIR
  return SOLOBENCH_ROBOTS_DIR;
#else
  return "robots";
#endif
}

}  // namespace solobench::robots

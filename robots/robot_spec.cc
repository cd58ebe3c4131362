#include "robots/robot_spec.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "robots/file_checks.h"

namespace solobench::robots {
namespace {

namespace fs = std::filesystem;
using namespace detail;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

// Mode names in JointMode order.
constexpr const char* kModeNames[] = {"actuated", "locked", "passive"};

std::string Join(const Names& items, const std::string& sep) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

std::string Quote(const std::string& s) { return Json(s).dump(); }

// The "got" half of a message: a value as written, tagged with its type where that helps.
std::string Describe(const Json& v) {
  if (v.is_string()) return "string " + v.dump();
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_boolean()) return "boolean " + v.dump();
  return v.dump();  // numbers and null
}

enum class Bound { kAny, kPositive, kNonNegative };

std::string BoundText(Bound bound) {
  if (bound == Bound::kAny) return "number";
  return bound == Bound::kPositive ? "number > 0" : "number >= 0";
}

using Read = std::function<void(const Json&, const std::string&)>;

// One key of a fixed-shape object: whether it must be there, what it expects, how to read it.
struct Field {
  std::string key;
  bool required;
  std::string expected;
  Read read;
};

// Reads one robot.json into a RobotSpec, collecting every error in the order it meets them,
// which is file order: objects are walked member by member as written.
class SpecReader {
 public:
  SpecReader(std::string file, RobotSpec& spec) : file_(std::move(file)), spec_(spec) {}

  void Error(const std::string& ptr, const std::string& expected, const std::string& got) {
    errors_.push_back(file_ + ": " + (ptr.empty() ? "" : ptr + ": ") + "expected " + expected +
                      ", got " + got);
  }

  void ThrowIfErrors() const {
    if (!errors_.empty()) throw std::runtime_error(Join(errors_, "\n"));
  }

  void ReadRoot(const Json& root) {
    if (!Is(root, "", root.is_object(), "a JSON object at the top level")) return;
    Peek(root);
    auto call = [this](const char* key, void (SpecReader::*read)(const Json&, const std::string&),
                       const char* expected, bool required = true) {
      return Field{key, required, expected, [=, this](auto& v, auto& p) { (this->*read)(v, p); }};
    };
    auto is_string = [this](const Json& v, const std::string& p) {
      return Is(v, p, v.is_string(), "string");
    };
    auto is_link = [this](const Json& v, const std::string& p) { return IsLink(v, p); };
    Fields(root, "",
           {StringField("name", &spec_.name), call("urdf", &SpecReader::Urdf, "string"),
            StringField("source", &spec_.source),
            call("joint_order", &SpecReader::JointOrder, "an array"),
            call("actuator_models", &SpecReader::Models, "an object"),
            call("actuators", &SpecReader::Actuators, "an object"),
            call("default_pose_rad", &SpecReader::Pose, "an object"),
            NumberField("default_base_height_m", Bound::kPositive, &spec_.default_base_height_m),
            call("standing_pd", &SpecReader::StandingPd, "an object"),
            call("feet", &SpecReader::Feet, "an array"),
            StringsField("termination_contacts", &spec_.termination_contact_links, is_link),
            call("variants", &SpecReader::Variants, "an object", false),
            StringsField("assumptions", &spec_.assumptions, is_string)});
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
      const std::string text = ReadText(spec_.urdf, &error);
      if (error.empty()) urdf_ = ScanUrdf(spec_.urdf, text);
    }
  }

  // Reports `expected` against `v` unless `ok`.
  bool Is(const Json& v, const std::string& ptr, bool ok, const std::string& expected) {
    if (!ok) Error(ptr, expected, Describe(v));
    return ok;
  }

  std::optional<double> Number(const Json& v, const std::string& ptr, Bound bound) {
    if (!Is(v, ptr, v.is_number(), BoundText(bound))) return std::nullopt;
    const double x = v.get<double>();
    const bool ok = bound == Bound::kAny || (bound == Bound::kPositive ? x > 0 : x >= 0);
    return Is(v, ptr, ok, BoundText(bound)) ? std::optional<double>(x) : std::nullopt;
  }

  // Members of a fixed-shape object in file order, then its missing required keys.
  void Fields(const Json& v, const std::string& ptr, const std::vector<Field>& fields) {
    if (!Is(v, ptr, v.is_object(), "an object")) return;
    Names keys;
    for (const auto& f : fields) keys.push_back(f.key);
    for (const auto& [key, value] : v.items()) {
      auto f = std::find_if(fields.begin(), fields.end(), [&](auto& f) { return f.key == key; });
      if (f == fields.end()) {
        Error(Pointer(ptr, key), "one of the keys " + Join(keys, ", "),
              "unknown key " + Quote(key));
      } else {
        f->read(value, Pointer(ptr, key));
      }
    }
    for (const auto& f : fields) {
      if (f.required && !v.contains(f.key)) Error(Pointer(ptr, f.key), f.expected, "missing key");
    }
  }

  // Members of an object whose keys are names (joints, models, variants).
  void Map(const Json& v, const std::string& ptr,
           const std::function<void(const std::string&, const Json&, const std::string&)>& read) {
    if (!Is(v, ptr, v.is_object(), "an object")) return;
    for (const auto& [key, value] : v.items()) read(key, value, Pointer(ptr, key));
  }

  void Array(const Json& v, const std::string& ptr, const Read& read) {
    if (!Is(v, ptr, v.is_array(), "an array")) return;
    for (size_t i = 0; i < v.size(); ++i) read(v[i], Pointer(ptr, std::to_string(i)));
  }

  // Fields that store a checked value into `out`.
  Field NumberField(const std::string& key, Bound bound, double* out) {
    return {key, true, BoundText(bound), [=, this](const Json& v, const std::string& p) {
              if (auto x = Number(v, p, bound)) *out = *x;
            }};
  }

  Field CountField(const std::string& key, int* out) {
    return {key, true, "integer >= 1", [=, this](const Json& v, const std::string& p) {
              const bool ok = v.is_number_integer() && v >= 1 && v < 1000000;
              if (Is(v, p, ok, "integer >= 1")) *out = v.get<int>();
            }};
  }

  Field StringField(const std::string& key, std::string* out) {
    return {key, true, "string", [=, this](const Json& v, const std::string& p) {
              if (Is(v, p, v.is_string(), "string")) *out = v.get<std::string>();
            }};
  }

  // An array of strings, each kept when `check` accepts it.
  Field StringsField(const std::string& key, Names* out,
                     std::function<bool(const Json&, const std::string&)> check) {
    return {key, true, "an array", [=, this](const Json& v, const std::string& p) {
              Array(v, p, [&](const Json& e, const std::string& ep) {
                if (check(e, ep)) out->push_back(e.get<std::string>());
              });
            }};
  }

  void Urdf(const Json& v, const std::string& p) {
    std::error_code ec;
    if (Is(v, p, v.is_string(), "string") && !fs::is_regular_file(spec_.urdf, ec)) {
      Error(p, "an existing URDF file", Describe(v) + " (no file " + spec_.urdf.string() + ")");
    }
  }

  void JointOrder(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_array() && !v.empty(), "a non-empty array of joint names")) return;
    Array(v, p, [this](const Json& e, const std::string& ep) {
      if (!Is(e, ep, e.is_string(), "string")) return;
      const std::string name = e.get<std::string>();
      const bool in_urdf = !urdf_ || urdf_->joint_types.count(name) > 0;
      if (std::count(spec_.joint_order.begin(), spec_.joint_order.end(), name) > 0) {
        Error(ep, "a joint name not listed before", "duplicate " + Quote(name));
      } else if (!in_urdf) {
        Error(ep, "a joint of " + urdf_->file_name, Quote(name));
      } else if (urdf_ && urdf_->joint_types.at(name) == "fixed") {
        Error(ep, "a movable joint of " + urdf_->file_name, "fixed joint " + Quote(name));
      }
      spec_.joint_order.push_back(name);
    });
  }

  void Models(const Json& v, const std::string& p) {
    Map(v, p, [this](const std::string& name, const Json& m, const std::string& mp) {
      ActuatorSpec& a = models_[name];
      Fields(
          m, mp,
          {NumberField("torque_constant_Nm_per_A", Bound::kPositive, &a.torque_constant_Nm_per_A),
           NumberField("gear_ratio", Bound::kPositive, &a.gear_ratio),
           NumberField("max_current_A", Bound::kPositive, &a.max_current_A),
           CountField("motors", &a.motors),
           NumberField("velocity_limit_rad_s", Bound::kPositive, &a.velocity_limit_rad_s),
           NumberField("armature_kg_m2", Bound::kNonNegative, &a.armature_kg_m2),
           NumberField("damping_Nm_s_per_rad", Bound::kNonNegative, &a.damping_Nm_s_per_rad),
           NumberField("friction_Nm", Bound::kNonNegative, &a.friction_Nm)});
    });
  }

  // A key naming a joint must be in joint_order (unchecked when joint_order itself is broken).
  bool IsJoint(const std::string& name, const std::string& p) {
    if (!joints_ || std::count(joints_->begin(), joints_->end(), name) > 0) return true;
    Error(p, "a joint of joint_order (" + Join(*joints_, ", ") + ")", Quote(name));
    return false;
  }

  // Every joint of joint_order needs an entry in the per-joint object `v` at `p`.
  void EveryJoint(const Json& v, const std::string& p, const std::string& expected) {
    for (const auto& name : joints_.value_or(Names{})) {
      if (v.is_object() && !v.contains(name)) Error(Pointer(p, name), expected, "missing key");
    }
  }

  void Actuators(const Json& v, const std::string& p) {
    Names known;
    for (const auto& [name, model] : models_) known.push_back(Quote(name));
    Map(v, p, [&](const std::string& joint, const Json& m, const std::string& mp) {
      if (!IsJoint(joint, mp) || !Is(m, mp, m.is_string(), "string")) return;
      if (Is(m, mp, models_.count(m.get<std::string>()) > 0,
             "one of the actuator_models " + Join(known, ", "))) {
        model_of_[joint] = m.get<std::string>();
      }
    });
    EveryJoint(v, p, "an actuator model name");
  }

  void Pose(const Json& v, const std::string& p) {
    Map(v, p, [this](const std::string& joint, const Json& a, const std::string& ap) {
      if (!IsJoint(joint, ap)) return;
      if (auto x = Number(a, ap, Bound::kAny)) spec_.default_pose_rad[joint] = *x;
    });
    EveryJoint(v, p, "number");
  }

  void StandingPd(const Json& v, const std::string& p) {
    Fields(v, p,
           {NumberField("kp_Nm_per_rad", Bound::kNonNegative, &spec_.standing_kp_Nm_per_rad),
            NumberField("kd_Nm_s_per_rad", Bound::kNonNegative, &spec_.standing_kd_Nm_s_per_rad)});
  }

  bool IsLink(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_string(), "string")) return false;
    const bool in_urdf = !urdf_ || urdf_->links.count(v.get<std::string>()) > 0;
    return Is(v, p, in_urdf, "a link of " + (urdf_ ? urdf_->file_name : ""));
  }

  void Feet(const Json& v, const std::string& p) {
    if (!Is(v, p, v.is_array() && !v.empty(), "a non-empty array of feet")) return;
    Array(v, p, [this](const Json& e, const std::string& ep) {
      FootSpec foot;
      Field link{"link", true, "string", [&](const Json& l, const std::string& lp) {
                   if (IsLink(l, lp)) foot.link = l.get<std::string>();
                 }};
      Fields(e, ep, {link, NumberField("radius_m", Bound::kPositive, &foot.radius_m)});
      spec_.feet.push_back(foot);
    });
  }

  void Variants(const Json& v, const std::string& p) {
    Map(v, p, [this](const std::string& name, const Json& var, const std::string& vp) {
      if (!Is(var, vp, name != "default", "a variant name other than \"default\" (implicit)")) {
        return;
      }
      VariantSpec variant{name, "", {}};
      Field joints{"joints", true, "an object", [&](const Json& js, const std::string& jsp) {
                     Map(js, jsp, [&](auto& joint, auto& o, auto& op) {
                       if (IsJoint(joint, op)) variant.joints[joint] = Override(o, op);
                     });
                   }};
      Fields(var, vp, {StringField("description", &variant.description), joints});
      spec_.variants.push_back(variant);
    });
  }

  JointOverride Override(const Json& v, const std::string& p) {
    std::optional<JointMode> mode;
    std::optional<double> angle;
    Names allowed;
    for (const char* name : kModeNames) allowed.push_back(Quote(name));
    const std::string expected = "one of " + Join(allowed, ", ");
    Field mode_field{"mode", true, expected, [&](const Json& m, const std::string& mp) {
                       for (int i = 0; i < 3; ++i) {
                         if (m == kModeNames[i]) mode = static_cast<JointMode>(i);
                       }
                       Is(m, mp, mode.has_value(), expected);
                     }};
    Field angle_field{"angle_rad", false, "number", [&](const Json& a, const std::string& ap) {
                        angle = Number(a, ap, Bound::kAny);
                      }};
    Fields(v, p, {mode_field, angle_field});
    const std::string angle_ptr = Pointer(p, "angle_rad");
    if (mode == JointMode::kLocked && !v.contains("angle_rad")) {
      Error(angle_ptr, "number (required with mode \"locked\")", "missing key");
    } else if (mode && mode != JointMode::kLocked && v.contains("angle_rad")) {
      Error(angle_ptr, "no angle_rad unless mode is \"locked\"", Describe(v.at("angle_rad")));
    }
    return {mode.value_or(JointMode::kActuated), angle.value_or(0)};
  }

  std::string file_;
  RobotSpec& spec_;
  Names errors_;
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
  const std::string text = ReadText(robot_json, &error);
  if (!error.empty()) throw std::runtime_error(file + ": expected a readable file, got " + error);

  RobotSpec spec;
  spec.dir = fs::absolute(robot_json).parent_path().lexically_normal();
  spec.variants.push_back({"default", "every joint actuated", {}});
  SpecReader reader(file, spec);
  Json root;
  Names duplicates;
  try {
    root = ParseListingDuplicates(text, &duplicates);
  } catch (const Json::parse_error& e) {
    const std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ..."
    throw std::runtime_error(file + ": expected valid JSON, got " +
                             what.substr(what.find(']') + 2));
  }
  for (const auto& ptr : duplicates)
    reader.Error(ptr, "each key once per object", "a duplicate key");
  reader.ThrowIfErrors();
  reader.ReadRoot(root);
  reader.ThrowIfErrors();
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

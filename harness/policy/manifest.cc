#include "harness/policy/manifest.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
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

void ReadNormalizerValues(core::JsonReader& r, const Json& v, const std::string& p,
                          ObsNormalizer& n) {
  core::FieldCollector c(r);
  auto numbers = [&r](std::vector<double>* out, Range range) {
    return [&r, out, range](const Json& a, const std::string& ap) {
      if (!r.Is(a, ap, a.is_array() && !a.empty(), "a non-empty array of numbers")) return;
      r.Array(a, ap, [&](const Json& x, const std::string& xp) {
        if (auto num = r.Number(x, xp, range)) out->push_back(*num);
      });
    };
  };
  c.Custom("mean", true, "a non-empty array of numbers", numbers(&n.mean, Range::Any()));
  c.Custom("std", true, "a non-empty array of numbers > 0", numbers(&n.std, Range::Positive()));
  c.Required("epsilon", n.epsilon, Range::AtLeast(0));
  r.Object(v, p, c.fields());
}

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
        "physics_dt_s", "number > 0",
        [this](auto& v, auto& p) {
          if (auto x = r_.Number(v, p, Range::Positive())) m_.physics_dt_s = *x;
        },
        false);
    custom(
        "decimation", "integer >= 1",
        [this](auto& v, auto& p) {
          if (auto x = r_.Integer(v, p, Range::Closed(1, 1000)))
            m_.decimation = static_cast<int>(*x);
        },
        false);
    custom(
        "pd", "an object", [this](auto& v, auto& p) { Pd(v, p); }, !torque_action_);
    custom(
        "torque_limit_Nm", "a number > 0 or an object {joint name part: number > 0}",
        [this](auto& v, auto& p) { m_.torque_limit_Nm = Joints(v, p, Range::Positive()); }, false);
    custom(
        "velocity_cutoff", "boolean",
        [this](auto& v, auto& p) {
          if (auto b = r_.Boolean(v, p)) m_.velocity_cutoff = *b;
        },
        false);
    custom(
        "recurrent", "a non-empty array of {\"input\": name, \"output\": name}",
        [this](auto& v, auto& p) { Recurrent(v, p); }, false);
    custom(
        "normalizer", "an object", [this](auto& v, auto& p) { Normalizer(v, p); }, false);
    custom(
        "default_pose_rad", "an object", [this](auto& v, auto& p) { DefaultPose(v, p); }, false);
    r_.Object(root, "", c.fields());
    if (m_.physics_dt_s && m_.decimation) {
      const double hz = 1.0 / (*m_.physics_dt_s * *m_.decimation);
      if (std::abs(hz - m_.control_hz) > 1e-9 * m_.control_hz) {
        std::ostringstream got;
        got.precision(12);
        got << "control_hz " << m_.control_hz << " with physics_dt_s " << *m_.physics_dt_s
            << " and decimation " << *m_.decimation << ", which give " << hz << " Hz";
        r_.Error("/control_hz", "1 / (physics_dt_s · decimation)", got.str());
      }
    }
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

  // The term is read first, wherever it is, since it decides what else the entry holds and
  // what the scale must be; so are a commands term's components and a constant's values.
  void Term(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_object(), "an object {\"term\": ..., \"scale\": ...}")) return;
    ObsTermSpec spec;
    std::optional<size_t> term;
    if (const auto it = v.find("term"); it != v.end())
      term = r_.OneOf(*it, Pointer(p, "term"), ObsTermNames());
    if (term) spec.term = static_cast<ObsTerm>(*term);
    const bool commands = term && spec.term == ObsTerm::kCommands;
    const bool constant = term && spec.term == ObsTerm::kConstant;
    const bool quat = term && spec.term == ObsTerm::kBaseQuat;
    bool sized = true;  // the term's width is known, so the scale can be checked
    if (const auto it = v.find("components"); commands && it != v.end())
      sized = Components(*it, Pointer(p, "components"), spec);
    if (constant) sized = ConstantValues(v, p, spec);
    core::FieldCollector c(r_);
    c.Custom("term", true, "one of " + QuotedList(ObsTermNames()), [](auto&, auto&) {});
    c.Custom("scale", !constant,
             commands ? "an array, one number per component" : "a number or an array",
             [&](const Json& s, const std::string& sp) {
               if (term && sized) Scale(s, sp, spec);
             });
    if (commands)
      c.Custom("components", false, "an array of " + QuotedList(CommandComponentNames()),
               [](auto&, auto&) {});
    if (quat) {
      c.Custom("order", false, "one of " + QuotedList(QuatOrderNames()),
               [&](const Json& o, const std::string& op) {
                 if (auto i = r_.OneOf(o, op, QuatOrderNames()))
                   spec.quat_order = static_cast<QuatOrder>(*i);
               });
      c.Custom("sign", false, "one of " + QuotedList(QuatSignNames()),
               [&](const Json& o, const std::string& op) {
                 if (auto i = r_.OneOf(o, op, QuatSignNames()))
                   spec.quat_sign = static_cast<QuatSign>(*i);
               });
    }
    if (constant) {
      c.Custom("values", false, "an array of numbers", [](auto&, auto&) {});
      c.Custom("one_hot", false, "an object {\"size\": n, \"index\": i}", [](auto&, auto&) {});
    }
    r_.Object(v, p, c.fields());
    if (term && spec.term == ObsTerm::kPreviousTargets && torque_action_)
      r_.Error(Pointer(p, "term"), "a term other than \"previous_targets\" with action \"torque\"",
               Quote("previous_targets"));
    if (term) m_.observation.push_back(spec);
  }

  // A commands term's components: a non-empty list of distinct names.
  bool Components(const Json& v, const std::string& p, ObsTermSpec& spec) {
    const std::string expected =
        "a non-empty array of distinct components from " + QuotedList(CommandComponentNames());
    if (!r_.Is(v, p, v.is_array() && !v.empty(), expected)) return false;
    spec.components.clear();
    bool ok = true;
    r_.Array(v, p, [&](const Json& e, const std::string& ep) {
      const auto i = r_.OneOf(e, ep, CommandComponentNames());
      if (!i) {
        ok = false;
        return;
      }
      const auto c = static_cast<CommandComponent>(*i);
      if (std::count(spec.components.begin(), spec.components.end(), c)) {
        r_.Error(ep, "a component not listed before", "duplicate " + Describe(e));
        ok = false;
      }
      spec.components.push_back(c);
    });
    return ok;
  }

  // A constant's values: "values" [numbers], or "one_hot" {"size", "index"}; exactly one.
  bool ConstantValues(const Json& v, const std::string& p, ObsTermSpec& spec) {
    const auto values = v.find("values"), one_hot = v.find("one_hot");
    if ((values == v.end()) == (one_hot == v.end())) {
      r_.Error(p, "a constant with either \"values\" or \"one_hot\"",
               values == v.end() ? "neither" : "both");
      return false;
    }
    if (values != v.end()) {
      const std::string vp = Pointer(p, "values");
      if (!r_.Is(*values, vp, values->is_array() && !values->empty(),
                 "a non-empty array of numbers"))
        return false;
      r_.Array(*values, vp, [&](const Json& x, const std::string& xp) {
        if (auto n = r_.Number(x, xp)) spec.values.push_back(*n);
      });
      return spec.values.size() == values->size();
    }
    const std::string hp = Pointer(p, "one_hot");
    if (!r_.Is(*one_hot, hp, one_hot->is_object(), "an object {\"size\": n, \"index\": i}"))
      return false;
    double size = 0, index = -1;
    core::FieldCollector c(r_);
    c.Required("size", size, Range::Closed(1, 1024));
    c.Required("index", index, Range::Closed(0, 1023));
    r_.Object(*one_hot, hp, c.fields());
    const bool whole = size == std::floor(size) && index == std::floor(index);
    if (!r_.Is(*one_hot, hp, whole && index < size,
               "whole numbers with 0 <= index < size, got size " +
                   Describe(one_hot->value("size", Json())) + " and index " +
                   Describe(one_hot->value("index", Json()))))
      return false;
    spec.values.assign(static_cast<size_t>(size), 0.0);
    spec.values[static_cast<size_t>(index)] = 1.0;
    return true;
  }

  // One number, or one per component; commands must give one per component.
  void Scale(const Json& v, const std::string& p, ObsTermSpec& spec) {
    const bool per_joint = ObsTermWidth(spec, 0) == 0;
    const int width = per_joint && !joints_
                          ? -1
                          : ObsTermWidth(spec, joints_ ? static_cast<int>(joints_->size()) : 0);
    const bool commands = spec.term == ObsTerm::kCommands;
    if (v.is_number() && !commands) {
      spec.scale = {v.get<double>()};
      return;
    }
    std::string expected;
    if (commands) {
      std::vector<std::string> names;
      for (auto c : spec.components)
        names.push_back(CommandComponentNames()[static_cast<size_t>(c)]);
      expected = "an array of " + std::to_string(width) + " numbers (" + Join(names, ", ") + ")";
    } else {
      expected = "a number or an array of " + (width < 0 ? std::string("one number per joint")
                                                         : std::to_string(width) + " numbers");
    }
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
    const std::string expected = "a number >= 0 or an object {joint name part: number >= 0}";
    c.Custom("kp_Nm_per_rad", true, expected, [this](auto& g, auto& gp) {
      if (auto j = Joints(g, gp, Range::AtLeast(0))) m_.kp_Nm_per_rad = *j;
    });
    c.Custom("kd_Nm_s_per_rad", true, expected, [this](auto& g, auto& gp) {
      if (auto j = Joints(g, gp, Range::AtLeast(0))) m_.kd_Nm_s_per_rad = *j;
    });
    r_.Object(v, p, c.fields());
  }

  // A PerJoint: a number, or {name part: number} whose keys each match a joint and which
  // gives every joint a value.
  std::optional<PerJoint> Joints(const Json& v, const std::string& p, Range range) {
    PerJoint out;
    if (v.is_number()) {
      if (auto x = r_.Number(v, p, range)) return PerJoint{*x, {}};
      return std::nullopt;
    }
    if (!r_.Is(v, p, v.is_object() && !v.empty(),
               "a " + range.Text(false) +
                   " or a non-empty object {joint name part: " + range.Text(false) + "}"))
      return std::nullopt;
    bool ok = true;
    r_.Map(v, p, [&](const std::string& key, const Json& x, const std::string& kp) {
      const auto value = r_.Number(x, kp, range);
      if (!value) {
        ok = false;
        return;
      }
      if (joints_ && std::none_of(joints_->begin(), joints_->end(), [&](const std::string& j) {
            return j.find(key) != std::string::npos;
          })) {
        r_.Error(kp, "a part of a joint name of joint_order (" + Join(*joints_, ", ") + ")",
                 Quote(key));
        ok = false;
      }
      out.patterns.emplace_back(key, *value);
    });
    for (const auto& joint : joints_.value_or(Names{})) {
      if (ok && !out.For(joint)) {
        r_.Error(p, "a key that is part of every joint's name", "none for " + Quote(joint));
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    return out;
  }

  void Recurrent(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_array() && !v.empty(),
               "a non-empty array of {\"input\": name, \"output\": name}"))
      return;
    Names seen;
    r_.Array(v, p, [&](const Json& e, const std::string& ep) {
      std::pair<std::string, std::string> pair;
      core::FieldCollector c(r_);
      c.Custom("input", true, "a non-empty string", String(&pair.first));
      c.Custom("output", true, "a non-empty string", String(&pair.second));
      if (!r_.Object(e, ep, c.fields()) || pair.first.empty() || pair.second.empty()) return;
      for (const std::string* name : {&pair.first, &pair.second}) {
        if (std::count(seen.begin(), seen.end(), *name))
          r_.Error(ep, "tensor names not listed before", "duplicate " + Quote(*name));
        seen.push_back(*name);
      }
      m_.recurrent.push_back(pair);
    });
  }

  void Normalizer(const Json& v, const std::string& p) {
    if (!r_.Is(v, p, v.is_object(),
               "an object {\"file\": ...} or {\"mean\": [...], \"std\": [...], \"epsilon\": e}"))
      return;
    ObsNormalizer n;
    if (v.contains("file")) {
      core::FieldCollector c(r_);
      c.Custom("file", true, "a non-empty string", String(&n.file));
      r_.Object(v, p, c.fields());
    } else {
      ReadNormalizerValues(r_, v, p, n);
    }
    m_.normalizer = n;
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

std::optional<double> PerJoint::For(const std::string& joint) const {
  if (patterns.empty()) return value;
  std::optional<double> out;
  for (const auto& [part, x] : patterns) {
    if (joint.find(part) != std::string::npos) out = x;
  }
  return out;
}

const std::vector<std::string>& ActionMeaningNames() {
  static const std::vector<std::string> names = {"position_offset", "torque"};
  return names;
}

const std::vector<std::string>& PolicyFileBackendNames() {
  static const std::vector<std::string> names = {"onnx"};
  return names;
}

namespace {

// The document in `text`, with each key given twice reported to `r`; throws for text that is
// not JSON, naming the file.
Json ParseReported(const std::string& text, core::JsonReader& r) {
  std::vector<std::string> duplicates;
  Json root;
  try {
    root = core::ParseJson(text, &duplicates);
  } catch (const core::JsonTextError& e) {
    throw std::runtime_error(r.file() + ": expected valid JSON, got " + e.what());
  }
  for (const auto& d : duplicates) r.Error(d, "a key given once", "a duplicate");
  return root;
}

}  // namespace

PolicyManifest ParsePolicyManifest(const std::string& text, const fs::path& file) {
  PolicyManifest m;
  m.path = file;
  const std::string name = file.string();
  ManifestReader reader(name, m);
  const Json root = ParseReported(text, reader.reader());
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
  const ObsTermSpec defaults;
  for (const auto& t : m.observation) {
    Json term = {{"term", ObsTermName(t.term)}};
    if (t.term == ObsTerm::kCommands) {
      if (t.components != defaults.components) {
        term["components"] = Json::array();
        for (auto c : t.components)
          term["components"].push_back(CommandComponentNames()[static_cast<size_t>(c)]);
      }
      term["scale"] = t.scale.size() == 1
                          ? Json(std::vector<double>(t.components.size(), t.scale[0]))
                          : Json(t.scale);
    } else if (t.term == ObsTerm::kConstant) {
      term["values"] = t.values;
      if (!(t.scale.size() == 1 && t.scale[0] == 1.0))
        term["scale"] = t.scale.size() == 1 ? Json(t.scale[0]) : Json(t.scale);
    } else {
      term["scale"] = t.scale.size() == 1 ? Json(t.scale[0]) : Json(t.scale);
    }
    if (t.term == ObsTerm::kBaseQuat) {
      if (t.quat_order != defaults.quat_order)
        term["order"] = QuatOrderNames()[static_cast<size_t>(t.quat_order)];
      if (t.quat_sign != defaults.quat_sign)
        term["sign"] = QuatSignNames()[static_cast<size_t>(t.quat_sign)];
    }
    j["observation"].push_back(term);
  }
  j["clip_observations"] = m.clip_observations;
  j["action"] = ActionMeaningNames().at(static_cast<size_t>(m.action));
  j["action_scale"] = m.action_scale;
  j["clip_actions"] = m.clip_actions;
  j["control_hz"] = m.control_hz;
  if (m.physics_dt_s) j["physics_dt_s"] = *m.physics_dt_s;
  if (m.decimation) j["decimation"] = *m.decimation;
  auto per_joint = [](const PerJoint& g) {
    if (g.uniform()) return Json(g.value);
    Json out = Json::object();
    for (const auto& [part, x] : g.patterns) out[part] = x;
    return out;
  };
  if (m.action == ActionMeaning::kPositionOffset)
    j["pd"] = {{"kp_Nm_per_rad", per_joint(m.kp_Nm_per_rad)},
               {"kd_Nm_s_per_rad", per_joint(m.kd_Nm_s_per_rad)}};
  if (m.torque_limit_Nm) j["torque_limit_Nm"] = per_joint(*m.torque_limit_Nm);
  if (!m.velocity_cutoff) j["velocity_cutoff"] = false;
  if (!m.recurrent.empty()) {
    j["recurrent"] = Json::array();
    for (const auto& [in, out] : m.recurrent)
      j["recurrent"].push_back({{"input", in}, {"output", out}});
  }
  if (m.normalizer) {
    const ObsNormalizer& n = *m.normalizer;
    j["normalizer"] = n.file.empty()
                          ? Json{{"mean", n.mean}, {"std", n.std}, {"epsilon", n.epsilon}}
                          : Json{{"file", n.file}};
  }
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
  Names missing, unknown;
  for (const auto& j : robot.spec.joint_order) {
    if (!std::count(m.joint_order.begin(), m.joint_order.end(), j)) missing.push_back(j);
  }
  for (const auto& j : m.joint_order) {
    if (!std::count(robot.spec.joint_order.begin(), robot.spec.joint_order.end(), j))
      unknown.push_back(j);
  }
  if (!missing.empty() || !unknown.empty()) {
    std::string got = "[" + Join(m.joint_order, ", ") + "]";
    if (!unknown.empty()) got += ", which " + robot.spec.name + " lacks: " + Join(unknown, ", ");
    if (!missing.empty())
      got += (unknown.empty() ? ", " : "; ") + std::string("missing ") + Join(missing, ", ");
    errors.push_back(file + "/joint_order: expected " + robot.spec.name +
                     "'s joints in any order (its order: [" + Join(robot.spec.joint_order, ", ") +
                     "]), got " + got);
  }
  if (!errors.empty()) throw std::runtime_error(Join(errors, "\n"));
}

std::vector<int> NetworkToRobotJoints(const PolicyManifest& m, const sim::RobotModel& robot) {
  std::vector<int> map;
  const auto& order = robot.spec.joint_order;
  for (const auto& j : m.joint_order)
    map.push_back(static_cast<int>(std::find(order.begin(), order.end(), j) - order.begin()));
  return map;
}

void LoadNormalizer(PolicyManifest& m) {
  if (!m.normalizer) return;
  ObsNormalizer& n = *m.normalizer;
  std::string where = m.path.string();
  if (!n.file.empty()) {
    const fs::path file = (m.path.parent_path() / n.file).lexically_normal();
    where = file.string();
    std::string error;
    const std::string text = core::ReadText(where, &error);
    if (!error.empty())
      throw std::runtime_error(m.path.string() + ": /normalizer/file: expected a readable file, " +
                               "got " + where + ": " + error);
    core::JsonReader r(where);
    const Json root = ParseReported(text, r);
    const std::string file_name = n.file;
    n = ObsNormalizer{};
    n.file = file_name;
    ReadNormalizerValues(r, root, "", n);
    r.ThrowIfErrors();
  }
  const size_t width = static_cast<size_t>(m.observation_width());
  std::vector<std::string> errors;
  for (const auto& [name, values] : {std::pair{"mean", &n.mean}, std::pair{"std", &n.std}}) {
    if (values->size() != width)
      errors.push_back(where + ": /" + name + ": expected " + std::to_string(width) +
                       " values (the manifest's observation, " + m.path.string() + "), got " +
                       std::to_string(values->size()));
  }
  if (!errors.empty()) throw std::runtime_error(Join(errors, "\n"));
}

std::vector<std::string> DescribeLayout(const PolicyManifest& m) {
  std::vector<ObsTerm> terms;
  const ObsTermSpec* commands = nullptr;
  const ObsTermSpec* quat = nullptr;
  bool one_hot = false;
  for (const auto& t : m.observation) {
    terms.push_back(t.term);
    if (t.term == ObsTerm::kCommands) commands = &t;
    if (t.term == ObsTerm::kBaseQuat) quat = &t;
    if (t.term == ObsTerm::kConstant)
      one_hot = std::count(t.values.begin(), t.values.end(), 1.0) == 1 &&
                std::count(t.values.begin(), t.values.end(), 0.0) + 1 ==
                    static_cast<long>(t.values.size());
  }
  using T = ObsTerm;
  const std::vector<T> legged_gym = {T::kBaseLinVel, T::kBaseAngVel, T::kProjectedGravity,
                                     T::kCommands,   T::kDofPos,     T::kDofVel,
                                     T::kActions};
  std::vector<T> fork = legged_gym;
  fork.insert(fork.begin() + 4, T::kConstant);
  const std::vector<T> paper = {T::kBaseQuat, T::kCommands, T::kDofPos, T::kDofVel,
                                T::kPreviousTargets};
  const size_t ncmd = commands ? commands->components.size() : 0;
  std::vector<std::string> out;
  const bool wxyz = quat && quat->quat_order == QuatOrder::kWxyz;
  if (terms == legged_gym && ncmd == 3 && !wxyz) {
    out.push_back(
        "stock legged_gym: base velocities, projected gravity, 3 commands (vx, vy, "
        "yaw rate), joint positions and velocities, previous actions");
  } else if (terms == fork && ncmd == 1 && one_hot) {
    out.push_back(
        "the solo8 fork of legged_gym: legged_gym's terms with one command and a "
        "skill one-hot");
  } else if (terms == paper && ncmd == 2) {
    out.push_back(
        "the paper's actor: base quaternion, 2 commands, joint positions and "
        "velocities, previous joint targets");
  } else if (wxyz || (terms == legged_gym && ncmd == 3)) {
    out.push_back("Isaac Lab style: (w, x, y, z) base quaternion or its velocity-command terms");
  } else {
    out.push_back("custom layout");
  }
  if (quat)
    out.push_back(std::string("base quaternion ") + (wxyz ? "(w, x, y, z)" : "(x, y, z, w)") +
                  ", " +
                  (quat->quat_sign == QuatSign::kWNonnegative ? "w >= 0" : "continuous sign"));
  if (!m.recurrent.empty()) {
    std::string names;
    for (const auto& [in, o] : m.recurrent) names += (names.empty() ? "" : ", ") + in + " -> " + o;
    out.push_back("recurrent actor (rsl_rl's LSTM / GRU export): state " + names);
  }
  if (m.normalizer)
    out.push_back("observation normalizer outside the graph (rsl_rl 2.x): " +
                  (m.normalizer->file.empty() ? std::string("inline") : m.normalizer->file));
  return out;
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

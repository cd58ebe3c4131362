#include "harness/scenario/sweep.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "harness/core/rng.h"
#include "harness/scenario/scenario_checks.h"
#include "harness/scenario/scenario_json.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

std::string LabelValue(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v.get<double>());
    return text;
  }
  return v.dump();
}

std::string LabelName(const std::string& label, const Names& paths) {
  if (!label.empty() || paths.empty()) return label;
  const Names tokens = PointerTokens(paths.front());
  return tokens.empty() ? "" : tokens.back();
}

// Adds `name=value` to the point and `value` at every path.
void Assign(SweepPoint* point, const std::string& name, const Names& paths, const Json& value) {
  point->label += (point->label.empty() ? "" : " ") + name + "=" + LabelValue(value);
  for (const auto& p : paths) point->overrides[p] = value;
}

Json Apply(const Json& document, const Json& overrides) {
  Json doc = document;
  doc.erase("sweep");
  for (const auto& [ptr, value] : overrides.items()) SetAtPointer(&doc, ptr, value);
  return doc;
}

// Why `pointer` cannot be swept in `doc`, or "" when it can.
std::string PathProblem(const Json& doc, const std::string& pointer, bool number_only) {
  const Names tokens = PointerTokens(pointer);
  if (tokens.front() == "sweep" || tokens.front() == "extends") return "a field outside sweep";
  const ScenarioSchema& schema = ScenarioSchema::Get();
  const Json* cur = &doc;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const Names prefix(tokens.begin(), tokens.begin() + i + 1);
    const Names parent_tokens(tokens.begin(), tokens.begin() + i);
    const Json parent = schema.NodeAt(parent_tokens).value_or(Json::object());
    if (!schema.NodeAt(prefix)) return "no key " + Json(tokens[i]).dump() + " there";
    if (parent.contains("items")) {
      if (cur == nullptr || !cur->is_array() || !IsArrayIndex(tokens[i]) ||
          std::stoul(tokens[i]) >= cur->size()) {
        return "no element " + tokens[i] + " in " + PointerOf(parent_tokens);
      }
      cur = &(*cur)[std::stoul(tokens[i])];
    } else {
      cur = cur != nullptr && cur->is_object() && cur->contains(tokens[i]) ? &(*cur)[tokens[i]]
                                                                           : nullptr;
    }
  }
  const Json node = *schema.NodeAt(tokens);
  const Json type = node.value("type", Json());
  const auto has = [&](const char* t) {
    return type == t || (type.is_array() && std::find(type.begin(), type.end(), t) != type.end());
  };
  if (number_only) return has("number") ? "" : "not a number field (uniform draws reals)";
  return has("number") || has("integer") || has("boolean") || node.contains("enum")
             ? ""
             : "not a number, boolean or enum field";
}

class SweepChecker {
 public:
  SweepChecker(const Json& doc, const fs::path& robots_dir, std::vector<Issue>* issues)
      : doc_(doc), robots_dir_(robots_dir), issues_(issues), base_(*issues) {}

  // Malformed entries are left to the schema's own issues.
  void Run() {
    const Json& sweep = doc_["sweep"];
    if (!sweep.is_object()) return;
    if (const auto grid = sweep.find("grid"); grid != sweep.end() && grid->is_array()) {
      for (size_t i = 0; i < grid->size(); ++i) {
        const std::string at = "/sweep/grid/" + std::to_string(i);
        const Json& axis = (*grid)[i];
        if (!axis.is_object() || !axis.contains("path")) continue;
        const Names paths = Paths(axis["path"], at + "/path", false);
        if (paths.empty() || !axis.contains("values") || !axis["values"].is_array()) continue;
        for (size_t k = 0; k < axis["values"].size(); ++k)
          Value(paths, axis["values"][k], at + "/values/" + std::to_string(k));
        Distinct(axis["values"], at + "/values");
      }
    }
    const auto random = sweep.find("random");
    if (random == sweep.end() || !random->is_object() || !random->contains("params")) return;
    const Json& params = (*random)["params"];
    for (size_t i = 0; params.is_array() && i < params.size(); ++i) {
      const std::string at = "/sweep/random/params/" + std::to_string(i);
      const Json& p = params[i];
      if (!p.is_object() || !p.contains("path") || p.contains("uniform") == p.contains("choice"))
        continue;
      if (p.contains("choice") && p["choice"].is_array()) Distinct(p["choice"], at + "/choice");
      const char* key = p.contains("uniform") ? "uniform" : "choice";
      const Names paths = Paths(p["path"], at + "/path", p.contains("uniform"));
      if (paths.empty() || !p[key].is_array()) continue;
      for (size_t k = 0; k < p[key].size(); ++k)
        Value(paths, p[key][k], at + "/" + key + "/" + std::to_string(k));
    }
  }

 private:
  // Two equal values of one axis would make two conditions with one job hash: the run would
  // die on the store's unique key midway. 1 and 1.0 are one value (the JSON they canonicalise
  // to is the same).
  void Distinct(const Json& values, const std::string& at) {
    std::map<std::string, size_t> first;
    for (size_t k = 0; k < values.size(); ++k) {
      const auto [it, fresh] = first.emplace(Canonical(values[k]), k);
      if (!fresh) {
        issues_->push_back(
            {at + "/" + std::to_string(k),
             "a value not already in the list (it is /" + std::to_string(it->second) + ")",
             values[k].dump()});
      }
    }
  }

  static std::string Canonical(const Json& v) {
    if (v.is_number()) return Json(v.get<double>()).dump();
    return nlohmann::json(v).dump();  // sorted keys: {"a":1,"b":2} equals {"b":2,"a":1}
  }

  // The normalized paths, or none when one of them is bad.
  Names Paths(const Json& path, const std::string& at, bool number_only) {
    const Json list = path.is_array() ? path : Json::array({path});
    Names out;
    bool ok = true;
    for (size_t j = 0; j < list.size(); ++j) {
      const std::string where = path.is_array() ? at + "/" + std::to_string(j) : at;
      if (!list[j].is_string()) return {};
      const std::string ptr = NormalizePointer(list[j].get<std::string>());
      const std::string problem = ptr.empty() ? "not a path" : PathProblem(doc_, ptr, number_only);
      if (!problem.empty()) {
        issues_->push_back({where,
                            number_only
                                ? "a path to a number field of the scenario"
                                : "a path to a number, boolean or enum field of the scenario",
                            list[j].dump() + " (" + problem + ")"});
        ok = false;
      }
      out.push_back(ptr);
    }
    return ok ? out : Names{};
  }

  void Value(const Names& paths, const Json& value, const std::string& at) {
    Json overrides = Json::object();
    for (const auto& p : paths) overrides[p] = value;
    std::vector<Issue> found;
    CheckDocument(Apply(doc_, overrides), robots_dir_, &found);
    for (const auto& issue : found) {
      // what is wrong without the value is already reported where it is
      const bool old = std::any_of(base_.begin(), base_.end(), [&](const Issue& b) {
        return b.pointer == issue.pointer && b.expected == issue.expected && b.got == issue.got;
      });
      if (!old) issues_->push_back({at, issue.expected, issue.got + " at " + issue.pointer});
    }
  }

  const Json& doc_;
  const fs::path& robots_dir_;
  std::vector<Issue>* issues_;
  const std::vector<Issue> base_;  // the document's own issues, before the sweep's
};

}  // namespace

std::vector<SweepPoint> SweepPoints(const std::optional<SweepSpec>& sweep) {
  std::vector<SweepPoint> grid = {SweepPoint{}};
  if (sweep && sweep->grid) {
    for (const GridAxis& axis : *sweep->grid) {
      std::vector<SweepPoint> next;
      for (const SweepPoint& point : grid) {
        for (const Json& value : axis.values) {
          SweepPoint p = point;
          Assign(&p, LabelName(axis.label, axis.paths), axis.paths, value);
          next.push_back(p);
        }
      }
      grid = next;
    }
  }
  if (!sweep || !sweep->random) return grid;
  const RandomSweep& random = *sweep->random;
  std::vector<SweepPoint> samples;
  for (int i = 0; i < random.count; ++i) {
    SweepPoint sample;
    sample.label = "#" + std::to_string(i);
    core::Rng rng(core::DeriveSeed({random.seed, static_cast<uint64_t>(i)}));
    for (const RandomParam& param : random.params) {
      const Json value = param.uniform ? Json(rng.Uniform((*param.uniform)[0], (*param.uniform)[1]))
                                       : (*param.choice)[rng.Below(param.choice->size())];
      Assign(&sample, LabelName(param.label, param.paths), param.paths, value);
    }
    samples.push_back(sample);
  }
  std::vector<SweepPoint> points;
  for (const SweepPoint& g : grid) {
    for (const SweepPoint& s : samples) {
      SweepPoint p = g;
      p.label += (p.label.empty() ? "" : " ") + s.label;
      for (const auto& [ptr, value] : s.overrides.items()) p.overrides[ptr] = value;
      points.push_back(p);
    }
  }
  return points;
}

std::vector<Condition> ExpandSweep(const Json& document, const fs::path& robots_dir) {
  std::optional<SweepSpec> sweep;
  if (document.contains("sweep")) sweep = FromJson<SweepSpec>(document["sweep"]);
  std::vector<Condition> conditions;
  std::vector<std::string> lines;
  for (const SweepPoint& point : SweepPoints(sweep)) {
    std::vector<Issue> issues;
    std::optional<ScenarioSpec> spec =
        CheckDocument(Apply(document, point.overrides), robots_dir, &issues);
    for (const auto& i : issues) {
      lines.push_back("condition " + point.label + ": " +
                      (i.pointer.empty() ? "" : i.pointer + ": ") + "expected " + i.expected +
                      ", got " + i.got);
    }
    if (spec) {
      conditions.push_back(
          {static_cast<int>(conditions.size()), point.label, point.overrides, *spec});
    }
  }
  if (!lines.empty()) throw ScenarioError(lines);
  return conditions;
}

std::vector<Condition> ExpandSweep(const LoadedScenario& scenario) {
  try {
    return ExpandSweep(scenario.document, scenario.robots_dir);
  } catch (const ScenarioError& e) {
    std::vector<std::string> lines;
    for (const auto& line : e.lines()) lines.push_back(scenario.file.string() + ": " + line);
    throw ScenarioError(lines);
  }
}

void CheckSweep(const Json& document, const fs::path& robots_dir, std::vector<Issue>* issues) {
  if (document.is_object() && document.contains("sweep")) {
    SweepChecker(document, robots_dir, issues).Run();
  }
}

}  // namespace solobench::scenario

#include "harness/scenario/scenario_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "harness/core/json_reader.h"
#include "harness/scenario/scenario_json.h"
#include "metrics/metric.h"
#include "robots/robot_spec.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Names = std::vector<std::string>;

bool Contains(const Names& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The member `key` of `v` when `v` is an object that has it.
const Json* Member(const Json* v, const char* key) {
  if (v == nullptr || !v->is_object()) return nullptr;
  const auto it = v->find(key);
  return it == v->end() ? nullptr : &*it;
}

std::string Index(const std::string& ptr, size_t i) { return ptr + "/" + std::to_string(i); }

// A number member, or `fallback` (the schema default) when it is missing or not a number.
double NumberOr(const Json* v, const char* key, double fallback) {
  const Json* m = Member(v, key);
  return m != nullptr && m->is_number() ? m->get<double>() : fallback;
}

// A number as the file wrote it (5, not 5.0), or the default it stands for.
std::string Text(const Json* v, const char* key, double fallback) {
  const Json* m = Member(v, key);
  return m != nullptr && m->is_number() ? m->dump() : Json(fallback).dump();
}

// Variants per robot.json, loaded once per process: sweeps check every point.
Names VariantsOf(const fs::path& robots_dir, const std::string& robot, std::string* error) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<Names, std::string>> cache;
  const std::string key = (robots_dir / robot).string();
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) {
    std::pair<Names, std::string> entry;
    try {
      for (const auto& v : robots::LoadRobotByName(robots_dir, robot).variants)
        entry.first.push_back(v.name);
    } catch (const std::exception& e) {
      entry.second = e.what();
      std::replace(entry.second.begin(), entry.second.end(), '\n', ' ');
    }
    it = cache.emplace(key, entry).first;
  }
  *error = it->second.second;
  return it->second.first;
}

class Checker {
 public:
  Checker(const Json& doc, const fs::path& robots_dir, std::vector<Issue>* issues)
      : doc_(doc), robots_dir_(robots_dir), issues_(issues), schema_issues_(*issues) {}

  void Run() {
    Robots();
    Rates();
    Commands();
    Bounds(doc_, "");
    Names tokens;
    Ranges(doc_, tokens);
    TerrainGrid();
    Policies();
    RandomParams();
    SummaryMetrics();
  }

 private:
  void Add(const std::string& ptr, const std::string& expected, const std::string& got) {
    issues_->push_back({ptr, expected, got});
  }

  // Whether the schema already found `ptr` (or something in it) wrong: a rule over a value the
  // schema rejected would only repeat the error.
  bool Bad(const std::string& ptr) const {
    return std::any_of(schema_issues_.begin(), schema_issues_.end(), [&](const Issue& i) {
      return i.pointer == ptr || i.pointer.rfind(ptr + "/", 0) == 0;
    });
  }

  // The run's printed table names catalogue metrics; a misspelt one would vanish silently.
  void SummaryMetrics() {
    const Json* names = Member(Member(&doc_, "outputs"), "summary_metrics");
    if (names == nullptr || !names->is_array()) return;
    for (size_t i = 0; i < names->size(); ++i) {
      const Json& n = (*names)[i];
      const std::string at = Index("/outputs/summary_metrics", i);
      if (!n.is_string() || Bad(at) || metrics::FindMetric(n.get<std::string>()) != nullptr)
        continue;
      Names known;
      for (const auto& m : metrics::MetricCatalog()) known.push_back(m.name);
      Add(at, "a metric of the catalogue: " + core::QuotedList(known), n.dump());
    }
  }

  void Robots() {
    const Json* robots = Member(&doc_, "robots");
    if (robots == nullptr || !robots->is_array()) return;
    const Names known = robots::ListRobots(robots_dir_);
    for (size_t i = 0; i < robots->size(); ++i) {
      const Json* robot = Member(&(*robots)[i], "robot");
      if (robot == nullptr || !robot->is_string()) continue;
      const std::string name = robot->get<std::string>(), ptr = Index("/robots", i) + "/robot";
      listed_.push_back(name);
      if (Bad(ptr)) continue;
      if (!Contains(known, name)) {
        Add(ptr,
            known.empty() ? "a robot under " + robots_dir_.string() + " (it has none)"
                          : "one of the robots " + core::QuotedList(known),
            robot->dump());
        continue;
      }
      if (Contains(robot_names_, name)) {
        Add(ptr, "a robot not listed before (one entry lists all its variants)", robot->dump());
      }
      robot_names_.push_back(name);
      const Json* variants = Member(&(*robots)[i], "variants");
      if (variants == nullptr || !variants->is_array()) continue;
      std::string error;
      const Names declared = VariantsOf(robots_dir_, name, &error);
      if (!error.empty()) {
        Add(ptr, "a robot whose robot.json loads", error);
        continue;
      }
      for (size_t j = 0; j < variants->size(); ++j) {
        const Json& v = (*variants)[j];
        const std::string vp = Index(Index("/robots", i) + "/variants", j);
        if (v.is_string() && !Bad(vp) && !Contains(declared, v.get<std::string>())) {
          Add(vp, "one of the variants of " + name + ": " + core::QuotedList(declared), v.dump());
        }
      }
    }
  }

  void Rates() {
    const Json* physics = Member(&doc_, "physics_hz");
    const Json* control = Member(&doc_, "control_hz");
    const auto rate = [](const Json* v, int64_t fallback) -> int64_t {
      if (v == nullptr) return fallback;
      return v->is_number_integer() ? v->get<int64_t>() : 0;
    };
    const int64_t p = rate(physics, 1000), c = rate(control, 50);
    if (p > 0 && c > 0 && p % c != 0 && !Bad("/physics_hz") && !Bad("/control_hz")) {
      if (control != nullptr) {
        Add("/control_hz", "a divisor of physics_hz (" + std::to_string(p) + ")", control->dump());
      } else {
        Add("/physics_hz", "a multiple of control_hz (50, the default)", physics->dump());
      }
    }
    const Json* metrics = Member(&doc_, "metrics");
    const double steady = NumberOr(metrics, "steady_start_s", 5.0);
    const double duration = NumberOr(&doc_, "duration_s", 15.0);
    if (steady >= duration && !Bad("/metrics/steady_start_s") && !Bad("/duration_s")) {
      if (Member(metrics, "steady_start_s") != nullptr) {
        Add("/metrics/steady_start_s",
            "a time before duration_s (" + Text(&doc_, "duration_s", 15.0) + ")",
            Text(metrics, "steady_start_s", 5.0));
      } else {
        Add("/duration_s", "a duration after metrics.steady_start_s (5, the default)",
            Text(&doc_, "duration_s", 15.0));
      }
    }
  }

  void Commands() {
    const Json* commands = Member(&doc_, "commands");
    const Json* kind = Member(commands, "kind");
    const Json* schedule = Member(commands, "schedule");
    if (kind != nullptr && *kind == "schedule" &&
        (schedule == nullptr || (schedule->is_array() && schedule->empty()))) {
      Add("/commands/schedule", "at least one segment for kind \"schedule\"",
          schedule == nullptr ? "missing key" : "[]");
    }
    if (schedule != nullptr && schedule->is_array()) {
      for (size_t i = 1; i < schedule->size(); ++i) {
        const double prev = NumberOr(&(*schedule)[i - 1], "start_s", 0.0);
        const double start = NumberOr(&(*schedule)[i], "start_s", 0.0);
        const std::string at = Index("/commands/schedule", i) + "/start_s";
        if (start <= prev && !Bad(at) && !Bad(Index("/commands/schedule", i - 1) + "/start_s")) {
          Add(at,
              "number > " + Text(&(*schedule)[i - 1], "start_s", 0.0) +
                  " (segments sorted by start_s)",
              Text(&(*schedule)[i], "start_s", 0.0));
        }
      }
    }
    const Json* points = Member(Member(commands, "waypoints"), "points_m");
    if (kind != nullptr && *kind == "waypoints" &&
        (points == nullptr || (points->is_array() && points->empty()))) {
      Add("/commands/waypoints/points_m", "at least one point for kind \"waypoints\"",
          points == nullptr ? "missing key" : "[]");
    }
  }

  // Every "uniform": [lo, hi] (distributions, random sweep params). Backend params are
  // free-form, and sweep values are checked where they land (CheckSweep).
  void Bounds(const Json& v, const std::string& ptr) {
    if (v.is_object()) {
      for (const auto& [key, child] : v.items()) {
        const std::string p = ptr + PointerOf({key});
        if (key == "params" && (ptr == "/policy" || ptr.rfind("/policies/", 0) == 0)) continue;
        if (key == "values" || key == "choice") continue;
        if (key == "uniform" && child.is_array() && child.size() == 2 && child[0].is_number() &&
            child[1].is_number() && child[0] > child[1] && !Bad(p)) {
          Add(p, "[lo, hi] with lo <= hi", child.dump());
        }
        Bounds(child, p);
      }
    } else if (v.is_array()) {
      for (size_t i = 0; i < v.size(); ++i) Bounds(v[i], Index(ptr, i));
    }
  }

  // Distributions whose schema node gives an "x-range" [lo, hi]: every value the distribution
  // can draw must lie in it (a number, a constant, both ends of a uniform, ±symmetric), so that
  // no setting the simulation cannot represent reaches an episode.
  void Ranges(const Json& v, Names& tokens) {
    if (!tokens.empty()) {
      const std::optional<Json> node = ScenarioSchema::Get().NodeAt(tokens);
      if (!node) return;  // an unknown key, which the schema reports
      if (const auto range = node->find("x-range"); range != node->end()) {
        CheckRange(v, PointerOf(tokens), *range);
        return;
      }
    }
    if (v.is_object()) {
      for (const auto& [key, child] : v.items()) {
        if (key == "params" || key == "sweep") continue;  // free-form, or checked where it lands
        tokens.push_back(key);
        Ranges(child, tokens);
        tokens.pop_back();
      }
    } else if (v.is_array()) {
      for (size_t i = 0; i < v.size(); ++i) {
        tokens.push_back(std::to_string(i));
        Ranges(v[i], tokens);
        tokens.pop_back();
      }
    }
  }

  void CheckRange(const Json& v, const std::string& ptr, const Json& range) {
    if (Bad(ptr) || !range.is_array() || range.size() != 2) return;
    double lo = 0, hi = 0;
    if (v.is_number()) {
      lo = hi = v.get<double>();
    } else if (const Json* c = Member(&v, "constant"); c != nullptr && c->is_number()) {
      lo = hi = c->get<double>();
    } else if (const Json* u = Member(&v, "uniform"); u != nullptr && u->is_array() &&
                                                      u->size() == 2 && (*u)[0].is_number() &&
                                                      (*u)[1].is_number()) {
      lo = (*u)[0].get<double>();
      hi = (*u)[1].get<double>();
    } else if (const Json* m = Member(&v, "symmetric"); m != nullptr && m->is_number()) {
      hi = std::abs(m->get<double>());
      lo = -hi;
    } else {
      return;  // a malformed distribution: the schema's to report
    }
    const double min = range[0].get<double>(), max = range[1].get<double>();
    if (lo >= min && hi <= max) return;  // NaN fails both
    std::ostringstream within;
    within << "values in [" << min << ", " << max << "] (what the simulation supports here)";
    Add(ptr, within.str(), v.dump());
  }

  // Height samples are a grid of (size / horizontal_scale)^2 cells (plus the border): a
  // kilometre at a micrometre would not fit in memory, so the grid's size is bounded.
  void TerrainGrid() {
    const Json* terrain = Member(&doc_, "terrain");
    const Json* kind = Member(terrain, "kind");
    if (kind == nullptr || !kind->is_string() || *kind == "flat") return;
    const auto number = [&](const char* key, double fallback) {
      const Json* x = Member(terrain, key);
      return x != nullptr && x->is_number() ? x->get<double>() : fallback;
    };
    const double size = number("size_m", 8.0), border = number("border_m", 12.0);
    const double scale = number("horizontal_scale_m", 0.1);
    if (Bad("/terrain") || !(scale > 0)) return;
    const double side = (size + 2 * border) / scale;
    constexpr double kMaxSide = 8192;  // 67 M samples, 0.5 GB of doubles
    if (side <= kMaxSide) return;
    std::ostringstream got;
    got << number("horizontal_scale_m", 0.1) << " (" << side << " samples along a side of "
        << size + 2 * border << " m with the border)";
    Add("/terrain/horizontal_scale_m",
        "a spacing giving at most 8192 samples along the terrain's side", got.str());
  }

  void Policies() {
    const Json* policies = Member(&doc_, "policies");
    if (policies == nullptr || !policies->is_array()) return;
    Names gaits = {"none"};
    if (const Json* g = Member(&doc_, "gaits"); g != nullptr && g->is_array()) {
      gaits.clear();
      for (const auto& x : *g) {
        if (x.is_string()) gaits.push_back(x.get<std::string>());
      }
    }
    for (size_t i = 0; i < policies->size(); ++i) {
      const Json& entry = (*policies)[i];
      const Json* robot = Member(&entry, "robot");
      if (robot != nullptr && robot->is_string() && *robot != "" &&
          !Contains(listed_, robot->get<std::string>())) {
        Add(Index("/policies", i) + "/robot",
            "one of the scenario's robots " + core::QuotedList(listed_) + " or \"\" (any)",
            robot->dump());
      }
      const Json* gait = Member(&entry, "gait");
      if (gait != nullptr && gait->is_string() && *gait != "" &&
          !Contains(gaits, gait->get<std::string>())) {
        Add(Index("/policies", i) + "/gait",
            "one of the scenario's gaits " + core::QuotedList(gaits) + " or \"\" (any)",
            gait->dump());
      }
    }
  }

  void RandomParams() {
    const Json* params = Member(Member(Member(&doc_, "sweep"), "random"), "params");
    if (params == nullptr || !params->is_array()) return;
    for (size_t i = 0; i < params->size(); ++i) {
      const Json& p = (*params)[i];
      if (!p.is_object()) continue;
      if (p.contains("uniform") == p.contains("choice")) {
        Add(Index("/sweep/random/params", i), "exactly one of the keys uniform, choice",
            DescribeValue(p));
      }
    }
  }

  const Json& doc_;
  const fs::path& robots_dir_;
  std::vector<Issue>* issues_;
  const std::vector<Issue> schema_issues_;  // what the schema found, before these rules
  Names robot_names_;                       // known robots, for duplicates
  Names listed_;                            // every robot name written, for policies entries
};

// sim::ValidateTerrainSpec says "TerrainSpec.uneven.step_m = 0.001: must be ...".
Issue TerrainIssue(const std::string& what) {
  const std::string prefix = "TerrainSpec.";
  const size_t eq = what.find(" = "), colon = what.find(": ", eq == std::string::npos ? 0 : eq);
  if (what.rfind(prefix, 0) != 0 || eq == std::string::npos || colon == std::string::npos) {
    return {"/terrain", "a terrain the generator accepts", what};
  }
  std::string field = what.substr(prefix.size(), eq - prefix.size());
  std::replace(field.begin(), field.end(), '.', '/');
  return {"/terrain/" + field,
          "a value the terrain generator accepts (" + what.substr(colon + 2) + ")",
          what.substr(eq + 3, colon - eq - 3)};
}

}  // namespace

std::optional<ScenarioSpec> CheckDocument(const Json& document, const fs::path& robots_dir,
                                          std::vector<Issue>* issues) {
  const size_t before = issues->size();
  const std::vector<Issue> schema = ScenarioSchema::Get().Validate(document);
  issues->insert(issues->end(), schema.begin(), schema.end());
  Checker(document, robots_dir, issues).Run();
  if (issues->size() > before) return std::nullopt;
  ScenarioSpec spec;
  try {
    Json doc = document;
    doc.erase("extends");
    spec = FromJson<ScenarioSpec>(doc);
  } catch (const std::invalid_argument& e) {
    // the schema should have caught it: say so rather than lose the error
    issues->push_back({"", "a document the schema and the mapping agree on", e.what()});
    return std::nullopt;
  }
  try {
    sim::ValidateTerrainSpec(spec.terrain);
  } catch (const std::invalid_argument& e) {
    issues->push_back(TerrainIssue(e.what()));
    return std::nullopt;
  }
  return spec;
}

}  // namespace solobench::scenario

#include "harness/run/plan.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "harness/core/json_reader.h"
#include "harness/policy/backends.h"

namespace solobench::run {

namespace {

namespace fs = std::filesystem;

// Why `file` cannot be a policy file, or "" when it can be read as one.
std::string PolicyFileProblem(const fs::path& file) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) return "no such file";
  if (fs::is_directory(st)) return "a directory";
  if (!fs::is_regular_file(st)) return "not a regular file";  // a device would read forever
  return "";
}

// One scenario file into `plan`, its problems into `lines`.
class ScenarioPlanner {
 public:
  ScenarioPlanner(const fs::path& file, const PlanOptions& options, Plan& plan,
                  std::vector<std::string>& lines)
      : file_(file.string()), options_(options), plan_(plan), lines_(lines) {}

  void Run() {
    scenario::LoadOptions load;
    load.sets = options_.sets;
    load.robots_dir = options_.robots_dir;
    PlannedScenario s;
    try {
      s.loaded = scenario::LoadScenario(file_, load);
      s.conditions = scenario::ExpandSweep(s.loaded);  // every combination, checked once
    } catch (const scenario::ScenarioError& e) {
      lines_ = e.lines();
      return;
    }
    if (!CountFits(s) || !LoadModels(s.loaded.spec) || !LoadPolicies(s)) return;
    s.hash = ScenarioHash(s.loaded.spec);
    std::vector<EpisodeJob> jobs =
        ExpandJobs(s.loaded, s.conditions, plan_.jobs.size(), options_.expand, plan_.resources);
    for (auto& j : jobs) plan_.jobs.push_back(std::move(j));
    plan_.scenarios.push_back(std::move(s));
  }

 private:
  void Line(const std::string& pointer, const std::string& expected, const std::string& got) {
    const std::string line = file_ + ": " + pointer + ": expected " + expected + ", got " + got;
    if (seen_.insert(line).second) lines_.push_back(line);
  }

  bool LoadModels(const scenario::ScenarioSpec& spec) {
    for (size_t i = 0; i < spec.robots.size(); ++i) {
      try {
        plan_.resources.Model(options_.robots_dir, spec.robots[i].robot);
      } catch (const std::exception& e) {
        Line("/robots/" + std::to_string(i) + "/robot", "a robot whose model loads", e.what());
      }
    }
    return lines_.empty();
  }

  // Every policy any condition, robot and gait uses, whatever the shard: a shard refuses what
  // the whole run would.
  bool LoadPolicies(const PlannedScenario& s) {
    for (const scenario::Condition& c : s.conditions) {
      for (const scenario::RobotEntry& entry : c.spec.robots) {
        CheckContactSet(c, entry.robot);
        for (const std::string& gait : c.spec.gaits) LoadPolicy(c, entry.robot, gait);
      }
    }
    return lines_.empty();
  }

  void LoadPolicy(const scenario::Condition& c, const std::string& robot, const std::string& gait) {
    const episode::PolicySpec policy = scenario::PolicyFor(c.spec, robot, gait);
    const std::string at = scenario::PolicyPointer(c.spec, robot, gait);
    if (!policy.file.empty()) {
      const std::string problem = PolicyFileProblem(policy.file);
      if (!problem.empty()) {
        Line(at + "/file", "a policy file for " + robot + " " + gait,
             "\"" + policy.file + "\" (" + problem + ")");
        return;
      }
    }
    const std::pair<std::string, std::string> key = {robot, PolicyIdentity(policy)};
    auto& loaded = plan_.resources.policies[key];
    if (!loaded) {
      try {
        loaded = episode::MakePolicy(policy, *plan_.resources.models.at(robot));
      } catch (const std::exception& e) {
        plan_.resources.policies.erase(key);
        // a backend's message may hold several lines (a manifest lists every problem)
        std::istringstream what(e.what());
        for (std::string line; std::getline(what, line);)
          Line(at, "a policy that loads for " + robot + " " + gait, line);
        return;
      }
    }
    // each scenario's rates, a shared policy's too
    if (!policy.ignore_trained_rates) CheckRates(*loaded, c.spec, at);
  }

  // Every job is held in memory (its spec included, about a kilobyte): a file asking for
  // billions of episodes would exhaust the memory before the first one ran.
  bool CountFits(const PlannedScenario& s) {
    constexpr double kMaxEpisodes = 200000;
    double episodes = 0;
    for (const scenario::Condition& c : s.conditions) {
      double combos = 0;
      for (const scenario::RobotEntry& r : c.spec.robots) combos += r.variants.size();
      const int per_repeat = options_.expand.episodes_override > 0
                                 ? options_.expand.episodes_override
                                 : c.spec.episodes;
      episodes += combos * std::max<size_t>(1, c.spec.gaits.size()) * c.spec.repeats * per_repeat;
    }
    if (episodes <= kMaxEpisodes) return true;
    std::ostringstream got;
    got.precision(15);
    got << episodes << " (conditions x robot variants x gaits x repeats x episodes)";
    Line("/episodes", "at most 200000 episodes in one run (split a larger one into runs)",
         got.str());
    return false;
  }

  // termination.contacts names a set every robot of the scenario must have in robot.json.
  void CheckContactSet(const scenario::Condition& c, const std::string& robot) {
    const std::string& name = c.spec.termination.contacts;
    const auto it = plan_.resources.models.find(robot);
    if (it == plan_.resources.models.end() || it->second->termination_sets.count(name) > 0) return;
    if (!seen_.insert("contacts " + robot + " " + name).second) return;
    core::Names sets;
    for (const auto& [set, links] : it->second->termination_sets) sets.push_back(set);
    Line("/termination/contacts",
         "one of " + robot + "'s termination-contact sets " + core::QuotedList(sets),
         "\"" + name + "\"");
  }

  // A policy made for other rates would run, at the wrong ones, without a word.
  void CheckRates(const episode::Policy& policy, const scenario::ScenarioSpec& spec,
                  const std::string& at) {
    const std::string override_hint = " (or set ignore_trained_rates to run at the scenario's)";
    if (const std::optional<double> hz = policy.control_hz(); hz && *hz != spec.control_hz) {
      std::ostringstream rates;
      rates << "the scenario's control_hz " << spec.control_hz << ", a policy made for " << *hz
            << " Hz (its manifest's control_hz)" << override_hint;
      Line(at, "a policy made for the scenario's control rate", rates.str());
    }
    if (const std::optional<double> hz = policy.physics_hz();
        hz && std::abs(*hz - spec.physics_hz) > 1e-9 * spec.physics_hz) {
      std::ostringstream rates;
      rates.precision(12);
      rates << "the scenario's physics_hz " << spec.physics_hz << ", a policy trained at " << *hz
            << " Hz (its manifest's physics_dt_s or decimation)" << override_hint;
      Line(at, "a policy trained at the scenario's physics rate", rates.str());
    }
  }

  const std::string file_;
  const PlanOptions& options_;
  Plan& plan_;
  std::vector<std::string>& lines_;
  std::set<std::string> seen_;  // a policy shared by many conditions is reported once
};

}  // namespace

Plan MakePlan(const std::vector<fs::path>& files, const PlanOptions& options) {
  policy::RegisterBackends();
  Plan plan;
  for (const fs::path& file : files) {
    std::vector<std::string> lines;
    try {
      ScenarioPlanner(file, options, plan, lines).Run();
    } catch (const std::exception& e) {
      // a missing schema or robots folder is still a line about this file, not a crash
      lines.push_back(file.string() + ": expected a scenario that can be checked, got " + e.what());
    }
    for (auto& l : lines) plan.problems.push_back(std::move(l));
  }
  return plan;
}

void ThrowIfProblems(const Plan& plan) {
  if (!plan.problems.empty()) throw scenario::ScenarioError(plan.problems);
}

}  // namespace solobench::run

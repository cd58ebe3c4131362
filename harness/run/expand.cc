#include "harness/run/expand.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "harness/core/hash.h"
#include "harness/scenario/scenario_json.h"

namespace solobench::run {

std::string PolicyIdentity(episode::PolicySpec policy) {
  if (!policy.file.empty()) {
    std::ifstream in(policy.file, std::ios::binary);
    if (in) {
      std::ostringstream bytes;
      bytes << in.rdbuf();
      policy.file = "content:" + core::HashHex(bytes.str());
    }
  }
  nlohmann::ordered_json text = scenario::ToJson(policy);
  // runs at the scenario's rates either way: the rates themselves are in the scenario hash
  text.erase("ignore_trained_rates");
  return text.dump();
}

std::string ScenarioHash(const scenario::ScenarioSpec& spec) {
  scenario::ScenarioSpec deciding = spec;
  deciding.description.clear();
  deciding.episodes = 1;
  deciding.repeats = 1;
  deciding.outputs = scenario::OutputSpec{};
  deciding.render = scenario::RenderSection{};
  deciding.sweep.reset();
  // each job names its robot, variant, gait and policy itself: adding a robot or a gait to a
  // scenario keeps the hashes of the jobs already run
  deciding.robots.clear();
  deciding.gaits.clear();
  deciding.policy = episode::PolicySpec{};
  deciding.policies.clear();
  nlohmann::ordered_json text = scenario::ToJson(deciding);
  // Output keys added since results version 1 decide no episode and were not in its hashes;
  // leaving them out keeps stored results findable.
  for (const char* key : {"summary_metrics", "paper_table", "table_note"})
    text["outputs"].erase(key);
  // and the rate override (added later; the rates themselves are in the hash)
  text["policy"].erase("ignore_trained_rates");
  // likewise the heading command's settings, which only a heading command reads
  if (text["commands"].value("kind", "") != "heading") text["commands"].erase("heading");
  return core::HashHex(text.dump());
}

void ParseShard(const std::string& text, ExpandOptions* options) {
  const auto slash = text.find('/');
  try {
    size_t used_i = 0, used_n = 0;
    const int i = std::stoi(text.substr(0, slash), &used_i);
    const int n = std::stoi(text.substr(slash + 1), &used_n);
    if (slash == std::string::npos || used_i != slash || used_n != text.size() - slash - 1 ||
        n < 1 || i < 0 || i >= n)
      throw std::invalid_argument("");
    options->shard_index = i;
    options->shard_count = n;
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected i/N with 0 <= i < N, got \"" + text + "\"");
  }
}

std::vector<EpisodeJob> ExpandJobs(const scenario::LoadedScenario& loaded,
                                   const std::vector<scenario::Condition>& conditions,
                                   size_t first_index, const ExpandOptions& options,
                                   RunResources& resources) {
  std::vector<EpisodeJob> jobs;
  size_t index = first_index;
  for (const scenario::Condition& c : conditions) {
    const scenario::ScenarioSpec& spec = c.spec;
    const std::string scenario_hash = ScenarioHash(spec);
    const int episodes = options.episodes_override > 0 ? options.episodes_override : spec.episodes;
    for (const scenario::RobotEntry& entry : spec.robots) {
      resources.Model(loaded.robots_dir, entry.robot);
      const std::string& model_hash = resources.model_hashes.at(entry.robot);
      for (const std::string& variant : entry.variants) {
        const sim::SimulationSpec sim = scenario::SimulationSpecFor(spec, variant);
        for (const std::string& gait : spec.gaits) {
          const episode::PolicySpec policy = scenario::PolicyFor(spec, entry.robot, gait);
          const std::string policy_json = PolicyIdentity(policy);
          const std::string policy_label =
              policy.file.empty()
                  ? policy.backend
                  : policy.backend + ":" + std::filesystem::path(policy.file).filename().string();
          for (int r = 0; r < spec.repeats; ++r) {
            for (int e = 0; e < episodes; ++e, ++index) {
              if (static_cast<int>(index % options.shard_count) != options.shard_index) continue;
              EpisodeJob j;
              j.index = index;
              j.scenario = spec.name;
              j.scenario_hash = scenario_hash;
              j.model_hash = model_hash;
              j.robot = entry.robot;
              j.variant = variant;
              j.gait = gait;
              j.policy = policy_label;
              j.policy_json = policy_json;
              j.condition = c.overrides.dump();
              j.condition_label = c.label;
              j.repeat = r;
              j.episode = e;
              j.seed = EpisodeSeed(spec.seed, r, e);
              j.spec.sim = sim;
              j.spec.commands = spec.commands;
              j.spec.policy = policy;
              j.spec.duration_s = spec.duration_s;
              j.spec.metrics = spec.metrics;
              j.spec.metrics.expected_gait = gait;
              FinalizeJob(j);
              jobs.push_back(std::move(j));
            }
          }
        }
      }
    }
  }
  return jobs;
}

}  // namespace solobench::run

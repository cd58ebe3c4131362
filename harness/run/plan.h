// Plan: everything a command needs before its first episode, built once from scenario files and
// `--set` overrides: each file loaded and checked (schema, rules, every sweep combination), its
// jobs expanded, each robot model and each policy loaded once. Every problem of every file is
// collected, those of the files a scenario refers to included (robot models; policy files:
// present, a regular file, readable by their backend for that robot), so `validate`, `run` and
// `render` refuse exactly the same inputs, before any episode runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/run/executor.h"
#include "harness/run/expand.h"
#include "harness/scenario/scenario_load.h"
#include "harness/scenario/sweep.h"

namespace solobench::run {

struct PlanOptions {
  std::vector<std::string> sets;  // --set PATH=VALUE, applied to every file
  std::filesystem::path robots_dir = robots::DefaultRobotsDir();
  ExpandOptions expand;  // --episodes, --shard
};

struct PlannedScenario {
  scenario::LoadedScenario loaded;
  std::vector<scenario::Condition> conditions;  // one per sweep point
  std::string hash;                             // ScenarioHash(loaded.spec), for provenance
};

struct Plan {
  std::vector<PlannedScenario> scenarios;  // in file order; a file with problems is left out
  std::vector<EpisodeJob> jobs;            // every scenario's, indexed across the files
  RunResources resources;                  // each robot's model and each policy, loaded once
  // One line per problem, "FILE: /json/pointer: expected ..., got ...", files in the order
  // given; empty when every file can run.
  std::vector<std::string> problems;
};

Plan MakePlan(const std::vector<std::filesystem::path>& files, const PlanOptions& options);

// Throws scenario::ScenarioError with every problem line when the plan has any.
void ThrowIfProblems(const Plan& plan);

}  // namespace solobench::run

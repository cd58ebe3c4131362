// Expansion: loaded scenarios into the episode job list (condition × robot × variant × gait ×
// repeat × episode, in that nesting order).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/run/executor.h"
#include "harness/run/job.h"
#include "harness/scenario/sweep.h"

namespace solobench::run {

struct ExpandOptions {
  int episodes_override = 0;  // > 0: this many episodes per repeat instead of the scenario's
  int shard_index = 0;        // keep jobs with index % shard_count == shard_index
  int shard_count = 1;
};

// Jobs of one loaded scenario, indexed from `first_index`. The scenario hash covers what
// decides an episode and no more (not episodes, repeats, outputs, the description, the robot
// list or gaits, which each job names itself; policies by file content, not path), so asking
// for more episodes or adding a robot later keeps the hashes of the jobs already run and
// --resume adds only the new ones.
// Each robot's model is taken from `resources` (loaded there on first use), so a plan parses
// every URDF once.
std::vector<EpisodeJob> ExpandJobs(const scenario::LoadedScenario& loaded,
                                   const std::vector<scenario::Condition>& conditions,
                                   size_t first_index, const ExpandOptions& options,
                                   RunResources& resources);

// The policy as the job hash sees it (EpisodeJob::policy_json): the spec as canonical JSON with
// its file by content, not by path, so the same policy checked out in another folder or on
// another machine names the same jobs. The file must be a regular file (a Plan checks).
std::string PolicyIdentity(episode::PolicySpec policy);

// The hash of a condition's spec as ExpandJobs uses it.
std::string ScenarioHash(const scenario::ScenarioSpec& spec);

// Parses "i/N" (0 ≤ i < N); throws std::invalid_argument otherwise.
void ParseShard(const std::string& text, ExpandOptions* options);

}  // namespace solobench::run

// EpisodeJob: everything that decides one episode, and the hash that names it.
//
// The same job gives the same bits on any thread, shard or machine: the seed and every spec
// value are in the job, nothing comes from the executor. The hash keys the result store, so a
// resumed run skips exactly the jobs already stored.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/episode/episode.h"
#include "metrics/record.h"

namespace solobench::run {

// The key fields (metrics::EpisodeKey) are the ones its row carries: job_hash (set by
// FinalizeJob), scenario (name), robot, variant, gait, policy (a label: the backend, plus the
// file when there is one), condition (canonical JSON of the sweep point, "{}" without one),
// condition_label ("push=0.5"), repeat, episode and seed (< 2^63, so that SQLite's signed
// INTEGER holds it).
struct EpisodeJob : metrics::EpisodeKey {
  EpisodeJob() { condition = "{}"; }
  size_t index = 0;           // position in the expanded job list (output order)
  std::string scenario_hash;  // hash of the resolved scenario (this condition), hex
  std::string model_hash;     // hash of the robot's robot.json and URDF text, hex
  std::string policy_json;    // the resolved PolicySpec as canonical JSON (PolicyIdentity)
  episode::EpisodeSpec spec;
};

// The episode seed for (scenario seed, repeat, episode): independent of robot, variant and
// condition, so solo8 and solo9 meet the same terrain and pushes (common random numbers).
uint64_t EpisodeSeed(uint64_t scenario_seed, int repeat, int episode);

// Fills job.job_hash from every field that decides the episode (not index or labels).
void FinalizeJob(EpisodeJob& job);

// Hash of a robot's files (robot.json and its URDF), so that editing a model invalidates the
// stored results of its jobs.
std::string ModelHash(const sim::RobotModel& model);

}  // namespace solobench::run

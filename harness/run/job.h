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

namespace solobench::run {

struct EpisodeJob {
  size_t index = 0;           // position in the expanded job list (output order)
  std::string scenario;       // scenario name
  std::string scenario_hash;  // hash of the resolved scenario (this condition), hex
  std::string model_hash;     // hash of the robot's robot.json and URDF text, hex
  std::string robot, variant, gait;
  std::string policy;            // label: backend, plus file when there is one
  std::string policy_json;       // the resolved PolicySpec as canonical JSON
  std::string condition = "{}";  // canonical JSON of the sweep point
  std::string condition_label;   // "push=0.5"
  int repeat = 0, episode = 0;
  uint64_t seed = 0;  // < 2^63 so that SQLite's signed INTEGER holds it
  episode::EpisodeSpec spec;
  std::string hash;  // JobHash(*this), set by FinalizeJob
};

// 128-bit content hash as 32 hex digits (two independent 64-bit FNV-1a variants). Not
// cryptographic: it names results, it does not authenticate them.
std::string HashHex(const std::string& bytes);

// The episode seed for (scenario seed, repeat, episode): independent of robot, variant and
// condition, so solo8 and solo9 meet the same terrain and pushes (common random numbers).
uint64_t EpisodeSeed(uint64_t scenario_seed, int repeat, int episode);

// Fills job.hash from every field that decides the episode (not index or labels).
void FinalizeJob(EpisodeJob& job);

// Hash of a robot's files (robot.json and its URDF), so that editing a model invalidates the
// stored results of its jobs.
std::string ModelHash(const sim::RobotModel& model);

}  // namespace solobench::run

// EpisodeRecord: one finished episode as a flat row: the store's row, the reporters' input.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "harness/core/status.h"

namespace solobench::metrics {

// What names an episode: the fields a job (harness/run/job.h) and its row share.
struct EpisodeKey {
  std::string job_hash;         // identifies everything that decided the episode (hex)
  std::string scenario;         // scenario name
  std::string robot;            // "solo9"
  std::string variant;          // "default", "fixed", "free"
  std::string gait;             // "trot", "leap", "crawl", or "" for stand-ins
  std::string policy;           // policy name / file
  std::string condition;        // canonical JSON of the sweep point, "{}" when none
  std::string condition_label;  // human-readable, e.g. "push=0.5"
  int repeat = 0;               // repeat index (the paper's ± is over repeats)
  int episode = 0;              // episode index within the repeat
  uint64_t seed = 0;            // the episode's RNG seed
};

struct EpisodeRecord : EpisodeKey {
  core::EpisodeStatus status = core::EpisodeStatus::kRunning;  // how it ended
  std::string reason;                                          // termination rule or error message
  double end_time_s = 0;                                       // simulated time when it ended
  double wall_s = 0;                      // wall time it took (not part of determinism)
  std::map<std::string, double> metrics;  // name -> value; NaN where it does not apply
};

}  // namespace solobench::metrics

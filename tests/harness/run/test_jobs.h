// Small hand-built job lists for the run tests (the scenario loader is tested on its own).
#pragma once

#include <filesystem>

#include "harness/run/job.h"

namespace solobench::run::testing {

inline std::filesystem::path RobotsDir() {
  return std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "robots";
}

// `n` short episodes alternating solo8 / solo9 on uneven ground with Table I randomization.
inline std::vector<EpisodeJob> ShortJobs(int n, double duration_s = 0.4) {
  std::vector<EpisodeJob> jobs;
  for (int i = 0; i < n; ++i) {
    EpisodeJob j;
    j.index = i;
    j.scenario = "test";
    j.scenario_hash = "s";
    j.robot = i % 2 ? "solo9" : "solo8";
    j.variant = "default";
    j.policy = "pd_hold";
    j.policy_json = "{\"backend\":\"pd_hold\"}";
    j.repeat = i / 4;
    j.episode = i % 4;
    j.seed = EpisodeSeed(7, j.repeat, j.episode);
    j.spec.duration_s = duration_s;
    j.spec.metrics.steady_start_s = 0.1;
    j.spec.sim.terrain.kind = sim::TerrainKind::kUneven;
    j.spec.sim.randomization = sim::RandomizationSpec::PaperTableI();
    FinalizeJob(j);
    jobs.push_back(j);
  }
  return jobs;
}

}  // namespace solobench::run::testing

// Hand-made groups of episodes for the baseline and regression tests.
#pragma once

#include <string>
#include <vector>

#include "metrics/record.h"

namespace solobench::reports::fixtures {

// n episodes of solo9's trot in scenario "ci" under condition `label`: the first `survived`
// survive, the rest fall; forward speed errors spread around `speed` (mean exactly `speed`).
inline std::vector<metrics::EpisodeRecord> CheckEpisodes(const std::string& label, int n,
                                                         int survived, double speed,
                                                         double spread = 0.01) {
  std::vector<metrics::EpisodeRecord> out;
  for (int e = 0; e < n; ++e) {
    metrics::EpisodeRecord r;
    r.scenario = "ci";
    r.robot = "solo9";
    r.variant = "default";
    r.gait = "trot";
    r.condition_label = label;
    r.episode = e;
    r.job_hash = label + std::to_string(e);
    r.status = e < survived ? core::EpisodeStatus::kSurvived : core::EpisodeStatus::kFell;
    r.metrics["forward_speed_error_m_s"] = speed + spread * ((e % 5) - 2);
    out.push_back(r);
  }
  return out;
}

}  // namespace solobench::reports::fixtures

// Hand-made episodes for the reporter tests: small enough to check by eye in the golden files,
// varied enough to exercise every column (all four statuses, NaN metrics, two repeats).
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "metrics/metric.h"
#include "metrics/record.h"
#include "reports/aggregate.h"
#include "reports/provenance.h"

namespace solobench::reports::fixtures {

// Own list, not metrics::MetricCatalog(): these tests must not change when the catalogue does.
inline std::vector<metrics::MetricInfo> Metrics() {
  return {
      {"yaw_rate_mae_rad_s", "rad/s", metrics::Direction::kLowerIsBetter, "yaw-rate error"},
      {"distance_m", "m", metrics::Direction::kHigherIsBetter, "distance walked"},
      {"slip_pct", "%", metrics::Direction::kNeither, "foot slip; NaN when the robot fell"},
  };
}

// solo8 and solo9 under push=0.5 and push=1.0; 2 repeats x 3 episodes each.
// solo8 at push=1.0: episode 1 falls in both repeats, repeat 1 episode 2 diverges;
// solo9 at push=1.0: repeat 0 episode 2 ends in error. Everything else survives.
inline std::vector<metrics::EpisodeRecord> Records() {
  std::vector<metrics::EpisodeRecord> records;
  for (const std::string robot : {"solo8", "solo9"}) {
    for (const double push_m_s : {0.5, 1.0}) {
      for (int repeat = 0; repeat < 2; ++repeat) {
        for (int episode = 0; episode < 3; ++episode) {
          metrics::EpisodeRecord r;
          r.scenario = "push_sweep";
          r.robot = robot;
          r.variant = "default";
          r.gait = "trot";
          r.policy = robot + "_trot.pt";
          r.condition_label = push_m_s == 0.5 ? "push=0.5" : "push=1.0";
          r.condition = push_m_s == 0.5 ? R"({"push_m_s":0.5})" : R"({"push_m_s":1.0})";
          r.repeat = repeat;
          r.episode = episode;
          r.seed = static_cast<uint64_t>(1000 + records.size());
          r.job_hash = "job" + std::to_string(records.size());
          r.status = core::EpisodeStatus::kSurvived;
          r.reason = "time limit";
          r.end_time_s = 15;
          r.wall_s = 0.5;
          if (robot == "solo8" && push_m_s == 1.0 && episode == 1) {
            r.status = core::EpisodeStatus::kFell;
            r.reason = "base height below 0.1 m";
            r.end_time_s = 3.5;
          } else if (robot == "solo8" && push_m_s == 1.0 && repeat == 1 && episode == 2) {
            r.status = core::EpisodeStatus::kDiverged;
            r.reason = "joint velocity not finite";
            r.end_time_s = 7.25;
          } else if (robot == "solo9" && push_m_s == 1.0 && repeat == 0 && episode == 2) {
            r.status = core::EpisodeStatus::kError;
            r.reason = "policy: cannot read \"solo9_trot.pt\"";
            r.end_time_s = 0;
          }
          const bool survived = r.status == core::EpisodeStatus::kSurvived;
          r.metrics["yaw_rate_mae_rad_s"] =
              0.1 + 0.01 * episode + 0.02 * repeat + (robot == "solo8" ? 0.05 : 0.0);
          r.metrics["distance_m"] = 10 - 2 * push_m_s + 0.5 * episode;
          r.metrics["slip_pct"] =
              survived ? 4.0 + episode : std::numeric_limits<double>::quiet_NaN();
          records.push_back(r);
        }
      }
    }
  }
  return records;
}

inline std::vector<AggregateRow> ByRobotAndPush() {
  AggregateOptions options;
  options.group_by = {"robot", "condition_label"};
  options.metrics = Metrics();
  return GroupBy(Records(), options);
}

// Real provenance, so the goldens also check what CollectProvenance fills; the scenarios and
// seeds are the caller's part and fixed here.
inline RunContext Context() {
  RunContext context = CollectProvenance(SOLOBENCH_SOURCE_DIR,
                                         {"solobench", "run", "--scenario", "push sweep.json"});
  context.scenarios.emplace_back();
  context.scenarios.back().name = "push_sweep";
  context.scenarios.back().hash = "3f2a9c0d";
  context.seeds = {1000, 2000};
  return context;
}

}  // namespace solobench::reports::fixtures

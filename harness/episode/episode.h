// One episode: the control loop observe → command → act → step → record, ending in a
// Trajectory, its metrics and a status. Errors inside the episode (a policy that throws, a bad
// spec) are the caller's to catch at the episode boundary; divergence and falls are statuses.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "harness/episode/commands.h"
#include "harness/episode/policy.h"
#include "harness/sim/simulation.h"
#include "metrics/metric.h"
#include "metrics/trajectory.h"

namespace solobench::episode {

// Everything that decides an episode besides the robot model and the seed.
struct EpisodeSpec {
  sim::SimulationSpec sim;
  CommandSpec commands;
  PolicySpec policy;
  double duration_s = 15.0;  // time limit; surviving it is "survived"
  metrics::MetricOptions metrics;
};

struct EpisodeOutcome {
  sim::EpisodeStatus status = sim::EpisodeStatus::kRunning;
  std::string reason;  // the rule that ended it (empty when survived)
  metrics::Trajectory trajectory;
  std::map<std::string, double> metrics;
  bool cancelled = false;  // stopped by `cancel`: the outcome is incomplete, do not store it
};

// Called after the reset and after every control step with the simulation as it stands
// (rendering and training look at the world; they must not change it).
using StepObserver = std::function<void(const sim::Simulation&)>;

// Runs one episode to its time limit or termination. `cancel` (may be null) is polled once per
// control step so that Ctrl-C stops promptly.
EpisodeOutcome RunEpisode(const sim::RobotModel& model, const Policy& policy,
                          const EpisodeSpec& spec, uint64_t seed,
                          const std::atomic<bool>* cancel = nullptr,
                          const StepObserver& observer = {});

}  // namespace solobench::episode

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
  core::EpisodeStatus status = core::EpisodeStatus::kRunning;
  std::string reason;  // the rule that ended it (empty when survived)
  metrics::Trajectory trajectory;
  std::map<std::string, double> metrics;
  bool cancelled = false;  // stopped by `cancel`: the outcome is incomplete, do not store it
};

// One control step as an observer sees it, after the physics ran it.
struct StepView {
  const sim::Simulation& sim;                    // the simulation after the step
  const PolicyState& policy_state;               // the policy's state after it acted
  const std::vector<sim::JointCommand>& action;  // what the policy commanded for the step
  const CommandSample& command;                  // the command it acted on
  const sim::Termination& termination;           // what the step's checks found
};

// Looks at an episode as it runs (rendering keeps frames, training sums its reward); it must not
// change the simulation. OnStep follows every control step the physics ran, the last one (that
// ended the episode) included; a step refused for a non-finite action is not run nor observed.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void OnReset(const sim::Simulation& sim, const PolicyState& policy_state) {
    (void)sim;
    (void)policy_state;
  }
  virtual void OnStep(const StepView& step) { (void)step; }
};

// An observer of the simulation alone, called after the reset and after every control step.
class SimulationObserver final : public EpisodeObserver {
 public:
  explicit SimulationObserver(std::function<void(const sim::Simulation&)> f) : f_(std::move(f)) {}
  void OnReset(const sim::Simulation& sim, const PolicyState&) override { f_(sim); }
  void OnStep(const StepView& step) override { f_(step.sim); }

 private:
  std::function<void(const sim::Simulation&)> f_;
};

struct EpisodeOptions {
  const std::atomic<bool>* cancel = nullptr;  // polled once per control step (Ctrl-C)
  EpisodeObserver* observer = nullptr;
  // Keep the trajectory and compute the metrics; training rollouts, which only need their
  // observer, skip both (the outcome then holds the status, the reason and end_time_s).
  bool record = true;
};

// Runs one episode to its time limit or termination: the one control loop of solobench
// (runs, renders and training rollouts alike).
EpisodeOutcome RunEpisode(const sim::RobotModel& model, const Policy& policy,
                          const EpisodeSpec& spec, uint64_t seed,
                          const EpisodeOptions& options = {});

}  // namespace solobench::episode

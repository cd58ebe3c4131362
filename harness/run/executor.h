// Executor: runs episode jobs on a thread pool and streams their records into the store.
//
// Workers take jobs in index order from a shared counter; the calling thread is the only one
// that touches the store (SQLite connections are not shared across threads) and prints
// progress. Results do not depend on the thread count: each job carries its own seed.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <vector>

#include "harness/episode/policy.h"
#include "harness/run/job.h"
#include "harness/run/progress.h"
#include "harness/run/result_store.h"

namespace solobench::run {

// Models and policies shared (const) by all workers.
struct RunResources {
  std::map<std::string, std::shared_ptr<const sim::RobotModel>> models;  // by robot name
  std::map<std::string, std::string> model_hashes;  // by robot name: ModelHash of its model
  // by (robot, policy_json): a Policy is const and keeps per-episode state elsewhere
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const episode::Policy>> policies;

  // The model of `robot`, loaded from `robots_dir` (and hashed) on first use; throws what
  // sim::LoadRobotModel throws.
  const sim::RobotModel& Model(const std::filesystem::path& robots_dir, const std::string& robot);
  // Loads the job's model and policy unless they are loaded; throws on a bad model or policy.
  void Load(const EpisodeJob& job, const std::filesystem::path& robots_dir);
};

// The model and policy of one job; throws std::out_of_range naming the robot and job when
// `resources` lacks them.
struct JobResources {
  std::shared_ptr<const sim::RobotModel> model;
  std::shared_ptr<const episode::Policy> policy;
};
JobResources ResourcesFor(const EpisodeJob& job, const RunResources& resources);

// Loads every model and policy the jobs name. Throws on a bad model or policy, before any
// episode runs (a bad file should fail in the first second, not at episode 1000). Commands
// that start from scenario files get these from their Plan (plan.h).
RunResources LoadResources(const std::vector<EpisodeJob>& jobs,
                           const std::filesystem::path& robots_dir);

struct RunOptions {
  int threads = 1;
  const std::atomic<bool>* cancel = nullptr;  // Ctrl-C: stop taking jobs, drop in-flight ones
  std::ostream* progress = nullptr;           // null: silent
  bool interactive = false;
  // Jobs whose trajectory is written to trajectory_dir/<hash>.csv (for plots and renders).
  std::set<std::string> keep_trajectories;
  std::filesystem::path trajectory_dir;
};

struct RunSummary {
  size_t jobs = 0;      // in the list given
  size_t skipped = 0;   // already in the store (resume)
  size_t finished = 0;  // stored by this run
  size_t not_survived = 0;
  bool interrupted = false;
  double wall_s = 0;
};

// Runs every job whose hash is not yet in `store`; returns what happened. An episode that
// throws becomes an `error` row with the message; the run goes on.
RunSummary RunJobs(const std::vector<EpisodeJob>& jobs, const RunResources& resources,
                   ResultStore& store, int64_t run_id, const RunOptions& options);

// The record of a finished episode (no store involved), for tests and single runs.
// `trajectory` (may be null) receives the recorded series.
metrics::EpisodeRecord RunJob(const EpisodeJob& job, const RunResources& resources,
                              const std::atomic<bool>* cancel, bool* cancelled,
                              metrics::Trajectory* trajectory = nullptr);

// The first `per_group` jobs (in list order) of each scenario, robot, variant, gait and
// condition: the episodes whose trajectories a run keeps.
std::set<std::string> FirstJobsPerGroup(const std::vector<EpisodeJob>& jobs, int per_group);

}  // namespace solobench::run

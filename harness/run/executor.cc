#include "harness/run/executor.h"

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "harness/core/output_file.h"
#include "harness/policy/backends.h"
#include "reports/trajectory_csv.h"

namespace solobench::run {

namespace {

// Written beside and renamed into place, so a killed run never leaves half a file; throws
// core::WriteError.
void WriteTrajectory(const metrics::Trajectory& traj, const std::filesystem::path& dir,
                     const std::string& hash) {
  core::CreateDirectories(dir);
  core::OutputFile file(dir / (hash + ".csv"));
  reports::WriteTrajectoryCsv(traj, file.stream());
  file.Commit();
}

// Finished records on their way from the workers to the one thread that stores them.
class FinishedQueue {
 public:
  explicit FinishedQueue(int workers) : running_(workers) {}

  void Push(metrics::EpisodeRecord record, size_t job_index) {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_.emplace_back(std::move(record), job_index);
    ready_.notify_one();
  }

  // The first failure of a worker (a write); RunJobs rethrows it once every worker stopped.
  void Fail(std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(error);
  }
  std::exception_ptr error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

  void WorkerDone() {
    std::lock_guard<std::mutex> lock(mutex_);
    --running_;
    ready_.notify_one();
  }

  // Waits up to 250 ms for a record, then moves every finished one into the batch; true when
  // every worker had stopped by then (so nothing more will come).
  bool Take(std::vector<metrics::EpisodeRecord>* batch, std::vector<size_t>* indices) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, std::chrono::milliseconds(250),
                    [&] { return !finished_.empty() || running_ == 0; });
    for (; !finished_.empty(); finished_.pop_front()) {
      batch->push_back(std::move(finished_.front().first));
      indices->push_back(finished_.front().second);
    }
    return running_ == 0;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<metrics::EpisodeRecord, size_t>> finished_;
  int running_;
  std::exception_ptr error_;
};

}  // namespace

std::set<std::string> FirstJobsPerGroup(const std::vector<EpisodeJob>& jobs, int per_group) {
  std::map<std::string, int> seen;
  std::set<std::string> keep;
  for (const auto& j : jobs) {
    const std::string group =
        j.scenario + '\x1f' + j.robot + '\x1f' + j.variant + '\x1f' + j.gait + '\x1f' + j.condition;
    if (seen[group]++ < per_group) keep.insert(j.job_hash);
  }
  return keep;
}

const sim::RobotModel& RunResources::Model(const std::filesystem::path& robots_dir,
                                           const std::string& robot) {
  auto& model = models[robot];
  if (!model) {
    model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(robots_dir, robot));
    model_hashes[robot] = ModelHash(*model);
  }
  return *model;
}

void RunResources::Load(const EpisodeJob& job, const std::filesystem::path& robots_dir) {
  const sim::RobotModel& model = Model(robots_dir, job.robot);
  auto& policy = policies[{job.robot, job.policy_json}];
  if (!policy) policy = episode::MakePolicy(job.spec.policy, model);
}

RunResources LoadResources(const std::vector<EpisodeJob>& jobs,
                           const std::filesystem::path& robots_dir) {
  policy::RegisterBackends();
  RunResources r;
  for (const auto& job : jobs) r.Load(job, robots_dir);
  return r;
}

JobResources ResourcesFor(const EpisodeJob& job, const RunResources& resources) {
  const auto m = resources.models.find(job.robot);
  const auto p = resources.policies.find({job.robot, job.policy_json});
  if (m == resources.models.end() || p == resources.policies.end())
    throw std::out_of_range("no loaded model or policy for robot " + job.robot + " (job " +
                            job.job_hash + ")");
  return {m->second, p->second};
}

namespace {

// SOLOBENCH_FAULT_EPISODE=N makes the job with index N throw at its episode boundary: a fault
// injected so that tests can check how a run with a broken episode ends (docs/testing.md).
std::optional<size_t> InjectedFaultJob() {
  const char* v = std::getenv("SOLOBENCH_FAULT_EPISODE");
  if (v == nullptr || *v == '\0') return std::nullopt;
  char* end = nullptr;
  const unsigned long long index = std::strtoull(v, &end, 10);
  if (*end != '\0') return std::nullopt;
  return static_cast<size_t>(index);
}

}  // namespace

metrics::EpisodeRecord RunJob(const EpisodeJob& job, const RunResources& resources,
                              const std::atomic<bool>* cancel, bool* cancelled,
                              metrics::Trajectory* trajectory) {
  static const std::optional<size_t> fault = InjectedFaultJob();
  metrics::EpisodeRecord rec;
  static_cast<metrics::EpisodeKey&>(rec) = job;
  *cancelled = false;
  const auto t0 = std::chrono::steady_clock::now();
  // the episode boundary: anything thrown inside becomes an `error` row, never a dead run
  try {
    if (fault && *fault == job.index) throw std::runtime_error("injected fault");
    const JobResources r = ResourcesFor(job, resources);
    const episode::EpisodeOutcome out =
        episode::RunEpisode(*r.model, *r.policy, job.spec, job.seed, {.cancel = cancel});
    *cancelled = out.cancelled;
    rec.status = out.status;
    rec.reason = out.reason;
    rec.end_time_s = out.trajectory.end_time_s;
    rec.metrics = out.metrics;
    if (trajectory) *trajectory = out.trajectory;
  } catch (const std::exception& e) {
    rec.status = core::EpisodeStatus::kError;
    rec.reason = e.what();
  }
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rec;
}

RunSummary RunJobs(const std::vector<EpisodeJob>& jobs, const RunResources& resources,
                   ResultStore& store, int64_t run_id, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunSummary summary;
  summary.jobs = jobs.size();
  const std::set<std::string> done = store.FinishedHashes();
  std::vector<const EpisodeJob*> todo;
  for (const auto& j : jobs) {
    if (done.count(j.job_hash))
      ++summary.skipped;
    else
      todo.push_back(&j);
  }

  FinishedQueue queue(std::max(1, options.threads));
  std::atomic<size_t> next{0};
  // workers and episodes poll `stop`; the loop below raises it on Ctrl-C or a store failure
  auto cancelled = [&] { return options.cancel && options.cancel->load(); };
  std::atomic<bool> stop{cancelled()};

  std::vector<std::thread> workers;
  for (int w = 0; w < std::max(1, options.threads); ++w) {
    workers.emplace_back([&] {
      for (size_t i; !stop.load() && !cancelled() && (i = next.fetch_add(1)) < todo.size();) {
        bool dropped = false;
        const bool keep = options.keep_trajectories.count(todo[i]->job_hash) > 0;
        metrics::Trajectory traj;
        metrics::EpisodeRecord rec =
            RunJob(*todo[i], resources, &stop, &dropped, keep ? &traj : nullptr);
        if (dropped) break;  // cut short by Ctrl-C: incomplete, not stored
        if (keep && !traj.samples.empty()) {
          // a worker never throws: a failed write stops the run, and RunJobs reports it
          try {
            WriteTrajectory(traj, options.trajectory_dir, rec.job_hash);
          } catch (const std::exception&) {
            queue.Fail(std::current_exception());
            stop = true;
          }
        }
        queue.Push(std::move(rec), todo[i]->index);
      }
      queue.WorkerDone();
    });
  }

  std::unique_ptr<Progress> progress;
  if (options.progress)
    progress = std::make_unique<Progress>(todo.size(), *options.progress, options.interactive);
  std::exception_ptr store_error;
  for (;;) {
    std::vector<metrics::EpisodeRecord> batch;
    std::vector<size_t> indices;
    const bool all_stopped = queue.Take(&batch, &indices);
    if (!batch.empty() && !store_error) {
      try {
        store.Insert(run_id, batch, indices);
      } catch (...) {
        store_error = std::current_exception();  // stop the workers, then report it
        stop = true;
      }
      summary.finished += batch.size();
      for (const auto& r : batch)
        summary.not_survived += r.status != core::EpisodeStatus::kSurvived;
    }
    if (cancelled()) stop = true;
    if (progress) progress->Update(summary.finished, summary.not_survived);
    if (all_stopped && batch.empty()) break;
  }
  for (auto& t : workers) t.join();
  summary.interrupted = cancelled() && summary.finished + summary.skipped < jobs.size();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (progress) progress->Finish(summary.finished, summary.not_survived, summary.interrupted);
  if (store_error) std::rethrow_exception(store_error);
  if (const std::exception_ptr worker_error = queue.error()) std::rethrow_exception(worker_error);
  return summary;
}

}  // namespace solobench::run

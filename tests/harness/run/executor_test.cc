#include "harness/run/executor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>

#include "test_jobs.h"
#include "tests/temp_dir.h"

namespace solobench::run {
namespace {

std::filesystem::path ExecutorDb(const std::string& name) {
  const auto dir = solobench::testing::ProcessTempDir("solobench_exec_");
  std::filesystem::remove(dir / name);
  return dir / name;
}

// Rows without wall time (the only field that may differ between identical runs).
std::string Canonical(const std::vector<metrics::EpisodeRecord>& rows) {
  std::string s;
  for (const auto& r : rows) {
    s += r.job_hash + core::ToString(r.status) + r.reason + std::to_string(r.seed);
    s.append(reinterpret_cast<const char*>(&r.end_time_s), sizeof(double));
    for (const auto& [k, v] : r.metrics) {
      s += k;
      s.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  return s;
}

std::vector<metrics::EpisodeRecord> RunAll(const std::vector<EpisodeJob>& jobs, int threads,
                                           const std::string& db) {
  ResultStore store(ExecutorDb(db));
  const RunResources res = LoadResources(jobs, testing::RobotsDir());
  RunOptions opt;
  opt.threads = threads;
  const RunSummary s = RunJobs(jobs, res, store, store.BeginRun("", "{}", jobs.size()), opt);
  EXPECT_EQ(s.finished, jobs.size());
  return store.Records();
}

TEST(Executor, SameRowsWithOneAndTwoThreads) {
  const auto jobs = testing::ShortJobs(8);
  const auto a = RunAll(jobs, 1, "j1.sqlite");
  const auto b = RunAll(jobs, 2, "j2.sqlite");
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(Canonical(a), Canonical(b));
  EXPECT_FALSE(a[0].metrics.empty());
}

TEST(Executor, ResumeRunsOnlyWhatIsMissing) {
  const auto jobs = testing::ShortJobs(6);
  const auto path = ExecutorDb("resume.sqlite");
  const RunResources res = LoadResources(jobs, testing::RobotsDir());
  {
    ResultStore store(path);
    const std::vector<EpisodeJob> first(jobs.begin(), jobs.begin() + 4);
    RunJobs(first, res, store, store.BeginRun("", "{}", 4), RunOptions{});
  }
  ResultStore store(path);
  const RunSummary s = RunJobs(jobs, res, store, store.BeginRun("", "{}", 6), RunOptions{});
  EXPECT_EQ(s.skipped, 4u);
  EXPECT_EQ(s.finished, 2u);
  EXPECT_EQ(Canonical(store.Records()), Canonical(RunAll(jobs, 1, "whole.sqlite")));
}

TEST(Executor, AThrowingEpisodeIsAnErrorRowAndTheRunGoesOn) {
  auto jobs = testing::ShortJobs(3);
  jobs[1].spec.duration_s = -1;  // RunEpisode throws
  FinalizeJob(jobs[1]);
  const auto rows = RunAll(jobs, 2, "error.sqlite");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].status, core::EpisodeStatus::kError);
  EXPECT_EQ(rows[1].reason, "duration_s must be > 0, got -1.000000");
  EXPECT_EQ(rows[0].status, core::EpisodeStatus::kSurvived);
  EXPECT_EQ(rows[2].status, core::EpisodeStatus::kSurvived);
}

TEST(Executor, CancelKeepsFinishedEpisodesOnly) {
  const auto jobs = testing::ShortJobs(4);
  ResultStore store(ExecutorDb("cancel.sqlite"));
  const RunResources res = LoadResources(jobs, testing::RobotsDir());
  std::atomic<bool> cancel{true};  // already interrupted: nothing may start
  RunOptions opt;
  opt.cancel = &cancel;
  const RunSummary s = RunJobs(jobs, res, store, store.BeginRun("", "{}", 4), opt);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.finished, 0u);
  EXPECT_TRUE(store.Records().empty());
}

TEST(Executor, BadPolicyFailsBeforeAnyEpisode) {
  auto jobs = testing::ShortJobs(2);
  jobs[0].spec.policy.backend = "nonexistent";
  EXPECT_THROW(LoadResources(jobs, testing::RobotsDir()), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::run

// ResultStore: the run's SQLite file (results.sqlite), one row per episode keyed by job hash.
//
// Rows are written in transactions as episodes finish, in WAL mode, so a killed run loses at
// most the episodes in flight and a resumed run (FinishedHashes) redoes none twice: the primary
// key refuses a second row for a hash. Metrics are real columns, one per catalogue metric (NaN is
// stored as NULL, SQLite's "no value"); doubles round-trip bit for bit.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "metrics/record.h"

struct sqlite3;

namespace solobench::run {

class ResultStore {
 public:
  enum class Mode { kReadWrite, kReadOnly };
  // Opens or creates the file and its tables (read-only: opens an existing file and changes
  // nothing, for reports and for watching a run in progress); throws naming the file.
  explicit ResultStore(const std::filesystem::path& path, Mode mode = Mode::kReadWrite);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  // Starts a run row with its provenance (JSON text) and command line; returns its id.
  int64_t BeginRun(const std::string& command_line, const std::string& provenance_json,
                   size_t jobs);
  void EndRun(int64_t run_id, const std::string& status);

  // Writes the records in one transaction. A hash already stored is an error (no doubles).
  void Insert(int64_t run_id, const std::vector<metrics::EpisodeRecord>& records,
              const std::vector<size_t>& job_indices);

  std::set<std::string> FinishedHashes() const;
  // Every episode row, ordered by job index then hash.
  std::vector<metrics::EpisodeRecord> Records() const;
  // The episodes the latest run planned (its `jobs`); 0 when no run is stored.
  size_t PlannedJobs() const;
  // Provenance JSON of every run, oldest first.
  std::vector<std::string> RunProvenance() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  // What the constructor does once the file is open; it closes the file when this throws.
  void SetUp(Mode mode, bool existed);
  void Exec(const std::string& sql) const;
  // Throws unless the open file is one this class made: an empty, foreign or corrupt file given
  // to --resume or report is refused, never written into or started over.
  void CheckIsStore() const;
  // Records this build's metrics::kMetricDefinitionsVersion in a new store; throws for a store
  // whose rows were computed with another.
  void CheckMetricsVersion();
  // False when SQLite cannot read the open file for want of a file beside it (WAL's -shm).
  bool CanRead() const;
  std::set<std::string> Columns() const;  // of the episodes table
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  std::vector<std::string> metric_columns_;
};

}  // namespace solobench::run

#include "harness/run/result_store.h"

#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "metrics/metric.h"

namespace solobench::run {

namespace {

constexpr const char* kEpisodeColumns =
    "job_hash, run_id, job_index, scenario, robot, variant, gait, policy, condition, "
    "condition_label, repeat, episode, seed, status, reason, end_time_s, wall_s";

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::filesystem::path& path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(path.string() + ": " + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  sqlite3_stmt* get() { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

std::string Text(sqlite3_stmt* s, int col) {
  const auto* t = sqlite3_column_text(s, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace

ResultStore::ResultStore(const std::filesystem::path& path, Mode mode) : path_(path) {
  const int flags =
      mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path.string() + ": cannot open result store: " + msg);
  }
  sqlite3_busy_timeout(db_, 10000);
  if (mode == Mode::kReadWrite) {
    Exec("PRAGMA journal_mode=WAL");
    Exec("PRAGMA synchronous=NORMAL");
    // one writer at a time sets the schema up, so two processes opening one file agree
    Exec("BEGIN IMMEDIATE");
    try {
      Exec("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT)");
      Exec("INSERT OR IGNORE INTO meta VALUES ('schema_version', '1')");
      Exec(
          "CREATE TABLE IF NOT EXISTS runs (run_id INTEGER PRIMARY KEY, started_utc TEXT, "
          "finished_utc TEXT, command TEXT, provenance TEXT, jobs INTEGER, status TEXT)");
      Exec(
          "CREATE TABLE IF NOT EXISTS episodes (job_hash TEXT PRIMARY KEY, run_id INTEGER, "
          "job_index INTEGER, scenario TEXT, robot TEXT, variant TEXT, gait TEXT, policy TEXT, "
          "condition TEXT, condition_label TEXT, repeat INTEGER, episode INTEGER, "
          "seed INTEGER, status TEXT, reason TEXT, end_time_s REAL, wall_s REAL)");
      // one column per metric; a newer catalogue adds its columns to an older file
      const std::set<std::string> have = Columns();
      for (const auto& m : metrics::MetricCatalog())
        if (!have.count(m.name)) Exec("ALTER TABLE episodes ADD COLUMN \"" + m.name + "\" REAL");
      Exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      sqlite3_close(db_);
      throw;
    }
  }
  // the metrics this file holds, in catalogue order (a read-only older file may lack some)
  const std::set<std::string> have = Columns();
  for (const auto& m : metrics::MetricCatalog())
    if (have.count(m.name)) metric_columns_.push_back(m.name);
}

std::set<std::string> ResultStore::Columns() const {
  std::set<std::string> have;
  Statement s(db_, "PRAGMA table_info(episodes)", path_);
  while (sqlite3_step(s.get()) == SQLITE_ROW) have.insert(Text(s.get(), 1));
  if (have.empty()) throw std::runtime_error(path_.string() + ": not a solobench result store");
  return have;
}

ResultStore::~ResultStore() { sqlite3_close(db_); }

void ResultStore::Exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error(path_.string() + ": " + msg + " in: " + sql);
  }
}

int64_t ResultStore::BeginRun(const std::string& command_line, const std::string& provenance_json,
                              size_t jobs) {
  Statement s(db_,
              "INSERT INTO runs (started_utc, command, provenance, jobs, status) VALUES "
              "(strftime('%Y-%m-%dT%H:%M:%SZ','now'), ?, ?, ?, 'running')",
              path_);
  sqlite3_bind_text(s.get(), 1, command_line.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 2, provenance_json.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.get(), 3, static_cast<int64_t>(jobs));
  if (sqlite3_step(s.get()) != SQLITE_DONE)
    throw std::runtime_error(path_.string() + ": " + sqlite3_errmsg(db_));
  return sqlite3_last_insert_rowid(db_);
}

void ResultStore::EndRun(int64_t run_id, const std::string& status) {
  Statement s(db_,
              "UPDATE runs SET finished_utc = strftime('%Y-%m-%dT%H:%M:%SZ','now'), status = ? "
              "WHERE run_id = ?",
              path_);
  sqlite3_bind_text(s.get(), 1, status.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.get(), 2, run_id);
  sqlite3_step(s.get());
}

void ResultStore::Insert(int64_t run_id, const std::vector<metrics::EpisodeRecord>& records,
                         const std::vector<size_t>& job_indices) {
  std::string sql = std::string("INSERT INTO episodes (") + kEpisodeColumns;
  for (const auto& m : metric_columns_) sql += ", \"" + m + "\"";
  sql += ") VALUES (?";
  for (size_t i = 1; i < 17 + metric_columns_.size(); ++i) sql += ", ?";
  sql += ")";
  Exec("BEGIN");
  try {
    Statement s(db_, sql, path_);
    for (size_t r = 0; r < records.size(); ++r) {
      const metrics::EpisodeRecord& e = records[r];
      sqlite3_stmt* st = s.get();
      sqlite3_reset(st);
      int c = 1;
      auto text = [&](const std::string& v) {
        sqlite3_bind_text(st, c++, v.c_str(), -1, SQLITE_TRANSIENT);
      };
      auto real = [&](double v) {
        if (std::isnan(v))
          sqlite3_bind_null(st, c++);
        else
          sqlite3_bind_double(st, c++, v);
      };
      text(e.job_hash);
      sqlite3_bind_int64(st, c++, run_id);
      sqlite3_bind_int64(st, c++, static_cast<int64_t>(job_indices.at(r)));
      for (const std::string* v : {&e.scenario, &e.robot, &e.variant, &e.gait, &e.policy,
                                   &e.condition, &e.condition_label})
        text(*v);
      sqlite3_bind_int(st, c++, e.repeat);
      sqlite3_bind_int(st, c++, e.episode);
      sqlite3_bind_int64(st, c++, static_cast<int64_t>(e.seed));
      text(e.status);
      text(e.reason);
      real(e.end_time_s);
      real(e.wall_s);
      for (const auto& m : metric_columns_) {
        const auto it = e.metrics.find(m);
        real(it == e.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
      }
      if (sqlite3_step(st) != SQLITE_DONE)
        throw std::runtime_error(path_.string() + ": cannot store episode " + e.job_hash + ": " +
                                 sqlite3_errmsg(db_));
    }
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
  Exec("COMMIT");
}

std::set<std::string> ResultStore::FinishedHashes() const {
  std::set<std::string> out;
  Statement s(db_, "SELECT job_hash FROM episodes", path_);
  while (sqlite3_step(s.get()) == SQLITE_ROW) out.insert(Text(s.get(), 0));
  return out;
}

std::vector<metrics::EpisodeRecord> ResultStore::Records() const {
  std::string sql = std::string("SELECT ") + kEpisodeColumns;
  for (const auto& m : metric_columns_) sql += ", \"" + m + "\"";
  sql += " FROM episodes ORDER BY job_index, job_hash";
  Statement s(db_, sql, path_);
  std::vector<metrics::EpisodeRecord> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    sqlite3_stmt* st = s.get();
    metrics::EpisodeRecord e;
    auto real = [&](int col) {
      return sqlite3_column_type(st, col) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                         : sqlite3_column_double(st, col);
    };
    e.job_hash = Text(st, 0);
    e.scenario = Text(st, 3);
    e.robot = Text(st, 4);
    e.variant = Text(st, 5);
    e.gait = Text(st, 6);
    e.policy = Text(st, 7);
    e.condition = Text(st, 8);
    e.condition_label = Text(st, 9);
    e.repeat = sqlite3_column_int(st, 10);
    e.episode = sqlite3_column_int(st, 11);
    e.seed = static_cast<uint64_t>(sqlite3_column_int64(st, 12));
    e.status = Text(st, 13);
    e.reason = Text(st, 14);
    e.end_time_s = real(15);
    e.wall_s = real(16);
    for (size_t m = 0; m < metric_columns_.size(); ++m)
      e.metrics[metric_columns_[m]] = real(17 + static_cast<int>(m));
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<std::string> ResultStore::RunProvenance() const {
  std::vector<std::string> out;
  Statement s(db_, "SELECT provenance FROM runs ORDER BY run_id", path_);
  while (sqlite3_step(s.get()) == SQLITE_ROW) out.push_back(Text(s.get(), 0));
  return out;
}

}  // namespace solobench::run

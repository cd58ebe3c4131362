#include "harness/run/result_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "harness/core/output_file.h"
#include "metrics/metric.h"
#include "metrics/row_schema.h"

namespace solobench::run {

namespace {

// The store's own columns, after the primary key: which run wrote the row, and the job's position
// in its list (the order reports list rows in).
constexpr const char* kStoreColumns[] = {"run_id", "job_index"};

const char* SqlType(const std::string&) { return "TEXT"; }
const char* SqlType(core::EpisodeStatus) { return "TEXT"; }
const char* SqlType(int) { return "INTEGER"; }
const char* SqlType(uint64_t) { return "INTEGER"; }
const char* SqlType(double) { return "REAL"; }

// "job_hash TEXT PRIMARY KEY, run_id INTEGER, job_index INTEGER, scenario TEXT, ...": the key
// fields of metrics/row_schema.h in order, the store's columns after the primary key.
std::string EpisodeTableColumns() {
  std::string sql;
  metrics::EpisodeRecord none;
  metrics::VisitRowFields(none, [&](const char* name, const auto& field) {
    const bool key = sql.empty();
    sql += std::string(key ? "" : ", ") + name + " " + SqlType(field);
    if (!key) return;
    sql += " PRIMARY KEY";
    for (const char* c : kStoreColumns) sql += std::string(", ") + c + " INTEGER";
  });
  return sql;
}

// The key field names in table order, each quoted, comma-separated.
std::string KeyColumnList() {
  std::string list;
  metrics::EpisodeRecord none;
  metrics::VisitRowFields(none, [&](const char* name, const auto&) {
    list += std::string(list.empty() ? "\"" : ", \"") + name + "\"";
  });
  return list;
}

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

// `path` for an SQLite URI: every byte but unreserved ones and '/' percent-encoded.
std::string UriPath(const std::filesystem::path& path) {
  std::string out;
  for (unsigned char c : std::filesystem::absolute(path).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string Text(sqlite3_stmt* s, int col) {
  const auto* t = sqlite3_column_text(s, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// Binds a row's fields to consecutive parameters from `next` (a row_schema.h visitor).
struct Binder {
  sqlite3_stmt* st;
  int& next;
  void operator()(const char*, const std::string& v) {
    sqlite3_bind_text(st, next++, v.c_str(), -1, SQLITE_TRANSIENT);
  }
  void operator()(const char*, core::EpisodeStatus v) {
    sqlite3_bind_text(st, next++, core::ToString(v), -1, SQLITE_STATIC);
  }
  void operator()(const char*, int v) { sqlite3_bind_int(st, next++, v); }
  void operator()(const char*, uint64_t v) {
    sqlite3_bind_int64(st, next++, static_cast<int64_t>(v));
  }
  void operator()(const char*, double v) {  // NaN is stored as NULL, SQLite's "no value"
    if (std::isnan(v))
      sqlite3_bind_null(st, next++);
    else
      sqlite3_bind_double(st, next++, v);
  }
};

// Reads a row's fields from consecutive result columns (a row_schema.h visitor).
struct Reader {
  sqlite3_stmt* st;
  int col;
  const std::filesystem::path& path;
  void operator()(const char*, std::string& v) { v = Text(st, col++); }
  void operator()(const char*, core::EpisodeStatus& v) {
    const std::string name = Text(st, col++);
    const auto status = core::ParseStatus(name);
    if (!status || *status == core::EpisodeStatus::kRunning)
      throw std::runtime_error(path.string() + ": an episode row has status \"" + name +
                               "\", expected survived, fell, diverged or error");
    v = *status;
  }
  void operator()(const char*, int& v) { v = sqlite3_column_int(st, col++); }
  void operator()(const char*, uint64_t& v) {
    v = static_cast<uint64_t>(sqlite3_column_int64(st, col++));
  }
  void operator()(const char*, double& v) {
    v = sqlite3_column_type(st, col) == SQLITE_NULL ? kNoValue : sqlite3_column_double(st, col);
    ++col;
  }
};

}  // namespace

ResultStore::ResultStore(const std::filesystem::path& path, Mode mode) : path_(path) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(path, ec);
  // SQLite would take an empty file as a new database and start over in it
  if (existed && std::filesystem::is_regular_file(path, ec) &&
      std::filesystem::file_size(path, ec) == 0)
    throw std::runtime_error(path.string() +
                             ": expected a solobench results store, got an empty file (remove "
                             "it to start a new run)");
  const int flags =
      mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    if (!existed && mode == Mode::kReadWrite)  // a folder that cannot take a new file
      throw core::WriteError(path.string() + ": cannot write (" + msg + ")");
    throw std::runtime_error(path.string() + ": cannot open result store: " + msg);
  }
  // A constructor that throws runs no destructor, so a failure from here on (a file that is not
  // a store, a reader early while a writer sets the schema up) closes the connection itself.
  try {
    SetUp(mode, existed);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void ResultStore::SetUp(Mode mode, bool existed) {
  sqlite3_busy_timeout(db_, 10000);
  if (mode == Mode::kReadOnly && !CanRead()) {
    // A reader of a WAL file makes its shared-memory file beside it, which a full disk or a
    // read-only folder refuses: read the file as it stands instead (no writer can be at work
    // where no file can be made).
    sqlite3_close(db_);
    db_ = nullptr;
    sqlite3_open_v2(("file:" + UriPath(path_) + "?immutable=1").c_str(), &db_,
                    SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  }
  if (existed) CheckIsStore();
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
      Exec("CREATE TABLE IF NOT EXISTS episodes (" + EpisodeTableColumns() + ")");
      CheckMetricsVersion();
      // one column per metric; a newer catalogue adds its columns to an older file
      const std::set<std::string> have = Columns();
      for (const auto& m : metrics::MetricCatalog())
        if (!have.count(m.name)) Exec("ALTER TABLE episodes ADD COLUMN \"" + m.name + "\" REAL");
      Exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
  // the metrics this file holds, in catalogue order (a read-only older file may lack some)
  const std::set<std::string> have = Columns();
  for (const auto& m : metrics::MetricCatalog())
    if (have.count(m.name)) metric_columns_.push_back(m.name);
}

bool ResultStore::CanRead() const {
  const int rc = sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr);
  const int primary = rc & 0xff;
  return !(primary == SQLITE_IOERR || primary == SQLITE_CANTOPEN || primary == SQLITE_READONLY);
}

void ResultStore::CheckIsStore() const {
  const std::string head = path_.string() + ": expected a solobench results store, got ";
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name",
                         -1, &raw, nullptr) != SQLITE_OK) {
    const std::string msg = sqlite3_errmsg(db_);  // "file is not a database"
    sqlite3_finalize(raw);
    throw std::runtime_error(head + "a file SQLite cannot read (" + msg + ")");
  }
  std::set<std::string> tables;
  int rc;
  while ((rc = sqlite3_step(raw)) == SQLITE_ROW) tables.insert(Text(raw, 0));
  const std::string msg = sqlite3_errmsg(db_);
  sqlite3_finalize(raw);
  if (rc != SQLITE_DONE) throw std::runtime_error(head + "a file SQLite cannot read (" + msg + ")");
  // no tables: a database another process of this run is creating (its schema is set up in one
  // transaction), or an empty one; either is safe to set up here
  if (tables.empty()) return;
  std::string listed;
  for (const auto& t : tables) listed += (listed.empty() ? "" : ", ") + t;
  for (const char* needed : {"meta", "runs", "episodes"}) {
    if (!tables.count(needed))
      throw std::runtime_error(head + "an SQLite file of another kind (tables: " + listed + ")");
  }
  Statement version(db_, "SELECT value FROM meta WHERE key = 'schema_version'", path_);
  if (sqlite3_step(version.get()) != SQLITE_ROW || Text(version.get(), 0) != "1")
    throw std::runtime_error(head + "a store of another version (meta.schema_version is not 1)");
}

void ResultStore::CheckMetricsVersion() {
  const std::string current = std::to_string(metrics::kMetricDefinitionsVersion);
  Statement version(db_, "SELECT value FROM meta WHERE key = 'metrics_version'", path_);
  std::string stored;
  if (sqlite3_step(version.get()) == SQLITE_ROW) {
    stored = Text(version.get(), 0);
  } else {
    // a store written before the version was recorded holds version 1 rows, if any
    Statement rows(db_, "SELECT count(*) FROM episodes", path_);
    const bool has_rows =
        sqlite3_step(rows.get()) == SQLITE_ROW && sqlite3_column_int64(rows.get(), 0) > 0;
    if (!has_rows) {
      Exec("INSERT INTO meta VALUES ('metrics_version', '" + current + "')");
      return;
    }
    stored = "1";
  }
  if (stored != current)
    throw std::runtime_error(
        path_.string() + ": its episodes were computed with metric definitions version " + stored +
        ", this solobench computes version " + current +
        " (docs/metrics.md): adding rows would mix the two; run into a new folder");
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
  std::string columns = KeyColumnList(), values;
  for (const char* c : kStoreColumns) columns += std::string(", ") + c;
  for (const auto& m : metric_columns_) columns += ", \"" + m + "\"";
  for (size_t i = 0, n = std::count(columns.begin(), columns.end(), ',') + 1; i < n; ++i)
    values += i ? ", ?" : "?";
  const std::string sql = "INSERT INTO episodes (" + columns + ") VALUES (" + values + ")";
  Exec("BEGIN");
  try {
    Statement s(db_, sql, path_);
    for (size_t r = 0; r < records.size(); ++r) {
      const metrics::EpisodeRecord& e = records[r];
      sqlite3_stmt* st = s.get();
      sqlite3_reset(st);
      int c = 1;
      Binder bind{st, c};
      metrics::VisitRowFields(e, bind);
      sqlite3_bind_int64(st, c++, run_id);
      sqlite3_bind_int64(st, c++, static_cast<int64_t>(job_indices.at(r)));
      for (const auto& m : metric_columns_) {
        const auto it = e.metrics.find(m);
        bind(m.c_str(), it == e.metrics.end() ? kNoValue : it->second);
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
  std::string sql = "SELECT " + KeyColumnList();
  for (const auto& m : metric_columns_) sql += ", \"" + m + "\"";
  sql += " FROM episodes ORDER BY job_index, job_hash";
  Statement s(db_, sql, path_);
  std::vector<metrics::EpisodeRecord> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    metrics::EpisodeRecord e;
    Reader read{s.get(), 0, path_};
    metrics::VisitRowFields(e, read);
    for (const auto& m : metric_columns_) read(m.c_str(), e.metrics[m]);
    out.push_back(std::move(e));
  }
  return out;
}

size_t ResultStore::PlannedJobs() const {
  Statement s(db_, "SELECT jobs FROM runs ORDER BY run_id DESC LIMIT 1", path_);
  return sqlite3_step(s.get()) == SQLITE_ROW ? static_cast<size_t>(sqlite3_column_int64(s.get(), 0))
                                             : 0;
}

std::vector<std::string> ResultStore::RunProvenance() const {
  std::vector<std::string> out;
  Statement s(db_, "SELECT provenance FROM runs ORDER BY run_id", path_);
  while (sqlite3_step(s.get()) == SQLITE_ROW) out.push_back(Text(s.get(), 0));
  return out;
}

}  // namespace solobench::run

#include "harness/run/result_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <limits>
#include "tests/temp_dir.h"

namespace solobench::run {
namespace {

std::filesystem::path StoreDb(const std::string& name) {
  const auto dir = solobench::testing::ProcessTempDir("solobench_store_");
  const auto p = dir / name;
  std::filesystem::remove(p);
  return p;
}

metrics::EpisodeRecord Record(const std::string& hash, double value) {
  metrics::EpisodeRecord r;
  r.job_hash = hash;
  r.scenario = "s, with \"quotes\"";
  r.robot = "solo9";
  r.variant = "free";
  r.condition = "{\"/x\":0.5}";
  r.seed = (uint64_t{1} << 62) + 12345;
  r.status = core::EpisodeStatus::kFell;
  r.reason = "base_front ground contact 3.2 N";
  r.end_time_s = 7.26;
  r.metrics["survival"] = 0;
  r.metrics["yaw_rate_mae_rad_s"] = value;
  return r;
}

TEST(ResultStore, RowsRoundTripBitForBit) {
  const auto path = StoreDb("roundtrip.sqlite");
  const double awkward = 0.1 + 0.2;  // not exactly representable in decimal
  {
    ResultStore store(path);
    const int64_t run = store.BeginRun("solobench run x.json", "{\"commit\":\"abc\"}", 2);
    store.Insert(run, {Record("a", awkward), Record("b", std::nan(""))}, {1, 0});
    store.EndRun(run, "done");
  }
  ResultStore again(path);  // reopened: everything came from the file
  const auto rows = again.Records();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].job_hash, "b");  // ordered by job index
  const double got = rows[1].metrics.at("yaw_rate_mae_rad_s");
  EXPECT_EQ(std::memcmp(&got, &awkward, sizeof got), 0);
  EXPECT_TRUE(std::isnan(rows[0].metrics.at("yaw_rate_mae_rad_s")));
  EXPECT_EQ(rows[1].scenario, "s, with \"quotes\"");
  EXPECT_EQ(rows[1].seed, (uint64_t{1} << 62) + 12345);
  EXPECT_EQ(rows[1].reason, "base_front ground contact 3.2 N");
  EXPECT_EQ(again.FinishedHashes(), (std::set<std::string>{"a", "b"}));
  EXPECT_EQ(again.RunProvenance(), std::vector<std::string>{"{\"commit\":\"abc\"}"});
}

TEST(ResultStore, ASecondRowForAHashIsRefusedAndNothingOfItsBatchLands) {
  const auto path = StoreDb("doubles.sqlite");
  ResultStore store(path);
  const int64_t run = store.BeginRun("", "{}", 2);
  store.Insert(run, {Record("a", 1)}, {0});
  EXPECT_THROW(store.Insert(run, {Record("c", 1), Record("a", 2)}, {1, 0}), std::runtime_error);
  EXPECT_EQ(store.FinishedHashes(), std::set<std::string>{"a"});  // "c" rolled back
}

// Rows of one metric-definitions version only: a store written before the version was recorded
// (rows, no metrics_version) or by another version is read, never added to.
TEST(ResultStore, RowsOfOtherMetricDefinitionsAreNotMixedIn) {
  const auto path = StoreDb("versions.sqlite");
  {
    ResultStore store(path);
    store.Insert(store.BeginRun("", "{}", 1), {Record("a", 1)}, {0});
  }
  const auto set_version = [&](const char* sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  };
  EXPECT_NO_THROW(ResultStore{path});  // its own version: fine
  for (const char* sql : {"DELETE FROM meta WHERE key = 'metrics_version'",
                          "INSERT OR REPLACE INTO meta VALUES ('metrics_version', '7')"}) {
    set_version(sql);
    try {
      ResultStore store(path);
      FAIL() << sql;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("metric definitions version"), std::string::npos) << what;
      EXPECT_NE(what.find("run into a new folder"), std::string::npos) << what;
    }
    ResultStore reader(path, ResultStore::Mode::kReadOnly);  // reports still read it
    EXPECT_EQ(reader.Records().size(), 1u);
  }
}

TEST(ResultStore, UnopenableFileNamesThePath) {
  try {
    ResultStore store("/nonexistent/dir/results.sqlite");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/results.sqlite"), std::string::npos);
  }
}

// A reader that comes while a writer is still setting the file up sees a database without
// tables; it is refused, and (checked under scripts/sanitize) its connection closed.
TEST(ResultStore, AReaderOfAFileWithoutTablesIsRefusedAndLeaksNothing) {
  const auto path = StoreDb("no_tables.sqlite");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version = 1", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  ASSERT_GT(std::filesystem::file_size(path), 0u);
  EXPECT_THROW(ResultStore(path, ResultStore::Mode::kReadOnly), std::runtime_error);
}

}  // namespace
}  // namespace solobench::run

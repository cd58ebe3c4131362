// End-to-end faults: a full disk, a read-only or blocked output folder, a broken episode and
// an empty, foreign or corrupt results store. Each must end with its documented exit code and
// a line saying why, and must lose nothing that was already good.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/e2e/solobench_process.h"
#include "tests/temp_dir.h"

// A named namespace: the e2e files share one unity batch, and their helpers share names.
namespace solobench::fault_e2e {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(SOLOBENCH_SOURCE_DIR) + "/tests/e2e/data/small_run.json";

using Result = testing::CliResult;

Result Solobench(const std::string& args, const std::string& prefix = "") {
  return testing::RunSolobench(args, prefix);
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

fs::path Fresh(const std::string& name) {
  const auto dir = solobench::testing::ProcessTempDir("solobench_fault_") / name;
  fs::remove_all(dir);
  return dir;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Files under `dir` whose names hold ".tmp-": what a failed write must not leave behind.
int Temporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += Contains(e.path().filename().string(), ".tmp-");
  return n;
}

// One short run, shared by the tests that need a results folder.
const fs::path& SmallRun() {
  static const fs::path dir = [] {
    const fs::path d = Fresh("small");
    const Result r = Solobench("run " + kScenario + " --out " + d.string() +
                               " --episodes 1 --set repeats=1 -j 2 --format md,csv,json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

// The runs table's status column, oldest first.
std::string RunStatuses(const fs::path& db) {
  sqlite3* h = nullptr;
  std::string out;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(h, "SELECT status FROM runs ORDER BY run_id", -1, &s, nullptr);
    while (s && sqlite3_step(s) == SQLITE_ROW)
      out += std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))) + ";";
    sqlite3_finalize(s);
  }
  sqlite3_close(h);
  return out;
}

// A small tmpfs at `dir` where this process may mount one (root, outside most containers).
bool MountTmpfs(const fs::path& dir, const std::string& options) {
  fs::create_directories(dir);
  return ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
}

TEST(FaultE2E, AnEpisodeInErrorMakesTheRunExitOneSayingHowMany) {
  const fs::path out = Fresh("episode_error");
  const Result r = Solobench("run " + kScenario + " --out " + out.string() +
                                 " --episodes 1 --set repeats=1 -j 2 --format md",
                             "SOLOBENCH_FAULT_EPISODE=3");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(Contains(r.output, "1 of 6 episodes ended in error")) << r.output;
  EXPECT_TRUE(Contains(r.output, "injected fault")) << r.output;
  EXPECT_TRUE(fs::exists(out / "report.md")) << "the reports are still written";
  EXPECT_EQ(RunStatuses(out / "results.sqlite"), "complete;");
}

// A full disk while reports are rewritten: every good file stays as it was, exit 3.
void ExpectFullDiskKeepsReports(const fs::path& results, const std::string& prefix,
                                const std::string& reason) {
  const std::string md = Read(results / "report.md"), csv = Read(results / "episodes.csv");
  ASSERT_FALSE(md.empty());
  const Result r = Solobench("report " + results.string() + " --format md,csv,json", prefix);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(Contains(r.output, "cannot write (" + reason + ")")) << r.output;
  EXPECT_EQ(Read(results / "report.md"), md);
  EXPECT_EQ(Read(results / "episodes.csv"), csv);
  EXPECT_EQ(Temporaries(results), 0);
}

TEST(FaultE2E, AWriteLimitKeepsEveryGoodReportAndExitsThree) {
  const fs::path copy = Fresh("limited");
  fs::copy(SmallRun(), copy, fs::copy_options::recursive);
  // files may not grow past 4 KB: write() fails as on a full disk (SIGXFSZ ignored)
  ExpectFullDiskKeepsReports(copy, "ulimit -f 4; trap '' XFSZ;", "File too large");
}

TEST(FaultE2E, AFullTmpfsKeepsEveryGoodReportAndExitsThree) {
  const fs::path mnt = Fresh("tmpfs_full");
  if (!MountTmpfs(mnt, "size=2m"))
    GTEST_SKIP() << "no tmpfs here (needs root); the write-limit test covers it";
  const fs::path results = mnt / "results";
  fs::copy(SmallRun(), results, fs::copy_options::recursive);
  {  // fill what is left of the disk
    std::ofstream fill(mnt / "filler", std::ios::binary);
    const std::string block(4096, 'f');
    while (fill.write(block.data(), block.size())) {
    }
  }
  ExpectFullDiskKeepsReports(results, "", "No space left on device");
  EXPECT_EQ(::umount(mnt.c_str()), 0);
}

TEST(FaultE2E, AReadOnlyOutputFolderIsRefusedWithExitThree) {
  const fs::path ro = Fresh("read_only");
  const bool mounted = MountTmpfs(ro, "size=64k,mode=0555");
  if (mounted) {
    ASSERT_EQ(::mount("tmpfs", ro.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr), 0);
  } else {
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    if (::access(ro.c_str(), W_OK) == 0) GTEST_SKIP() << "root without mount: nothing is read-only";
  }
  const Result r = Solobench("run " + kScenario + " --out " + (ro / "out").string() +
                             " --episodes 1 --set repeats=1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(Contains(r.output, (ro / "out").string() + ": cannot create the folder ("))
      << r.output;
  if (mounted) {
    EXPECT_EQ(::umount(ro.c_str()), 0);
  }
}

TEST(FaultE2E, ATrajectoryFolderThatCannotBeMadeStopsTheRunKeepingItsRows) {
  const fs::path out = Fresh("blocked_trajectories");
  fs::create_directories(out);
  std::ofstream(out / "trajectories") << "a file where the folder goes";
  const Result r = Solobench("run " + kScenario + " --out " + out.string() +
                             " --episodes 1 --set repeats=1 -j 2");
  EXPECT_EQ(r.exit_code, 3) << r.output;  // not 134: the worker's error reaches the run
  EXPECT_TRUE(Contains(r.output, (out / "trajectories").string() + ": cannot create the folder"))
      << r.output;
  EXPECT_EQ(RunStatuses(out / "results.sqlite"), "failed;");
}

// --resume and report refuse a store solobench did not make, leaving its bytes alone.
void ExpectRefusedStore(const std::string& name, const std::string& bytes, const std::string& why) {
  const fs::path out = Fresh(name);
  fs::create_directories(out);
  { std::ofstream(out / "results.sqlite", std::ios::binary) << bytes; }
  const std::string before = Read(out / "results.sqlite");
  const Result r = Solobench("run " + kScenario + " --out " + out.string() +
                             " --episodes 1 --set repeats=1 --resume");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, (out / "results.sqlite").string() +
                                     ": expected a solobench results store, got " + why))
      << r.output;
  EXPECT_EQ(Read(out / "results.sqlite"), before) << "the file was written into";
  const Result report = Solobench("report " + out.string());
  EXPECT_EQ(report.exit_code, 2) << report.output;
}

TEST(FaultE2E, ResumeRefusesAnEmptyStore) {
  ExpectRefusedStore("empty_store", "", "an empty file (remove it to start a new run)");
}

TEST(FaultE2E, ResumeRefusesACorruptStore) {
  ExpectRefusedStore("corrupt_store", std::string(8192, '\x5a'),
                     "a file SQLite cannot read (file is not a database)");
}

TEST(FaultE2E, ResumeRefusesAnSQLiteFileOfAnotherProgram) {
  const fs::path other = Fresh("other_db_source");
  fs::create_directories(other);
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open((other / "x.sqlite").c_str(), &h), SQLITE_OK);
  sqlite3_exec(h, "CREATE TABLE photos (id INTEGER, path TEXT)", nullptr, nullptr, nullptr);
  sqlite3_close(h);
  ExpectRefusedStore("foreign_store", Read(other / "x.sqlite"),
                     "an SQLite file of another kind (tables: photos)");
}

TEST(FaultE2E, ProvenanceReadsGitWithoutTakingItsLocks) {
  // a git on PATH that logs its arguments, then runs the real one
  const fs::path shim = Fresh("git_shim");
  fs::create_directories(shim);
  const std::string real = "/usr/bin/git";
  if (!fs::exists(real)) GTEST_SKIP() << "no git";
  std::ofstream(shim / "git") << "#!/bin/sh\necho \"$@\" >> " << (shim / "calls").string()
                              << "\nexec " << real << " \"$@\"\n";
  fs::permissions(shim / "git", fs::perms::owner_all);
  const fs::path out = Fresh("provenance");
  const Result r = Solobench(
      "run " + kScenario + " --out " + out.string() + " --episodes 1 --set repeats=1 --format md",
      "PATH=" + shim.string() + ":$PATH");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string calls = Read(shim / "calls");
  ASSERT_FALSE(calls.empty()) << "git was not asked";
  std::istringstream lines(calls);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(line.rfind("--no-optional-locks ", 0), 0u) << line;
}

}  // namespace
}  // namespace solobench::fault_e2e

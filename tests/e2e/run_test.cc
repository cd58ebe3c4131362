// End-to-end: `solobench run` on a small scenario, checked through its results file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "harness/run/result_store.h"
#include "tests/temp_dir.h"

namespace {

const std::string kScenario = std::string(SOLOBENCH_SOURCE_DIR) + "/tests/e2e/data/small_run.json";

std::filesystem::path Fresh(const std::string& name) {
  const auto dir = solobench::testing::ProcessTempDir("solobench_e2e_") / name;
  std::filesystem::remove_all(dir);
  return dir;
}

// Starts `solobench ARGS...` with output to a log; returns its pid.
pid_t Spawn(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = SOLOBENCH_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::filesystem::create_directories(log.parent_path());
    FILE* f = std::fopen(log.c_str(), "w");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int RunCli(const std::vector<std::string>& args, const std::filesystem::path& log) {
  return Wait(Spawn(args, log));
}

// Every stored row as bytes, wall time left out (the one field that is not deterministic).
std::string Rows(const std::filesystem::path& dir) {
  solobench::run::ResultStore store(dir / "results.sqlite",
                                    solobench::run::ResultStore::Mode::kReadOnly);
  std::string s;
  for (const auto& r : store.Records()) {
    s += r.job_hash + '|' + r.robot + '|' + r.variant + '|' + r.condition + '|' +
         solobench::core::ToString(r.status) + '|' + r.reason + '|' + std::to_string(r.seed) + '|';
    s.append(reinterpret_cast<const char*>(&r.end_time_s), sizeof(double));
    for (const auto& [k, v] : r.metrics) {
      s += k;
      s.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    s += '\n';
  }
  return s;
}

size_t StoredRows(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir / "results.sqlite")) return 0;
  try {
    return solobench::run::ResultStore(dir / "results.sqlite",
                                       solobench::run::ResultStore::Mode::kReadOnly)
        .FinishedHashes()
        .size();
  } catch (const std::exception&) {
    return 0;  // the writer is creating the file
  }
}

TEST(RunE2E, SameRowsBitForBitWithOneAndTwoThreads) {
  const auto a = Fresh("j1"), b = Fresh("j2"), c = Fresh("j2again");
  ASSERT_EQ(RunCli({"run", kScenario, "--out", a.string(), "-j", "1"}, a / "log"), 0)
      << ReadAll(a / "log");
  ASSERT_EQ(RunCli({"run", kScenario, "--out", b.string(), "-j", "2"}, b / "log"), 0);
  ASSERT_EQ(RunCli({"run", kScenario, "--out", c.string(), "-j", "2"}, c / "log"), 0);
  const std::string rows = Rows(a);
  EXPECT_EQ(StoredRows(a), 36u);  // 2 terrains × 3 robot variants × 2 repeats × 3 episodes
  EXPECT_EQ(rows, Rows(b));
  EXPECT_EQ(rows, Rows(c));
  for (const char* f : {"report.md", "report.json", "report.csv", "episodes.csv", "episodes.jsonl"})
    EXPECT_TRUE(std::filesystem::exists(a / f)) << f;
  EXPECT_NE(ReadAll(a / "report.md").find("terrain=uneven"), std::string::npos);
  // one kept trajectory per group (2 terrains × 3 robot variants), listed in the index
  const std::string index = ReadAll(a / "trajectories" / "index.csv");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 7) << index;
  EXPECT_EQ(ReadAll(a / "trajectories" / "index.csv"), ReadAll(b / "trajectories" / "index.csv"));
}

TEST(RunE2E, KilledAndResumedGivesTheUninterruptedRows) {
  const auto whole = Fresh("whole"), cut = Fresh("cut");
  ASSERT_EQ(RunCli({"run", kScenario, "--out", whole.string(), "-j", "2", "--episodes", "6"},
                   whole / "log"),
            0);
  const pid_t pid =
      Spawn({"run", kScenario, "--out", cut.string(), "-j", "2", "--episodes", "6"}, cut / "log");
  // kill it hard once some episodes are stored, well before the end (72 in all)
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (StoredRows(cut) < 10 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  EXPECT_EQ(Wait(pid), 128 + SIGKILL);
  const size_t kept = StoredRows(cut);
  EXPECT_GE(kept, 10u);
  EXPECT_LT(kept, 72u) << "the run finished before it was killed: nothing was tested";
  // without --resume an existing results file is refused, not overwritten
  EXPECT_EQ(RunCli({"run", kScenario, "--out", cut.string(), "--episodes", "6"}, cut / "log2"), 2);
  EXPECT_NE(ReadAll(cut / "log2").find("add --resume"), std::string::npos);
  ASSERT_EQ(
      RunCli({"run", kScenario, "--out", cut.string(), "-j", "2", "--episodes", "6", "--resume"},
             cut / "log3"),
      0);
  EXPECT_NE(ReadAll(cut / "log3").find(std::to_string(kept) + " episodes were already stored"),
            std::string::npos)
      << ReadAll(cut / "log3");
  EXPECT_EQ(Rows(cut), Rows(whole));  // none lost, none doubled, same bits
}

TEST(RunE2E, InterruptKeepsFinishedEpisodesAndExits130) {
  const auto dir = Fresh("sigint");
  const pid_t pid = Spawn({"run", kScenario, "--out", dir.string(), "-j", "1", "--episodes", "20",
                           "--format", "md,junit"},
                          dir / "log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (StoredRows(dir) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGINT);
  EXPECT_EQ(Wait(pid), 130);
  const std::string log = ReadAll(dir / "log");
  EXPECT_NE(log.find("interrupted:"), std::string::npos) << log;
  const size_t stored = StoredRows(dir);
  EXPECT_GE(stored, 3u);
  EXPECT_TRUE(std::filesystem::exists(dir / "report.md"));  // reports of what finished
  // the JUnit file does not pass a partial run: it says how much is missing
  const std::string junit = ReadAll(dir / "junit.xml");
  const std::string missing = std::to_string(240 - stored) + " of 240 episodes did not run";
  EXPECT_NE(junit.find("<error type=\"incomplete\" message=\"" + missing + "\""), std::string::npos)
      << junit;
}

TEST(RunE2E, BadScenarioFailsWithEveryProblemAndExit2) {
  const auto dir = Fresh("bad");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.json") << R"({"name": "bad", "robots": [{"robot": "solo7"}],
    "duration_s": -1, "terrain": {"kind": "lava"}})";
  EXPECT_EQ(RunCli({"validate", (dir / "bad.json").string()}, dir / "log"), 2);
  const std::string log = ReadAll(dir / "log");
  EXPECT_NE(log.find("/duration_s"), std::string::npos) << log;
  EXPECT_NE(log.find("/terrain/kind"), std::string::npos) << log;
  EXPECT_EQ(
      RunCli({"run", (dir / "bad.json").string(), "--out", (dir / "out").string()}, dir / "log2"),
      2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.sqlite"));
}

}  // namespace

namespace {

TEST(RunE2E, RendersTheFirstEpisodeOfEachGroup) {
  const auto dir = Fresh("render");
  ASSERT_EQ(RunCli({"run", kScenario, "--out", dir.string(), "--episodes", "1", "--set",
                    "robots=[{\"robot\": \"solo8\"}]", "--set", "repeats=1", "--set",
                    "render.width=320", "--set", "render.height=240", "--render", "1"},
                   dir / "log"),
            0)
      << ReadAll(dir / "log");
  size_t mp4 = 0, png = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "renders")) {
    mp4 += e.path().extension() == ".mp4";
    png += e.path().extension() == ".png";
    if (e.path().extension() != ".mp4") continue;
    // the scenario's render section sets the picture size
    const std::string probe = "ffprobe -v error -show_entries stream=width,height -of csv=p=0 '" +
                              e.path().string() + "' > '" + (dir / "probe").string() + "'";
    ASSERT_EQ(std::system(probe.c_str()), 0);
    EXPECT_EQ(ReadAll(dir / "probe"), "320,240\n");
  }
  EXPECT_EQ(mp4, 2u);  // one group per terrain
  EXPECT_EQ(png, 2u);
  EXPECT_NE(ReadAll(dir / "log").find("rendered 2 episodes"), std::string::npos);
}

}  // namespace

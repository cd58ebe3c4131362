// End-to-end: runs the solobench binary and checks what it prints and returns.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/e2e/solobench_process.h"
#include "tests/temp_dir.h"

namespace {

using Result = solobench::testing::CliResult;
using solobench::testing::RunSolobench;

// The digest column of a `stand --digest` table, one per row.
std::vector<std::string> Digests(const std::string& table) {
  std::vector<std::string> out;
  const std::regex hex("([0-9a-f]{16})\\s*$");
  std::smatch m;
  size_t start = 0;
  while (start < table.size()) {
    size_t end = table.find('\n', start);
    if (end == std::string::npos) end = table.size();
    const std::string line = table.substr(start, end - start);
    if (std::regex_search(line, m, hex)) out.push_back(m[1]);
    start = end + 1;
  }
  return out;
}

TEST(Cli, HelpOnEverySubcommand) {
  const Result top = RunSolobench("--help");
  EXPECT_EQ(top.exit_code, 0);
  for (const char* sub : {"robots", "stand", "bench"}) {
    EXPECT_NE(top.output.find(sub), std::string::npos) << sub;
    const Result r = RunSolobench(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
  EXPECT_NE(RunSolobench("stand --help").output.find("--terrain"), std::string::npos);
}

TEST(Cli, RobotsListsAllThree) {
  const Result r = RunSolobench("robots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"solo8", "solo9", "solo12"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
  EXPECT_NE(r.output.find("default, fixed, free"), std::string::npos) << r.output;
}

TEST(Cli, UnknownRobotIsAClearError) {
  const Result r = RunSolobench("robots nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("nope"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("solo9"), std::string::npos) << r.output;  // lists what exists
}

TEST(Cli, UnknownTerrainListsTheAllowedKinds) {
  const Result r = RunSolobench("stand -r solo8 -t lava -d 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown terrain kind \"lava\"; allowed: \"flat\", \"uneven\", "
                          "\"steps\", \"ramp\", \"stairs\""),
            std::string::npos)
      << r.output;
}

TEST(Cli, StandIsBitIdenticalAcrossProcessesAndSeedsDiffer) {
  const std::string args = "stand -r solo9 -v default -v free -t uneven --table-i -d 1 --digest ";
  const Result a = RunSolobench(args + "-s 5");
  const Result b = RunSolobench(args + "-s 5");
  const Result c = RunSolobench(args + "-s 6");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto da = Digests(a.output), db = Digests(b.output), dc = Digests(c.output);
  ASSERT_EQ(da.size(), 2u) << a.output;
  EXPECT_EQ(da, db);
  ASSERT_EQ(dc.size(), 2u);
  EXPECT_NE(da[0], dc[0]);
  EXPECT_NE(da[1], dc[1]);
}

TEST(Cli, StandReportsEveryVariantSurviving) {
  const Result r = RunSolobench("stand -d 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  size_t survived = 0;
  for (size_t p = r.output.find("survived"); p != std::string::npos;
       p = r.output.find("survived", p + 1))
    ++survived;
  EXPECT_EQ(survived, 5u) << r.output;  // solo8, solo9 ×3, solo12
}

TEST(Cli, BenchPrintsBothLoops) {
  const Result r =
      RunSolobench("bench -r solo8 -t flat --seconds 0.2 --repeats 1 --memory-worlds 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bare steps/s"), std::string::npos);
  EXPECT_NE(r.output.find("harness/bare"), std::string::npos);
  const std::regex row("solo8\\s+flat\\s+[0-9]+\\s+[0-9]+\\s+[0-9.]+\\s+[0-9.]+");
  EXPECT_TRUE(std::regex_search(r.output, row)) << r.output;
}

// `policy info` and `policy eval` read the shipped tg policy files as what they are.
TEST(Cli, PolicyInfoAndEvalReadATgPolicyFile) {
  const std::string file =
      std::string(SOLOBENCH_SOURCE_DIR) + "/robots/solo9/policies/trot/policy.json";
  const Result info = RunSolobench("policy info " + file);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  for (const char* needle :
       {"tg policy: ", "robot solo9, gait trot, foot space cartesian, 9 joints",
        "schedule: lag behind FL (cycles) FL 0, FR 0.5, HL 0.5, HR 0; duty factor 0.6",
        "heading_gain", "feedback: 13 outputs × 35 inputs, without a bias",
        "TG phase (sin, cos of 2π·phase)", "joint order: FL_HFE, FL_KFE", "PD: kp 40", "git_commit",
        "command: solobench train"})
    EXPECT_NE(info.output.find(needle), std::string::npos) << needle << "\n" << info.output;

  // At the normalizer's mean every normalized input is 0, so u is 0; one standard deviation up
  // input k gives the feedback matrix's column k.
  std::ifstream in(file);
  const auto p = nlohmann::json::parse(in);
  const auto mean = p["normalizer"]["mean"].get<std::vector<double>>();
  const auto sd = p["normalizer"]["std"].get<std::vector<double>>();
  const auto m = p["feedback"]["matrix"].get<std::vector<double>>();
  const int rows = p["feedback"]["rows"], cols = p["feedback"]["cols"];
  const int k = 7;  // an input in q - q_default
  std::vector<double> up = mean;
  up[k] += sd[k];
  const auto obs = solobench::testing::ProcessTempDir("cli_test_") / "obs.json";
  std::ofstream(obs) << nlohmann::json({mean, up}).dump();
  const Result eval = RunSolobench("policy eval " + file + " --obs " + obs.string());
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  std::istringstream lines(eval.output);
  std::string line0, line1;
  std::getline(lines, line0);
  std::getline(lines, line1);
  const auto u0 = nlohmann::json::parse(line0).get<std::vector<double>>();
  const auto u1 = nlohmann::json::parse(line1).get<std::vector<double>>();
  ASSERT_EQ(static_cast<int>(u0.size()), rows);
  ASSERT_EQ(static_cast<int>(u1.size()), rows);
  for (int r = 0; r < rows; ++r) {
    EXPECT_NEAR(u0[r], 0.0, 1e-9) << r;
    EXPECT_NEAR(u1[r], m[r * cols + k], 1e-7 * (1 + std::abs(m[r * cols + k]))) << r;
  }

  std::ofstream(obs) << "[[1, 2, 3]]";
  const Result bad = RunSolobench("policy eval " + file + " --obs " + obs.string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("expected 35 numbers"), std::string::npos) << bad.output;
}

}  // namespace

// Every worked export of docs/examples/policies: `policy info` names its stack's layout, and
// `run` takes it through an episode at the rates its manifest was trained at, end to end.
TEST(Cli, EveryWorkedExportRunsAnEpisode) {
  const std::string root = std::string(SOLOBENCH_SOURCE_DIR) + "/docs/examples/policies/";
  struct Case {
    std::string folder, robot, layout;
    int physics_hz;
  };
  const std::vector<Case> cases = {
      {"legged_gym_solo8", "solo8", "stock legged_gym", 200},
      {"cassi_fork_solo8", "solo8", "the solo8 fork of legged_gym", 200},
      {"isaaclab_solo12", "solo12", "Isaac Lab style", 200},
      {"rsl_rl2_solo9", "solo9", "observation normalizer outside the graph", 1000},
      {"rsl_rl3_solo12", "solo12", "stock legged_gym", 1000},
      {"lstm_solo9", "solo9", "recurrent actor (rsl_rl's LSTM / GRU export)", 1000}};
  const auto dir = solobench::testing::ProcessTempDir("cli_test_") / "exports";
  std::filesystem::create_directories(dir);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.folder);
    const std::string manifest = root + c.folder + "/policy.json";
    const Result info = RunSolobench("policy info " + manifest);
    ASSERT_EQ(info.exit_code, 0) << info.output;
    EXPECT_NE(info.output.find(c.layout), std::string::npos) << info.output;
    const auto scenario = dir / (c.folder + ".json");
    std::ofstream(scenario) << R"({"name": ")" << c.folder << R"(", "robots": [{"robot": ")"
                            << c.robot << R"("}], "gaits": ["trot"],
      "policy": {"backend": "onnx", "file": ")"
                            << manifest << R"("},
      "physics_hz": )" << c.physics_hz
                            << R"(, "control_hz": 50, "duration_s": 1, "episodes": 1,
      "metrics": {"steady_start_s": 0.5},
      "commands": {"kind": "constant", "vx_m_s": 0.5, "yaw_rate_rad_s": -0.3}})";
    const auto out = dir / c.folder;
    const Result run = RunSolobench("run " + scenario.string() + " -o " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::ifstream csv(out / "episodes.csv");
    std::string header, row, extra;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_FALSE(std::getline(csv, extra)) << "one episode, one row";
    // the episode ended as a robot does (survived or fell), not in an error or a divergence
    EXPECT_TRUE(row.find(",survived,") != std::string::npos ||
                row.find(",fell,") != std::string::npos)
        << row;
  }
}

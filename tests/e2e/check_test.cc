// End-to-end: `solobench check` against a baseline it wrote, through its exit codes and files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/e2e/solobench_process.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using solobench::testing::RunSolobench;

const std::string kSuite = std::string(SOLOBENCH_SOURCE_DIR) + "/tests/e2e/data/check_suite.json";

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class CheckTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = solobench::testing::ProcessTempDir("check_test_");
    fs::create_directories(dir_);
    baseline_ = dir_ / "baseline.json";
    const auto r = RunSolobench("check " + kSuite + " --baseline " + baseline_.string() +
                                " --update-baseline -o " + (dir_ / "base").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static fs::path dir_, baseline_;
};
fs::path CheckTest::dir_, CheckTest::baseline_;

// The run that made the baseline, and the same protocol drawn again, pass.
TEST_F(CheckTest, TheShippedPolicyPasses) {
  const std::string text = ReadFile(baseline_);
  EXPECT_NE(text.find("\"format\": \"solobench-baseline\""), std::string::npos);
  EXPECT_NE(text.find("\"check_small\": \""), std::string::npos) << text;
  EXPECT_NE(text.find("\"episodes_per_group\": 24"), std::string::npos) << text;
  const auto same = RunSolobench("check " + kSuite + " --baseline " + baseline_.string() +
                                 " --results " + (dir_ / "base").string());
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("## solobench check: no regression"), std::string::npos);
  const auto other_seed =
      RunSolobench("check " + kSuite + " --baseline " + baseline_.string() + " --set seed=6 -o " +
                   (dir_ / "seed6").string() + " --junit " + (dir_ / "seed6.xml").string());
  EXPECT_EQ(other_seed.exit_code, 0) << other_seed.output;
  EXPECT_NE(ReadFile(dir_ / "seed6.xml").find("failures=\"0\""), std::string::npos);
}

// Its feedback zeroed, the policy loses tracking: exit 1, and the message, the JUnit failure
// and the Markdown summary name the group and the numbers.
TEST_F(CheckTest, ADegradedPolicyFailsNamingTheGroups) {
  std::ifstream in(std::string(SOLOBENCH_SOURCE_DIR) + "/robots/solo9/policies/trot/policy.json");
  nlohmann::json p = nlohmann::json::parse(in);
  for (auto& w : p["feedback"]["matrix"]) w = 0.0;
  const fs::path degraded = dir_ / "degraded.json";
  std::ofstream(degraded) << p.dump();
  const auto r = RunSolobench(
      "check " + kSuite + " --baseline " + baseline_.string() +
      " --set /policy/file=" + degraded.string() + " -o " + (dir_ / "degraded").string() +
      " --junit " + (dir_ / "degraded.xml").string() + " --md " + (dir_ / "degraded.md").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("regression: check_small solo9 default trot terrain="), std::string::npos)
      << r.output;
  const std::string junit = ReadFile(dir_ / "degraded.xml");
  EXPECT_NE(junit.find("<failure message=\"check_small solo9 default trot terrain="),
            std::string::npos)
      << junit;
  EXPECT_NE(ReadFile(dir_ / "degraded.md").find("| regressed"), std::string::npos);
}

// Bad input is exit 2 and says what is wrong: no baseline, a changed protocol, a baseline
// group the suite no longer has.
TEST_F(CheckTest, BadInputIsExitTwo) {
  const auto missing =
      RunSolobench("check " + kSuite + " --baseline " + (dir_ / "none.json").string() +
                   " --results " + (dir_ / "base").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.json: expected a readable baseline file"), std::string::npos)
      << missing.output;

  const auto changed = RunSolobench("check " + kSuite + " --baseline " + baseline_.string() +
                                    " --set duration_s=5 --results " + (dir_ / "base").string());
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  EXPECT_NE(changed.output.find("/scenarios/check_small: expected the suite's protocol"),
            std::string::npos)
      << changed.output;

  std::string text = ReadFile(baseline_);
  const auto at = text.find("    {\"group\":");
  text.insert(at,
              "    {\"group\":\"check_small solo9 default trot terrain=stairs\",\"episodes\":16,"
              "\"survived\":16,\"metrics\":{}},\n");
  const fs::path extra = dir_ / "extra_group.json";
  std::ofstream(extra) << text;
  const auto gone = RunSolobench("check " + kSuite + " --baseline " + extra.string() +
                                 " --results " + (dir_ / "base").string());
  EXPECT_EQ(gone.exit_code, 2) << gone.output;
  EXPECT_NE(
      gone.output.find("\"check_small solo9 default trot terrain=stairs\" are not in this run"),
      std::string::npos)
      << gone.output;
}

// The committed quick regression suite passes against its committed baseline: a change to a
// policy, a robot or the simulation that moves its numbers beyond their tolerances fails here
// (and, on purpose, --update-baseline then records the new numbers with the change).
TEST(CheckSuite, TheCiSuitePassesAgainstItsCommittedBaseline) {
  const std::string ci = std::string(SOLOBENCH_SOURCE_DIR) + "/scenarios/ci/";
  const auto out = solobench::testing::ProcessTempDir("check_test_") / "ci_suite";
  const auto r =
      RunSolobench("check " + ci + "regression.json " + ci + "regression_push.json --baseline " +
                   ci + "regression.baseline.json -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("## solobench check: no regression"), std::string::npos) << r.output;
}

// The shipped policy with noise on its feedback (three times the spread of its own weights, a
// seeded draw): the quick suite fails with exit 1 and names the groups that lost survival,
// gait or tracking. A subtler change (the feedback zeroed) is below what 20 episodes a group
// resolve among the suite's 250 tests: docs/check.md gives both figures.
TEST(CheckSuite, ANoisyPolicyFailsTheCiSuiteNamingTheGroups) {
  const std::string ci = std::string(SOLOBENCH_SOURCE_DIR) + "/scenarios/ci/";
  std::ifstream in(std::string(SOLOBENCH_SOURCE_DIR) + "/robots/solo9/policies/trot/policy.json");
  nlohmann::json p = nlohmann::json::parse(in);
  auto& w = p["feedback"]["matrix"];
  double sum = 0, sum2 = 0;
  for (const auto& x : w) {
    sum += x.get<double>();
    sum2 += x.get<double>() * x.get<double>();
  }
  const double n = static_cast<double>(w.size()), sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  // SplitMix64 and Box-Muller: the same draw with every standard library
  uint64_t state = 1;
  auto uniform = [&state] {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return (static_cast<double>((z ^ (z >> 31)) >> 11) + 0.5) / 9007199254740992.0;
  };
  for (auto& x : w)
    x = x.get<double>() +
        3 * sd * std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform());
  const auto dir = solobench::testing::ProcessTempDir("check_test_");
  std::filesystem::create_directories(dir);
  const auto noisy = dir / "noisy_trot.json";
  std::ofstream(noisy) << p.dump();
  const auto r = RunSolobench(
      "check " + ci + "regression.json " + ci + "regression_push.json --baseline " + ci +
      "regression.baseline.json -o " + (dir / "noisy_ci").string() +
      " --set 'policies=[{\"robot\":\"solo9\",\"gait\":\"trot\",\"backend\":\"tg\",\"file\":\"" +
      noisy.string() + "\"}]'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("regression: ci_regression solo9 default trot terrain="),
            std::string::npos)
      << r.output;
  // only the policy that changed: no other robot's group is named
  EXPECT_EQ(r.output.find("regression: ci_regression solo12"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("regression: ci_regression solo8"), std::string::npos) << r.output;
}

}  // namespace

// MakePlan: every problem of every file a command is given, one line each, before any episode;
// `validate` prints them, `run` refuses them.
#include "harness/run/plan.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace solobench::run {
namespace {

namespace fs = std::filesystem;

class PlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("solobench_plan_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // The plan's problems, one line each, as `validate` prints them; 2 when there are any.
  int Validate(const std::vector<std::string>& files) {
    PlanOptions options;
    options.robots_dir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";
    plan_ = MakePlan({files.begin(), files.end()}, options);
    std::ostringstream out;
    for (const auto& line : plan_.problems) out << line << "\n";
    out_ = out.str();
    return plan_.problems.empty() ? 0 : 2;
  }

  fs::path dir_;
  Plan plan_;
  std::string out_;
};

TEST_F(PlanTest, ValidFilesPrintNothing) {
  const std::string good = Write("good.json", R"({"name": "g", "robots": [{"robot": "solo9"}]})");
  const std::string shipped = std::string(SOLOBENCH_SOURCE_DIR) + "/scenarios/paper/pushes.json";
  EXPECT_EQ(Validate({good, shipped}), 0);
  EXPECT_EQ(out_, "");
}

TEST_F(PlanTest, EveryErrorOfEveryFileIsALine) {
  const std::string good = Write("good.json", R"({"name": "g", "robots": [{"robot": "solo9"}]})");
  const std::string bad = Write("bad.json", R"({"name": "b", "robots": [{"robot": "solo7"}],
                                               "episodes": 0})");
  const std::string none = (dir_ / "none.json").string();
  EXPECT_EQ(Validate({bad, good, none}), 2);
  EXPECT_EQ(out_, bad +
                      ": /robots/0/robot: expected one of the robots \"solo12\", \"solo8\", "
                      "\"solo9\", got \"solo7\"\n" +
                      bad + ": /episodes: expected integer in [1, 1000000], got 0\n" + none +
                      ": expected a readable scenario file, got no such file\n");
}

TEST_F(PlanTest, SweepCombinationsAreExpanded) {
  const std::string file = Write("s.json", R"({"name": "s", "robots": [{"robot": "solo8"}],
    "sweep": {"grid": [{"path": "/physics_hz", "values": [1000, 1500]},
                       {"path": "/control_hz", "values": [50, 40]}]}})");
  EXPECT_EQ(Validate({file}), 2);
  EXPECT_EQ(out_, file +
                      ": condition physics_hz=1500 control_hz=40: /control_hz: expected a "
                      "divisor of physics_hz (1500), got 40\n");
}

// A scenario running `backend` from `file` for solo9's trot.
std::string PolicyScenario(const std::string& backend, const std::string& file) {
  return R"({"name": "p", "robots": [{"robot": "solo9"}], "gaits": ["trot"], "policy": {"backend": ")" +
         backend + R"(", "file": ")" + file + R"("}})";
}

TEST_F(PlanTest, PolicyFilesThatCannotBeReadAreRefusedWithTheirPointer) {
  const std::string missing = Write("missing.json", PolicyScenario("tg", "nope.json"));
  const std::string folder = Write("folder.json", PolicyScenario("tg", dir_.string()));
  const std::string device = Write("device.json", PolicyScenario("onnx", "/dev/zero"));
  EXPECT_EQ(Validate({missing, folder, device}), 2);
  EXPECT_EQ(out_, missing + ": /policy/file: expected a policy file for solo9 trot, got \"" +
                      (dir_ / "nope.json").string() + "\" (no such file)\n" + folder +
                      ": /policy/file: expected a policy file for solo9 trot, got \"" +
                      dir_.string() + "\" (a directory)\n" + device +
                      ": /policy/file: expected a policy file for solo9 trot, got \"/dev/zero\" "
                      "(not a regular file)\n");
  EXPECT_TRUE(plan_.jobs.empty());
}

TEST_F(PlanTest, APolicyItsBackendCannotReadIsRefusedBeforeAnyEpisode) {
  const std::string passwd = Write("passwd.json", PolicyScenario("onnx", "/etc/passwd"));
  const std::string backend = Write("backend.json", PolicyScenario("nosuch", ""));
  EXPECT_EQ(Validate({passwd, backend}), 2);
  ASSERT_EQ(plan_.problems.size(), 2u) << out_;
  const std::string head = ": /policy: expected a policy that loads for solo9 trot, got ";
  // an ONNX file's manifest is looked up beside it (policy.json), and there is none
  EXPECT_EQ(plan_.problems[0],
            passwd + head + "/etc/policy.json: expected a readable file, got no such file");
  EXPECT_EQ(plan_.problems[1].rfind(backend + head, 0), 0u) << plan_.problems[1];
  EXPECT_NE(plan_.problems[1].find("nosuch"), std::string::npos) << plan_.problems[1];
}

TEST_F(PlanTest, APolicyMadeForAnotherControlRateIsRefusedNamingBothRates) {
  const std::string fixture =
      std::string(SOLOBENCH_SOURCE_DIR) + "/tests/harness/policy/fixtures/policy.json";
  std::string text = PolicyScenario("onnx", fixture);
  const std::string at50 = Write("at50.json", text);
  text.insert(text.size() - 1, R"(, "control_hz": 100)");
  const std::string at100 = Write("at100.json", text);
  EXPECT_EQ(Validate({at50, at100}), 2);
  ASSERT_EQ(plan_.problems.size(), 1u) << out_;
  EXPECT_EQ(plan_.problems[0], at100 +
                                   ": /policy: expected a policy made for the scenario's control "
                                   "rate, got the scenario's control_hz 100, a policy made for 50 "
                                   "Hz (its manifest's control_hz) (or set ignore_trained_rates "
                                   "to run at the scenario's)");
}

// legged_gym trains at 200 Hz physics (sim.dt 0.005, decimation 4): a manifest that says so is
// refused at the scenario's 1000 Hz, accepted at 200 Hz, and run anyway when asked.
TEST_F(PlanTest, APolicyTrainedAtAnotherPhysicsRateIsRefusedUnlessAsked) {
  const fs::path fixtures = fs::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/policy/fixtures";
  std::ifstream in(fixtures / "policy.json");
  std::stringstream manifest;
  manifest << in.rdbuf();
  std::string m = manifest.str();
  m.insert(m.rfind('}'), R"(, "physics_dt_s": 0.005, "decimation": 4)");
  m.replace(m.find("solo9_actor.onnx"), 16, (fixtures / "solo9_actor.onnx").string());
  const std::string policy = Write("rates.json", m);
  std::string text = PolicyScenario("onnx", policy);
  const std::string at1000 = Write("at1000.json", text);
  std::string at200_text = text;
  at200_text.insert(at200_text.size() - 1, R"(, "physics_hz": 200)");
  const std::string at200 = Write("at200.json", at200_text);
  EXPECT_EQ(Validate({at1000, at200}), 2);
  ASSERT_EQ(plan_.problems.size(), 1u) << out_;
  EXPECT_EQ(plan_.problems[0], at1000 +
                                   ": /policy: expected a policy trained at the scenario's "
                                   "physics rate, got the scenario's physics_hz 1000, a policy "
                                   "trained at 200 Hz (its manifest's physics_dt_s or decimation) "
                                   "(or set ignore_trained_rates to run at the scenario's)");
  std::string ignored = text;
  ignored.replace(ignored.find("\"backend\""), 0, R"("ignore_trained_rates": true, )");
  EXPECT_EQ(Validate({Write("ignored.json", ignored)}), 0) << out_;
}

TEST_F(PlanTest, ModelsAndPoliciesAreLoadedOncePerRobotAndPolicy) {
  // the shipped pushes scenario: two robots, one gait, a sweep of push levels
  const std::string pushes = std::string(SOLOBENCH_SOURCE_DIR) + "/scenarios/paper/pushes.json";
  ASSERT_EQ(Validate({pushes}), 0) << out_;
  ASSERT_EQ(plan_.scenarios.size(), 1u);
  const PlannedScenario& s = plan_.scenarios[0];
  const auto& spec = s.loaded.spec;
  size_t variants = 0;
  for (const auto& r : spec.robots) variants += r.variants.size();
  EXPECT_EQ(plan_.jobs.size(), s.conditions.size() * variants * spec.gaits.size() *
                                   static_cast<size_t>(spec.repeats * spec.episodes));
  EXPECT_EQ(plan_.resources.models.size(), spec.robots.size());
  EXPECT_EQ(plan_.resources.model_hashes.size(), spec.robots.size());
  EXPECT_EQ(plan_.resources.policies.size(), spec.robots.size() * spec.gaits.size());
  for (size_t i = 0; i < plan_.jobs.size(); ++i) {
    EXPECT_EQ(plan_.jobs[i].index, i);
    EXPECT_NO_THROW(ResourcesFor(plan_.jobs[i], plan_.resources));
  }
  EXPECT_EQ(s.hash, ScenarioHash(spec));
}

TEST_F(PlanTest, AShardPlansItsJobsButChecksEveryPolicy) {
  const std::string good = Write("good.json", R"({"name": "g", "robots": [{"robot": "solo9"}],
                                                 "episodes": 5})");
  PlanOptions options;
  options.robots_dir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";
  std::vector<size_t> seen;
  for (int i = 0; i < 3; ++i) {
    options.expand.shard_index = i;
    options.expand.shard_count = 3;
    const Plan shard = MakePlan({good}, options);
    ASSERT_TRUE(shard.problems.empty());
    for (const auto& j : shard.jobs) {
      EXPECT_EQ(static_cast<int>(j.index % 3), i);
      seen.push_back(j.index);
    }
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<size_t>{0, 1, 2, 3, 4}));  // the union is the run, no overlap
  options.expand.shard_index = 1;
  const std::string bad = Write("bad.json", PolicyScenario("tg", "nope.json"));
  EXPECT_FALSE(MakePlan({bad}, options).problems.empty());
}

}  // namespace
}  // namespace solobench::run

// Sweeps: point counts, order, labels and overrides; seeded random samples; expansion into
// specs; what the loader rejects.
#include "harness/scenario/sweep.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "harness/scenario/scenario_json.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Lines = std::vector<std::string>;

SweepSpec Sweep(const char* text) { return FromJson<SweepSpec>(Json::parse(text)); }

Lines Labels(const std::vector<SweepPoint>& points) {
  Lines labels;
  for (const auto& p : points) labels.push_back(p.label);
  return labels;
}

TEST(SweepTest, NoSweepIsOneEmptyPoint) {
  const std::vector<SweepPoint> points = SweepPoints(std::nullopt);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].label, "");
  EXPECT_EQ(points[0].overrides, Json::object());
}

TEST(SweepTest, GridIsTheProductFirstAxisSlowest) {
  const std::vector<SweepPoint> points = SweepPoints(Sweep(R"({"grid": [
    {"path": "/terrain/kind", "values": ["flat", "steps"]},
    {"path": "randomization.friction", "values": [0.2, 1.0, 2.5], "label": "mu"}]})"));
  ASSERT_EQ(points.size(), 6u);
  // labels: the path's last token unless named; numbers to 4 significant digits
  EXPECT_EQ(Labels(points), (Lines{"kind=flat mu=0.2", "kind=flat mu=1", "kind=flat mu=2.5",
                                   "kind=steps mu=0.2", "kind=steps mu=1", "kind=steps mu=2.5"}));
  EXPECT_EQ(points[4].overrides,
            Json::parse(R"({"/terrain/kind": "steps", "/randomization/friction": 1.0})"));
}

TEST(SweepTest, AnAxisWithSeveralPathsSetsThemTogether) {
  const std::vector<SweepPoint> points = SweepPoints(Sweep(R"({"grid": [
    {"path": ["/disturbances/0/x/symmetric", "/disturbances/0/y/symmetric"],
     "values": [0.5, 0.7, 1.0], "label": "push"}]})"));
  EXPECT_EQ(Labels(points), (Lines{"push=0.5", "push=0.7", "push=1"}));
  EXPECT_EQ(points[1].overrides, Json::parse(R"({"/disturbances/0/x/symmetric": 0.7,
                                                  "/disturbances/0/y/symmetric": 0.7})"));
}

TEST(SweepTest, RandomSamplesAreSeededAndPrefixStable) {
  const char* text = R"({"random": {"count": COUNT, "seed": 7, "params": [
    {"path": "/randomization/friction", "uniform": [0.2, 2.5], "label": "mu"},
    {"path": "/terrain/kind", "choice": ["flat", "uneven", "steps"]}]}})";
  const auto with_count = [&](int n) {
    std::string t = text;
    t.replace(t.find("COUNT"), 5, std::to_string(n));
    return SweepPoints(Sweep(t.c_str()));
  };
  const std::vector<SweepPoint> five = with_count(5), three = with_count(3);
  ASSERT_EQ(five.size(), 5u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(five[i].overrides, three[i].overrides) << i;
  EXPECT_EQ(with_count(5)[4].overrides, five[4].overrides);  // same seed, same draws
  for (const auto& p : five) {
    const double mu = p.overrides["/randomization/friction"].get<double>();
    EXPECT_GE(mu, 0.2);
    EXPECT_LT(mu, 2.5);
    EXPECT_EQ(p.label.substr(0, 6), "#" + std::to_string(&p - five.data()) + " mu=");
    EXPECT_NE(p.label.find(" kind="), std::string::npos);
  }
  // sample i draws from Rng(DeriveSeed({seed, i})), one draw per parameter in order
  core::Rng rng(core::DeriveSeed({7, 2}));
  const double mu = rng.Uniform(0.2, 2.5);
  const Lines kinds = {"flat", "uneven", "steps"};
  EXPECT_EQ(five[2].overrides["/randomization/friction"], mu);
  EXPECT_EQ(five[2].overrides["/terrain/kind"], kinds[rng.Below(3)]);
  char label[64];
  std::snprintf(label, sizeof label, "#2 mu=%.4g kind=", mu);
  EXPECT_EQ(five[2].label.substr(0, std::string(label).size()), label);
}

TEST(SweepTest, EveryRandomSampleRunsAtEveryGridPoint) {
  const std::vector<SweepPoint> points = SweepPoints(Sweep(R"({
    "grid": [{"path": "/gaits", "values": [["trot"], ["leap"]], "label": "gait"}],
    "random": {"count": 2, "params": [{"path": "/seed", "choice": [1, 2, 3]}]}})"));
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].label.substr(0, 17), "gait=[\"trot\"] #0 ");
  EXPECT_EQ(points[3].label.substr(0, 17), "gait=[\"leap\"] #1 ");
  EXPECT_EQ(points[1].overrides["/seed"], points[3].overrides["/seed"]);  // sample 1 both times
}

class ExpandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("solobench_sweep_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    options_.robots_dir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& text) {
    std::ofstream(dir_ / "s.json") << text;
    return dir_ / "s.json";
  }
  Lines Errors(const std::string& text) {
    Lines lines = CheckScenarioFile(Write(text), options_);
    for (auto& l : lines) l.erase(0, l.find(": ") + 2);  // the file name
    return lines;
  }

  fs::path dir_;
  LoadOptions options_;
};

TEST_F(ExpandTest, ConditionsAreResolvedSpecs) {
  const LoadedScenario loaded = LoadScenario(Write(R"({"name": "t", "robots": [{"robot": "solo8"}],
    "terrain": {"kind": "steps"},
    "sweep": {"grid": [{"path": "terrain.steps.max_height_m", "values": [0.025, 0.029],
                        "label": "h"}]}})"),
                                             options_);
  const std::vector<Condition> conditions = ExpandSweep(loaded);
  ASSERT_EQ(conditions.size(), 2u);
  EXPECT_EQ(conditions[1].index, 1);
  EXPECT_EQ(conditions[1].label, "h=0.029");
  EXPECT_EQ(conditions[1].overrides, Json::parse(R"({"/terrain/steps/max_height_m": 0.029})"));
  EXPECT_EQ(conditions[1].spec.terrain.steps.max_height_m, 0.029);
  EXPECT_FALSE(conditions[1].spec.sweep.has_value());
  EXPECT_EQ(loaded.spec.terrain.steps.max_height_m, 0.025);  // the default, unswept
}

TEST_F(ExpandTest, WithoutSweepOneCondition) {
  const std::vector<Condition> conditions = ExpandSweep(
      LoadScenario(Write(R"({"name": "t", "robots": [{"robot": "solo8"}]})"), options_));
  ASSERT_EQ(conditions.size(), 1u);
  EXPECT_EQ(conditions[0].label, "");
  EXPECT_EQ(conditions[0].spec.name, "t");
}

TEST_F(ExpandTest, ACombinationCanFailWhereEachValuePassed) {
  const LoadedScenario loaded = LoadScenario(Write(R"({"name": "t", "robots": [{"robot": "solo8"}],
    "sweep": {"grid": [{"path": "/physics_hz", "values": [1000, 1500]},
                       {"path": "/control_hz", "values": [50, 40]}]}})"),
                                             options_);
  try {
    ExpandSweep(loaded);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.lines(), Lines{(dir_ / "s.json").string() +
                               ": condition physics_hz=1500 control_hz=40: /control_hz: expected "
                               "a divisor of physics_hz (1500), got 40"});
  }
}

TEST_F(ExpandTest, LoaderChecksPathsAndEachValue) {
  EXPECT_EQ(Errors(R"({"name": "t", "robots": [{"robot": "solo8"}], "sweep": {"grid": [
    {"path": "/terain/kind", "values": ["flat"]},
    {"path": "/terrain/steps/max_height_m", "values": [0.025, -1]},
    {"path": ["/name", "/disturbances/2/x"], "values": [1]}]}})"),
            (Lines{"/sweep/grid/0/path: expected a path to a number, boolean or enum field of "
                   "the scenario, got \"/terain/kind\" (no key \"terain\" there)",
                   "/sweep/grid/1/values/1: expected number in [0, 1], got -1 at "
                   "/terrain/steps/max_height_m",
                   "/sweep/grid/2/path/0: expected a path to a number, boolean or enum field of "
                   "the scenario, got \"/name\" (not a number, boolean or enum field)",
                   "/sweep/grid/2/path/1: expected a path to a number, boolean or enum field of "
                   "the scenario, got \"/disturbances/2/x\" (no element 2 in /disturbances)"}));
}

TEST_F(ExpandTest, RandomParamsNeedOneKindAndNumberFieldsForUniform) {
  EXPECT_EQ(Errors(R"({"name": "t", "robots": [{"robot": "solo8"}], "sweep": {"random": {
    "count": 2, "params": [{"path": "/episodes", "uniform": [1, 5]},
                           {"path": "/seed", "uniform": [1, 2], "choice": [1]},
                           {"path": "/terrain/kind", "choice": ["flat", "lava"]}]}}})"),
            (Lines{"/sweep/random/params/0/path: expected a path to a number field of the "
                   "scenario, got \"/episodes\" (not a number field (uniform draws reals))",
                   "/sweep/random/params/1: expected exactly one of the keys uniform, choice, got "
                   "an object with 3 keys",
                   "/sweep/random/params/2/choice/1: expected one of \"flat\", \"uneven\", "
                   "\"steps\", \"ramp\", \"stairs\", got \"lava\" at /terrain/kind"}));
}

}  // namespace
}  // namespace solobench::scenario

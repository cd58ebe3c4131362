// Every scenario shipped under scenarios/ loads, validates and expands; the paper's files say
// what the paper's experiments need.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "harness/scenario/scenario_load.h"
#include "harness/scenario/sweep.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(SOLOBENCH_SOURCE_DIR) / "scenarios";

LoadOptions Options() {
  LoadOptions options;
  options.robots_dir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";
  return options;
}

LoadedScenario Load(const std::string& relative) {
  return LoadScenario(kScenarios / relative, Options());
}

TEST(ScenarioFilesTest, EveryShippedScenarioLoadsAndExpands) {
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".json" || entry.path().parent_path().filename() == "schema" ||
        entry.path().string().ends_with(".baseline.json"))
      continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    try {
      const LoadedScenario loaded = LoadScenario(entry.path(), Options());
      EXPECT_FALSE(ExpandSweep(loaded).empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_EQ(count, 20);  // paper 6, courses 6, ci 3, sweeps 2, competence 3
}

TEST(ScenarioFilesTest, NamesAreUnique) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".json" || entry.path().parent_path().filename() == "schema" ||
        entry.path().string().ends_with(".baseline.json"))
      continue;
    const std::string name = LoadScenario(entry.path(), Options()).spec.name;
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
  }
}

void ExpectSame(const sim::Distribution& d, sim::Distribution::Kind kind, double lo, double hi) {
  EXPECT_EQ(d.kind, kind);
  EXPECT_DOUBLE_EQ(d.lo, lo);
  EXPECT_DOUBLE_EQ(d.hi, hi);
}

TEST(ScenarioFilesTest, PaperBaseHoldsTheSharedProtocol) {
  const ScenarioSpec spec = Load("paper/base.json").spec;
  EXPECT_EQ(spec.duration_s, 15.0);
  EXPECT_EQ(spec.episodes, 100);
  EXPECT_EQ(spec.repeats, 5);
  EXPECT_EQ(spec.randomization.preset, RandomizationPreset::kPaperTableI);
  ExpectSame(spec.randomization.values.friction, sim::Distribution::Kind::kUniform, 0.2, 2.5);
  ExpectSame(spec.randomization.values.added_base_mass_kg, sim::Distribution::Kind::kUniform, -0.7,
             1.5);
  const sim::SimulationSpec sim = SimulationSpecFor(spec, "default");
  EXPECT_DOUBLE_EQ(sim.physics_dt_s, 0.001);
  EXPECT_EQ(sim.decimation, 20);
  // the policy file is relative to base.json, wherever the extending file lives
  const episode::PolicySpec policy = PolicyFor(spec, "solo9", "trot");
  EXPECT_EQ(policy.backend, "tg");  // the project's own trained policies
  EXPECT_EQ(policy.file,
            (fs::path(SOLOBENCH_SOURCE_DIR) / "robots/solo9/policies/trot/policy.json").string());
}

TEST(ScenarioFilesTest, TurningIsFigureFive) {
  const ScenarioSpec spec = Load("paper/turning.json").spec;
  ASSERT_EQ(spec.robots.size(), 3u);
  EXPECT_EQ(spec.robots[2].robot, "solo12");
  EXPECT_EQ(spec.gaits, std::vector<std::string>{"trot"});
  EXPECT_EQ(spec.commands.kind, episode::CommandKind::kConstant);
  EXPECT_DOUBLE_EQ(spec.commands.vx_m_s, 0.6);
  EXPECT_DOUBLE_EQ(spec.commands.yaw_rate_rad_s, -0.4);
  EXPECT_EQ(spec.terrain.kind, sim::TerrainKind::kFlat);
  EXPECT_EQ(spec.episodes, 100);  // from base.json
}

// The competence bars of the shipped policies: every robot, variant and gait, 100 held-out
// episodes of 15 s, Table I, 0.6 m/s with a -0.4 rad/s turn and straight.
TEST(ScenarioFilesTest, CompetenceCoversEveryShippedPolicy) {
  const LoadedScenario loaded = Load("competence/policies.json");
  const ScenarioSpec& spec = loaded.spec;
  EXPECT_EQ(spec.gaits, (std::vector<std::string>{"trot", "leap", "crawl"}));
  ASSERT_EQ(spec.robots.size(), 3u);
  EXPECT_EQ(spec.robots[1].variants, (std::vector<std::string>{"default", "fixed", "free"}));
  EXPECT_EQ(spec.episodes, 100);
  EXPECT_DOUBLE_EQ(spec.duration_s, 15.0);
  EXPECT_DOUBLE_EQ(spec.commands.vx_m_s, 0.6);
  EXPECT_EQ(spec.terrain.kind, sim::TerrainKind::kFlat);
  EXPECT_EQ(ExpandSweep(loaded).size(), 2u);  // turning and straight
  for (const char* robot : {"solo8", "solo9", "solo12"})
    for (const char* gait : {"trot", "leap", "crawl"})
      EXPECT_TRUE(fs::exists(fs::path(SOLOBENCH_SOURCE_DIR) / "robots" / robot / "policies" / gait /
                             "config.json"))
          << robot << " " << gait;
}

// The friction breakdown: the competence scenario with friction held at six points spanning
// Table I's range, both commands, the rest of Table I still drawn.
TEST(ScenarioFilesTest, CompetenceFrictionHoldsFrictionAcrossTableOne) {
  const LoadedScenario loaded = Load("competence/friction.json");
  EXPECT_EQ(loaded.spec.episodes, 20);
  EXPECT_EQ(loaded.spec.seed, Load("competence/policies.json").spec.seed);
  const std::vector<Condition> conditions = ExpandSweep(loaded);
  ASSERT_EQ(conditions.size(), 12u);  // 2 commands × 6 frictions
  const double frictions[] = {0.2, 0.5, 1.0, 1.5, 2.0, 2.5};
  for (int i = 0; i < 12; ++i) {
    SCOPED_TRACE(conditions[i].label);
    ExpectSame(conditions[i].spec.randomization.values.friction, sim::Distribution::Kind::kConstant,
               frictions[i % 6], frictions[i % 6]);
    ExpectSame(conditions[i].spec.randomization.values.added_base_mass_kg,
               sim::Distribution::Kind::kUniform, -0.7, 1.5);  // Table I still drawn
    EXPECT_DOUBLE_EQ(conditions[i].spec.commands.yaw_rate_rad_s, i < 6 ? -0.4 : 0.0);
  }
  EXPECT_EQ(conditions[7].label, "yaw=0 friction=0.5");
}

// The load breakdown: added base mass held at four points spanning Table I's range, at a low
// and a high friction, both commands; the rest of Table I still drawn.
TEST(ScenarioFilesTest, CompetenceLoadHoldsMassAcrossTableOne) {
  const LoadedScenario loaded = Load("competence/load.json");
  EXPECT_EQ(loaded.spec.episodes, 10);
  EXPECT_EQ(loaded.spec.seed, Load("competence/policies.json").spec.seed);
  const std::vector<Condition> conditions = ExpandSweep(loaded);
  ASSERT_EQ(conditions.size(), 16u);  // 2 commands × 2 frictions × 4 masses
  const double masses[] = {-0.7, 0.0, 0.75, 1.5};
  for (int i = 0; i < 16; ++i) {
    SCOPED_TRACE(conditions[i].label);
    const sim::RandomizationSpec& r = conditions[i].spec.randomization.values;
    ExpectSame(r.added_base_mass_kg, sim::Distribution::Kind::kConstant, masses[i % 4],
               masses[i % 4]);
    const double friction = (i / 4) % 2 == 0 ? 0.5 : 2.0;
    ExpectSame(r.friction, sim::Distribution::Kind::kConstant, friction, friction);
    ExpectSame(r.com_shift_m, sim::Distribution::Kind::kUniform, -0.015, 0.015);  // still drawn
    EXPECT_DOUBLE_EQ(conditions[i].spec.commands.yaw_rate_rad_s, i < 8 ? -0.4 : 0.0);
  }
  EXPECT_EQ(conditions[13].label, "yaw=0 friction=2 mass=0");
}

TEST(ScenarioFilesTest, SurvivalIsTableTwo) {
  const ScenarioSpec uneven = Load("paper/survival_uneven.json").spec;
  EXPECT_EQ(uneven.gaits, (std::vector<std::string>{"leap", "crawl", "trot"}));
  EXPECT_EQ(uneven.terrain.kind, sim::TerrainKind::kUneven);
  EXPECT_DOUBLE_EQ(uneven.terrain.uneven.min_height_m, -0.035);
  EXPECT_DOUBLE_EQ(uneven.terrain.uneven.max_height_m, 0.035);

  const std::vector<Condition> steps = ExpandSweep(Load("paper/survival_steps.json"));
  ASSERT_EQ(steps.size(), 3u);
  const double heights[] = {0.025, 0.0275, 0.029};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(steps[i].spec.terrain.kind, sim::TerrainKind::kSteps);
    EXPECT_TRUE(steps[i].spec.terrain.steps.quantize);
    EXPECT_DOUBLE_EQ(steps[i].spec.terrain.steps.max_height_m, heights[i]);
  }
  EXPECT_EQ(steps[1].label, "step_m=0.0275");
}

TEST(ScenarioFilesTest, PushesIsTableThree) {
  const LoadedScenario loaded = Load("paper/pushes.json");
  ASSERT_EQ(loaded.spec.robots.size(), 2u);
  EXPECT_EQ(loaded.spec.robots[1].variants, (std::vector<std::string>{"default", "fixed", "free"}));
  const std::vector<Condition> conditions = ExpandSweep(loaded);
  ASSERT_EQ(conditions.size(), 3u);
  const double maxima[] = {0.5, 0.7, 1.0};
  for (int i = 0; i < 3; ++i) {
    const sim::PushSpec& push = conditions[i].spec.disturbances.at(0);
    EXPECT_EQ(push.kind, sim::PushKind::kSetVelocity);
    ExpectSame(push.interval_s, sim::Distribution::Kind::kConstant, 0, 0);  // every step
    ExpectSame(push.x, sim::Distribution::Kind::kUniform, -maxima[i], maxima[i]);
    ExpectSame(push.y, sim::Distribution::Kind::kUniform, -maxima[i], maxima[i]);
  }
  EXPECT_EQ(conditions[2].label, "push=1");
  EXPECT_EQ(conditions[0].overrides,
            nlohmann::ordered_json::parse(
                R"({"/disturbances/0/x/symmetric": 0.5, "/disturbances/0/y/symmetric": 0.5})"));
}

TEST(ScenarioFilesTest, CoursesUseWaypointsInTheStartFrame) {
  const ScenarioSpec turn = Load("courses/turn_180.json").spec;
  EXPECT_EQ(turn.commands.kind, episode::CommandKind::kWaypoints);
  EXPECT_EQ(turn.commands.waypoints.points_m.front(), Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(turn.randomization.preset, RandomizationPreset::kNone);
  const ScenarioSpec ramp = Load("courses/ramp_25.json").spec;
  EXPECT_EQ(ramp.terrain.kind, sim::TerrainKind::kRamp);
  EXPECT_DOUBLE_EQ(ramp.terrain.ramp.slope_deg, 25.0);
  const ScenarioSpec spin = Load("courses/turn_in_place.json").spec;
  EXPECT_EQ(spin.commands.vx_m_s, 0.0);
  EXPECT_GT(spin.commands.yaw_rate_rad_s, 0.0);
}

TEST(ScenarioFilesTest, CiQuickRunsEveryRobotOnFlatAndUneven) {
  const LoadedScenario quick = Load("ci/quick.json");
  EXPECT_EQ(quick.spec.robots.size(), 3u);
  EXPECT_LE(quick.spec.duration_s * quick.spec.episodes, 10.0);
  const std::vector<Condition> conditions = ExpandSweep(quick);
  ASSERT_EQ(conditions.size(), 2u);
  EXPECT_EQ(conditions[0].spec.terrain.kind, sim::TerrainKind::kFlat);
  EXPECT_EQ(conditions[1].spec.terrain.kind, sim::TerrainKind::kUneven);
}

TEST(ScenarioFilesTest, SweepExamplesExpand) {
  EXPECT_EQ(ExpandSweep(Load("sweeps/friction_grid.json")).size(), 5u);
  const std::vector<Condition> random = ExpandSweep(Load("sweeps/push_random.json"));
  ASSERT_EQ(random.size(), 16u);
  for (const Condition& c : random) {
    const double m = c.spec.disturbances.at(0).x.hi;
    EXPECT_GE(m, 0.2);
    EXPECT_LT(m, 1.2);
    EXPECT_EQ(c.spec.disturbances.at(0).y.hi, m);  // one draw for both paths
  }
}

}  // namespace
}  // namespace solobench::scenario

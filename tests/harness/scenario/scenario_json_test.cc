// ScenarioSpec <-> JSON: every section round-trips both ways, shorthands read as documented,
// and FromJson alone is strict.
#include "harness/scenario/scenario_json.h"

#include <gtest/gtest.h>

#include <map>

namespace solobench::scenario {
namespace {

using Json = nlohmann::ordered_json;
using sim::Distribution;

// JSON -> struct -> JSON gives the canonical text back.
template <class T>
void ExpectRoundTrip(const char* text) {
  const Json json = Json::parse(text);
  EXPECT_EQ(ToJson(FromJson<T>(json)), json) << text;
  // and the defaults survive struct -> JSON -> struct -> JSON
  EXPECT_EQ(ToJson(FromJson<T>(ToJson(T{}))), ToJson(T{}));
}

TEST(ScenarioJsonTest, RobotEntryRoundTrips) {
  ExpectRoundTrip<RobotEntry>(R"({"robot": "solo9", "variants": ["fixed", "free"]})");
}

TEST(ScenarioJsonTest, PolicyRoundTrips) {
  ExpectRoundTrip<episode::PolicySpec>(
      R"({"backend": "onnx", "file": "p.onnx", "kp_Nm_per_rad": 3.0, "kd_Nm_s_per_rad": 0.2,
          "params": {"obs_clip": 100}, "ignore_trained_rates": true})");
  ExpectRoundTrip<PolicyOverride>(
      R"({"robot": "solo9", "gait": "leap", "backend": "replay", "file": "r.json",
          "kp_Nm_per_rad": 1.0, "kd_Nm_s_per_rad": 0.1, "params": {},
          "ignore_trained_rates": false})");
}

TEST(ScenarioJsonTest, TerrainRoundTrips) {
  ExpectRoundTrip<sim::TerrainSpec>(R"({
    "kind": "steps", "size_m": 6.0, "horizontal_scale_m": 0.05, "vertical_scale_m": 0.004,
    "border_m": 5.0, "wall_slope_threshold": 0.1,
    "uneven": {"min_height_m": -0.02, "max_height_m": 0.03, "step_m": 0.01, "downsampled_scale_m": 0.4},
    "steps": {"max_height_m": 0.03, "min_size_m": 0.5, "max_size_m": 1.5, "num_rects": 10,
              "platform_size_m": 2.0, "quantize": false},
    "ramp": {"slope_deg": 20.0, "run_up_m": 1.5, "incline_length_m": 0.8, "top_length_m": 0.6,
             "down": false},
    "stairs": {"run_up_m": 1.0, "step_width_m": 0.25, "step_height_m": 0.04, "num_steps": 3,
               "landing_m": 0.8, "down": true, "symmetric": false}})");
  ExpectRoundTrip<sim::UnevenSpec>(
      R"({"min_height_m": -0.05, "max_height_m": 0.05, "step_m": 0.01, "downsampled_scale_m": 0.3})");
}

TEST(ScenarioJsonTest, CommandsRoundTrip) {
  ExpectRoundTrip<episode::CommandSpec>(R"({
    "kind": "waypoints", "vx_m_s": 0.3, "yaw_rate_rad_s": 0.1,
    "schedule": [{"start_s": 1.0, "vx_m_s": 0.2, "yaw_rate_rad_s": 0.1},
                 {"start_s": 2.0, "vx_m_s": 0.4, "yaw_rate_rad_s": -0.1}],
    "waypoints": {"points_m": [[1.0, 0.0], [1.0, 1.0]], "speed_m_s": 0.4,
                  "max_yaw_rate_rad_s": 0.6, "yaw_gain_per_s": 2.0, "reach_radius_m": 0.3,
                  "loop": true},
    "heading": {"heading_rad": 1.2, "gain_per_s": 0.7, "max_yaw_rate_rad_s": 0.8}})");
}

TEST(ScenarioJsonTest, PushRoundTrips) {
  ExpectRoundTrip<sim::PushSpec>(
      R"({"kind": "force", "start_s": 1.0, "interval_s": {"uniform": [10.0, 15.0]},
          "x": {"uniform": [-5.0, 5.0]}, "y": 2.0, "duration_s": 0.2})");
}

TEST(ScenarioJsonTest, RandomizationRoundTrips) {
  ExpectRoundTrip<RandomizationSection>(R"({
    "preset": "paper_table_i", "friction": 0.8, "restitution": {"uniform": [0.0, 0.1]},
    "added_base_mass_kg": {"uniform": [-0.7, 1.5]}, "com_shift_m": {"uniform": [-0.015, 0.015]},
    "joint_angle_scale": {"uniform": [0.9, 1.1]}, "spawn_offset_m": {"uniform": [-1.0, 1.0]},
    "spawn_yaw_rad": {"uniform": [-0.1, 0.1]}, "base_lin_vel_m_s": {"uniform": [-0.5, 0.5]},
    "base_ang_vel_rad_s": {"uniform": [-0.5, 0.5]}})");
}

TEST(ScenarioJsonTest, TerminationMetricsOutputsRoundTrip) {
  ExpectRoundTrip<sim::TerminationSpec>(
      R"({"on_contact": false, "contacts": "base_and_upper_legs", "contact_force_N": 2.0, "min_base_height_m": 0.1,
          "max_roll_rad": 0.5, "max_pitch_rad": 0.6, "max_base_speed_m_s": 20.0,
          "max_joint_speed_rad_s": 100.0})");
  ExpectRoundTrip<metrics::MetricOptions>(R"({"steady_start_s": 2.0, "contact_speed_m_s": 0.05})");
  ExpectRoundTrip<OutputSpec>(R"({"formats": ["latex", "junit"], "group_by": ["robot"],
    "summary_metrics": ["turning_radius_m"], "paper_table": {"table": "III", "terrain": ""},
    "table_note": "pushes from t = 0"})");
}

TEST(ScenarioJsonTest, SweepRoundTrips) {
  ExpectRoundTrip<SweepSpec>(R"({
    "grid": [{"path": "/terrain/kind", "values": ["flat", "steps"], "label": "terrain"},
             {"path": ["/disturbances/0/x/symmetric", "/disturbances/0/y/symmetric"],
              "values": [0.5, 1.0], "label": ""}],
    "random": {"count": 3, "seed": 9, "params": [
      {"path": "/randomization/friction", "uniform": [0.2, 2.5], "label": "mu"},
      {"path": "/disturbances/0/kind", "choice": ["set_velocity", "force"], "label": ""}]}})");
  ExpectRoundTrip<GridAxis>(R"({"path": "/seed", "values": [1, 2], "label": "s"})");
  ExpectRoundTrip<RandomSweep>(
      R"({"count": 2, "seed": 1, "params": [{"path": "/seed", "choice": [3], "label": ""}]})");
  ExpectRoundTrip<RandomParam>(R"({"path": "/duration_s", "uniform": [1.0, 2.0], "label": "t"})");
}

// A scenario with every field away from its default.
ScenarioSpec Sample() {
  const Json sections = Json::parse(R"({"terrain": {"kind": "stairs", "size_m": 6.0,
    "horizontal_scale_m": 0.05, "vertical_scale_m": 0.004, "border_m": 5.0,
    "wall_slope_threshold": 0.1,
    "uneven": {"min_height_m": -0.02, "max_height_m": 0.03, "step_m": 0.01, "downsampled_scale_m": 0.4},
    "steps": {"max_height_m": 0.03, "min_size_m": 0.5, "max_size_m": 1.5, "num_rects": 10,
              "platform_size_m": 2.0, "quantize": false},
    "ramp": {"slope_deg": 20.0, "run_up_m": 1.5, "incline_length_m": 0.8, "top_length_m": 0.6,
             "down": false},
    "stairs": {"run_up_m": 1.0, "step_width_m": 0.25, "step_height_m": 0.04, "num_steps": 3,
               "landing_m": 0.8, "down": true, "symmetric": false}}})");
  ScenarioSpec s;
  s.name = "sample";
  s.description = "every field set";
  s.robots = {{"solo9", {"fixed", "free"}}};
  s.gaits = {"trot", "leap"};
  s.policy = {"onnx", "p.onnx", 3.0, 0.2, Json{{"obs_clip", 100}}, true};
  s.policies = {{"solo9", "leap", {"replay", "r.json", 1.0, 0.1, Json{{"k", 1}}}}};
  s.terrain = FromJson<sim::TerrainSpec>(sections["terrain"]);
  s.commands.kind = episode::CommandKind::kWaypoints;
  s.commands.vx_m_s = 0.3;
  s.commands.yaw_rate_rad_s = 0.1;
  s.commands.schedule = {{1.0, 0.2, 0.1}, {2.0, 0.4, -0.1}};
  s.commands.waypoints = {{{1.0, 0.0}, {1.0, 1.0}}, 0.4, 0.6, 2.0, 0.3, true};
  s.commands.heading = {1.2, 0.7, 0.8};
  s.disturbances = {{sim::PushKind::kForce, 1.0, Distribution::Uniform(10, 15),
                     Distribution::Uniform(-5, 5), Distribution::Constant(2), 0.2}};
  s.randomization.preset = RandomizationPreset::kPaperTableI;
  s.randomization.values = sim::RandomizationSpec::PaperTableI();
  s.randomization.values.friction = Distribution::Constant(0.8);
  s.randomization.values.restitution = Distribution::Uniform(0, 0.1);
  s.randomization.values.spawn_yaw_rad = Distribution::Uniform(-0.1, 0.1);
  s.termination = {false, "base_and_upper_legs", 2.0, 0.1, 0.5, 0.6, 20.0, 100.0};
  s.duration_s = 20;
  s.physics_hz = 2000;
  s.control_hz = 100;
  s.spawn_clearance_m = 0.01;
  s.solver_iterations = 20;
  s.episodes = 3;
  s.repeats = 2;
  s.seed = 42;
  s.metrics = {2.0, 0.05, ""};
  s.outputs.formats = {"latex", "junit"};
  s.outputs.group_by = {GroupKey::kGait};
  s.outputs.summary_metrics = {"turning_radius_m"};
  s.outputs.paper_table = {"II", "uneven ground"};
  s.outputs.table_note = "one terrain";
  s.render = {"top", 320, 240, 25, "checker"};
  SweepSpec sweep;
  sweep.grid = std::vector<GridAxis>{{{"/terrain/kind"}, {"flat", "steps"}, "terrain"}};
  sweep.random = RandomSweep{3,
                             9,
                             {{{"/a", "/b"}, std::array<double, 2>{0.1, 0.2}, {}, "push"},
                              {{"/k"}, {}, std::vector<Json>{"x", "y"}, ""}}};
  s.sweep = sweep;
  return s;
}

// Every leaf (scalars, empty arrays and objects) by JSON pointer.
void Flatten(const Json& v, const std::string& ptr, std::map<std::string, Json>* out) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [key, child] : v.items()) Flatten(child, ptr + PointerOf({key}), out);
  } else if (v.is_array() && !v.empty()) {
    for (size_t i = 0; i < v.size(); ++i) Flatten(v[i], ptr + "/" + std::to_string(i), out);
  } else {
    (*out)[ptr] = v;
  }
}

TEST(ScenarioJsonTest, SampleSetsEveryFieldAwayFromItsDefault) {
  std::map<std::string, Json> defaults, sample;
  Flatten(ToJson(ScenarioSpec{}), "", &defaults);
  Flatten(ToJson(Sample()), "", &sample);
  for (const auto& [ptr, value] : defaults) {
    const auto it = sample.find(ptr);
    EXPECT_TRUE(it == sample.end() || it->second != value) << ptr << " is still " << value;
  }
}

TEST(ScenarioJsonTest, StructToJsonToStructKeepsEveryField) {
  // with every field away from its default, a field FromJson dropped would show here
  const ScenarioSpec sample = Sample();
  const ScenarioSpec back = FromJson<ScenarioSpec>(ToJson(sample));
  EXPECT_EQ(ToJson(back), ToJson(sample));
  EXPECT_EQ(back.commands.waypoints.points_m[1], Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(back.disturbances[0].interval_s.kind, Distribution::Kind::kUniform);
  EXPECT_EQ(back.sweep->random->params[0].paths, (std::vector<std::string>{"/a", "/b"}));
  EXPECT_EQ((*back.sweep->random->params[0].uniform)[1], 0.2);
  EXPECT_EQ(back.seed, 42u);
}

TEST(ScenarioJsonTest, WholeScenarioRoundTripsFromJson) {
  const Json json = ToJson(Sample());
  EXPECT_EQ(ToJson(FromJson<ScenarioSpec>(json)), json);
}

TEST(ScenarioJsonTest, DistributionShorthands) {
  const auto read = [](const char* text) { return FromJson<Distribution>(Json::parse(text)); };
  EXPECT_EQ(ToJson(read("2.5")), Json(2.5));
  EXPECT_EQ(ToJson(read(R"({"constant": 2.5})")), Json(2.5));
  const Distribution sym = read(R"({"symmetric": 0.5})");
  EXPECT_EQ(sym.kind, Distribution::Kind::kUniform);
  EXPECT_EQ(sym.lo, -0.5);
  EXPECT_EQ(sym.hi, 0.5);
  EXPECT_EQ(ToJson(sym), Json::parse(R"({"uniform": [-0.5, 0.5]})"));
  EXPECT_THROW(read(R"({"uniform": [1, 0]})"), std::invalid_argument);
  EXPECT_THROW(read(R"({"normal": [0, 1]})"), std::invalid_argument);
}

TEST(ScenarioJsonTest, PresetFillsFieldsWhateverTheKeyOrder) {
  const auto a = FromJson<RandomizationSection>(
      Json::parse(R"({"friction": 0.5, "preset": "paper_table_i"})"));
  EXPECT_EQ(a.values.friction.lo, 0.5);
  EXPECT_EQ(a.values.added_base_mass_kg.hi, 1.5);  // from the preset
  const auto none = FromJson<RandomizationSection>(Json::parse(R"({"preset": "none"})"));
  EXPECT_EQ(ToJson(none), ToJson(RandomizationSection{}));
}

TEST(ScenarioJsonTest, MissingKeysKeepDefaults) {
  const auto terrain = FromJson<sim::TerrainSpec>(Json::parse(R"({"kind": "ramp"})"));
  EXPECT_EQ(terrain.kind, sim::TerrainKind::kRamp);
  EXPECT_EQ(terrain.size_m, sim::TerrainSpec{}.size_m);
  EXPECT_EQ(terrain.ramp.slope_deg, 25.0);
}

TEST(ScenarioJsonTest, PoliciesInheritFromPolicy) {
  const ScenarioSpec spec = FromJson<ScenarioSpec>(Json::parse(R"({
    "name": "p", "robots": [{"robot": "solo9"}],
    "policy": {"backend": "onnx", "file": "a.onnx", "params": {"clip": 1}},
    "policies": [{"robot": "solo9", "file": "b.onnx"}]})"));
  ASSERT_EQ(spec.policies.size(), 1u);
  EXPECT_EQ(spec.policies[0].policy.backend, "onnx");
  EXPECT_EQ(spec.policies[0].policy.file, "b.onnx");
  EXPECT_EQ(spec.policies[0].policy.params, Json::parse(R"({"clip": 1})"));
  EXPECT_EQ(spec.policies[0].gait, "");
}

TEST(ScenarioJsonTest, SweepPathsAreNormalized) {
  const auto axis = FromJson<GridAxis>(
      Json::parse(R"({"path": ["terrain.steps.max_height_m", "/seed"], "values": [1]})"));
  EXPECT_EQ(axis.paths, (std::vector<std::string>{"/terrain/steps/max_height_m", "/seed"}));
  EXPECT_EQ(ToJson(axis)["path"], Json::parse(R"(["/terrain/steps/max_height_m", "/seed"])"));
}

TEST(ScenarioJsonTest, FromJsonIsStrict) {
  const auto message = [](const char* text) {
    try {
      FromJson<ScenarioSpec>(Json::parse(text));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"terrain": {"knd": 1}})"),
            "/terrain/knd: expected one of the keys kind, size_m, horizontal_scale_m, "
            "vertical_scale_m, border_m, wall_slope_threshold, uneven, steps, ramp, stairs, got "
            "unknown key \"knd\"");
  EXPECT_EQ(message(R"({"terrain": {"kind": "grass"}})"),
            "/terrain/kind: expected one of \"flat\", \"uneven\", \"steps\", \"ramp\", "
            "\"stairs\", got \"grass\"");
  EXPECT_EQ(message(R"({"episodes": 1.5})"), "/episodes: expected integer, got 1.5");
  EXPECT_EQ(message(R"({"extends": "a.json"})"),
            "/extends: expected one of the keys name, description, robots, gaits, policy, "
            "policies, terrain, commands, disturbances, randomization, termination, duration_s, "
            "physics_hz, control_hz, spawn_clearance_m, solver_iterations, episodes, repeats, "
            "seed, metrics, outputs, render, sweep, got unknown key \"extends\"");
}

TEST(ScenarioJsonTest, Pointers) {
  EXPECT_EQ(NormalizePointer("terrain.steps.max_height_m"), "/terrain/steps/max_height_m");
  EXPECT_EQ(NormalizePointer("disturbances.0.x"), "/disturbances/0/x");
  EXPECT_EQ(NormalizePointer("/a~1b/c~0"), "/a~1b/c~0");
  EXPECT_EQ(NormalizePointer("/a~2"), "");
  EXPECT_EQ(NormalizePointer("a..b"), "");
  EXPECT_EQ(NormalizePointer(""), "");
  EXPECT_EQ(PointerTokens("/a~1b/c~0"), (std::vector<std::string>{"a/b", "c~"}));
  EXPECT_EQ(PointerOf({"a/b", "c~"}), "/a~1b/c~0");
  Json doc = Json::parse(R"({"randomization": {"friction": 1.0}})");
  SetAtPointer(&doc, "/randomization/friction/uniform", Json::parse("[0.5, 1.0]"));
  SetAtPointer(&doc, "/terrain/steps/max_height_m", 0.03);
  EXPECT_EQ(doc, Json::parse(R"({"randomization": {"friction": {"uniform": [0.5, 1.0]}},
                                 "terrain": {"steps": {"max_height_m": 0.03}}})"));
}

TEST(ScenarioJsonTest, EnumNamesAreInEnumOrder) {
  EXPECT_EQ(RandomizationPresetNames(), (std::vector<std::string>{"none", "paper_table_i"}));
  EXPECT_EQ(GroupKeyNames().at(static_cast<size_t>(GroupKey::kCondition)), "condition");
}

}  // namespace
}  // namespace solobench::scenario

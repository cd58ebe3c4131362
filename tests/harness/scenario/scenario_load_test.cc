// LoadScenario: one pinned message per kind of error, all errors at once in file order,
// extends, --set, and what a loaded scenario resolves to.
#include "harness/scenario/scenario_load.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;
using Lines = std::vector<std::string>;

constexpr const char* kMinimal = R"({"name": "t", "robots": [{"robot": "solo8"}]})";

class LoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("solobench_load_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    options_.robots_dir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
  }

  // The error lines of `name`, with this test's folder left out of file names.
  Lines Errors(const std::string& name, const std::string& text, Lines sets = {}) {
    if (!text.empty()) Write(name, text);
    options_.sets = sets;
    Lines lines = CheckScenarioFile(dir_ / name, options_);
    const std::string prefix = dir_.string() + "/";
    for (auto& line : lines) {
      for (size_t at = line.find(prefix); at != std::string::npos; at = line.find(prefix))
        line.erase(at, prefix.size());
    }
    return lines;
  }

  LoadedScenario Load(const std::string& name, const std::string& text, Lines sets = {}) {
    Write(name, text);
    options_.sets = sets;
    return LoadScenario(dir_ / name, options_);
  }

  fs::path dir_;
  LoadOptions options_;
};

TEST_F(LoadTest, MinimalScenarioLoadsWithDefaults) {
  const LoadedScenario loaded = Load("s.json", kMinimal);
  EXPECT_EQ(loaded.spec.name, "t");
  EXPECT_EQ(loaded.spec.robots[0].variants, Lines{"default"});
  EXPECT_EQ(loaded.spec.gaits, Lines{"none"});
  EXPECT_EQ(loaded.chain, std::vector<fs::path>{dir_ / "s.json"});
}

TEST_F(LoadTest, UnknownKey) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}],
                                 "terrain": {"kind": "flat", "hieght_m": 1}})"),
            Lines{"s.json: /terrain/hieght_m: expected one of the keys kind, size_m, "
                  "horizontal_scale_m, vertical_scale_m, border_m, wall_slope_threshold, uneven, "
                  "steps, ramp, stairs, got unknown key \"hieght_m\""});
}

TEST_F(LoadTest, MissingRequiredKey) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t"})"),
            Lines{"s.json: /robots: expected a non-empty array of {\"robot\": NAME, \"variants\": "
                  "[...]}, got missing key"});
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"variants": ["default"]}]})"),
            Lines{"s.json: /robots/0/robot: expected a robot name, got missing key"});
}

TEST_F(LoadTest, AFileOverOneMebibyteIsRefusedBeforeItIsParsed) {
  const std::string junk(1u << 20, ' ');
  EXPECT_EQ(Errors("big.json", R"({"name": "b", "robots": [{"robot": "solo8"}]})" + junk),
            (Lines{"big.json: expected a readable scenario file, got a file of 1048621 bytes (at "
                   "most 1048576 are read)"}));
}

TEST_F(LoadTest, WrongType) {
  EXPECT_EQ(
      Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}], "duration_s": "15"})"),
      Lines{"s.json: /duration_s: expected number in (0, 3600], got \"15\""});
  EXPECT_EQ(
      Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}], "physics_hz": 1000.0})"),
      Lines{"s.json: /physics_hz: expected integer in [200, 100000], got 1000.0"});
}

TEST_F(LoadTest, OutOfRange) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}], "episodes": 0})"),
            Lines{"s.json: /episodes: expected integer in [1, 1000000], got 0"});
}

TEST_F(LoadTest, UnknownEnumListsTheAllowedValues) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}],
                                 "terrain": {"kind": "grass"}})"),
            Lines{"s.json: /terrain/kind: expected one of \"flat\", \"uneven\", \"steps\", "
                  "\"ramp\", \"stairs\", got \"grass\""});
}

TEST_F(LoadTest, ExtendsCycle) {
  Write("b.json", R"({"extends": "a.json", "name": "b"})");
  EXPECT_EQ(Errors("a.json", R"({"extends": "b.json", "name": "a"})"),
            Lines{"b.json: /extends: expected a file not already in the extends chain, got "
                  "\"a.json\" (a.json -> b.json -> a.json)"});
}

TEST_F(LoadTest, ExtendsMissingFile) {
  EXPECT_EQ(Errors("a.json", R"({"extends": "sub/none.json", "name": "a"})"),
            Lines{"a.json: /extends: expected a readable scenario file, got \"sub/none.json\" "
                  "(no file sub/none.json)"});
}

TEST_F(LoadTest, ExtendsMergesObjectsAndReplacesArrays) {
  Write("base/base.json", R"({"name": "base", "robots": [{"robot": "solo8"}, {"robot": "solo9"}],
    "terrain": {"kind": "uneven", "uneven": {"min_height_m": -0.02, "max_height_m": 0.02}},
    "duration_s": 10, "policy": {"backend": "onnx", "file": "nets/{robot}.onnx"}})");
  Write("mid.json", R"({"extends": "base/base.json", "name": "mid",
    "terrain": {"uneven": {"max_height_m": 0.03}}})");
  const LoadedScenario loaded = Load("child.json", R"({"extends": "mid.json", "name": "child",
    "robots": [{"robot": "solo12"}]})");
  EXPECT_EQ(loaded.spec.name, "child");
  ASSERT_EQ(loaded.spec.robots.size(), 1u);  // arrays replace
  EXPECT_EQ(loaded.spec.robots[0].robot, "solo12");
  EXPECT_EQ(loaded.spec.terrain.kind, sim::TerrainKind::kUneven);  // objects merge
  EXPECT_EQ(loaded.spec.terrain.uneven.min_height_m, -0.02);
  EXPECT_EQ(loaded.spec.terrain.uneven.max_height_m, 0.03);
  EXPECT_EQ(loaded.spec.duration_s, 10);
  EXPECT_FALSE(loaded.document.contains("extends"));
  EXPECT_EQ(loaded.chain.size(), 3u);
  // a relative policy file belongs to the file that wrote it
  EXPECT_EQ(PolicyFor(loaded.spec, "solo12", "none").file,
            (fs::absolute(dir_) / "base/nets/solo12.onnx").string());
}

TEST_F(LoadTest, ErrorsNameTheFileThatWroteTheValue) {
  Write("base.json", R"({"name": "base", "robots": [{"robot": "solo8"}], "repeats": 0,
                         "seed": -1})");
  EXPECT_EQ(Errors("child.json", R"({"extends": "base.json", "name": "child", "episodes": 0,
                                     "seed": 3})"),
            (Lines{"child.json: /episodes: expected integer in [1, 1000000], got 0",
                   "base.json: /repeats: expected integer in [1, 10000], got 0"}));
}

TEST_F(LoadTest, BadSetPath) {
  EXPECT_EQ(Errors("s.json", kMinimal, {"terrain.knd=steps"}),
            Lines{"--set terrain.knd=steps: /terrain/knd: expected one of the keys kind, size_m, "
                  "horizontal_scale_m, vertical_scale_m, border_m, wall_slope_threshold, uneven, "
                  "steps, ramp, stairs, got unknown key \"knd\""});
  EXPECT_EQ(Errors("s.json", kMinimal, {"robots.1.robot=solo9"}),
            Lines{"--set robots.1.robot=solo9: /robots/1: expected an index below 1 (the array's "
                  "length), got \"1\""});
  EXPECT_EQ(Errors("s.json", kMinimal, {"robots.00.robot=solo9"}),
            Lines{"--set robots.00.robot=solo9: /robots/00: expected an index below 1 (the "
                  "array's length), got \"00\""});
  EXPECT_EQ(Errors("s.json", kMinimal, {"disturbances.0.x=1"}),
            Lines{"--set disturbances.0.x=1: /disturbances: expected an array to index into, got "
                  "missing key"});
  EXPECT_EQ(Errors("s.json", kMinimal, {"terrain.kind"}),
            Lines{"--set terrain.kind: expected PATH=VALUE, got \"terrain.kind\""});
  EXPECT_EQ(Errors("s.json", kMinimal, {"a..b=1"}),
            Lines{"--set a..b=1: expected a JSON pointer or dotted path before '=', got \"a..b\""});
}

TEST_F(LoadTest, SetValuesAreJsonElseStrings) {
  const LoadedScenario loaded =
      Load("s.json", kMinimal,
           {"terrain.kind=steps", "/terrain/steps/max_height_m=0.029", "gaits=[\"trot\",\"leap\"]",
            "randomization.friction.uniform=[0.5,1.5]", "name=renamed", "seed=7"});
  EXPECT_EQ(loaded.spec.terrain.kind, sim::TerrainKind::kSteps);
  EXPECT_EQ(loaded.spec.terrain.steps.max_height_m, 0.029);
  EXPECT_EQ(loaded.spec.gaits, (Lines{"trot", "leap"}));
  EXPECT_EQ(loaded.spec.randomization.values.friction.hi, 1.5);
  EXPECT_EQ(loaded.spec.name, "renamed");
  EXPECT_EQ(loaded.spec.seed, 7u);
}

TEST_F(LoadTest, SetValueErrorsNameTheOverride) {
  EXPECT_EQ(Errors("s.json", kMinimal, {"duration_s=-1", "terrain.kind=grass"}),
            (Lines{"--set duration_s=-1: /duration_s: expected number in (0, 3600], got -1",
                   "--set terrain.kind=grass: /terrain/kind: expected one of \"flat\", "
                   "\"uneven\", \"steps\", \"ramp\", \"stairs\", got \"grass\""}));
}

TEST_F(LoadTest, ControlHzMustDividePhysicsHz) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}],
                                 "physics_hz": 1000, "control_hz": 300})"),
            Lines{"s.json: /control_hz: expected a divisor of physics_hz (1000), got 300"});
}

TEST_F(LoadTest, UnknownRobot) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo7"}]})"),
            Lines{"s.json: /robots/0/robot: expected one of the robots \"solo12\", \"solo8\", "
                  "\"solo9\", got \"solo7\""});
}

TEST_F(LoadTest, UnknownVariant) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8", "variants": ["fixed"]},
                                                          {"robot": "solo9", "variants": ["free", "loose"]}]})"),
            (Lines{"s.json: /robots/0/variants/0: expected one of the variants of solo8: "
                   "\"default\", got \"fixed\"",
                   "s.json: /robots/1/variants/1: expected one of the variants of solo9: "
                   "\"default\", \"fixed\", \"free\", got \"loose\""}));
}

TEST_F(LoadTest, SeveralErrorsAtOnceInFileOrder) {
  // missing keys come after the members of their object; the rest in the order written
  EXPECT_EQ(Errors("s.json", R"({
    "robots": [{"robot": "solo8", "variants": ["default"], "colour": "red"}],
    "terrain": {"kind": "grass", "size_m": -8},
    "duration_s": "long",
    "physics_hz": 1000,
    "control_hz": 300,
    "randomization": {"friction": {"uniform": [2.5, 0.2]}, "preset": "table_1"}
  })"),
            (Lines{"s.json: /robots/0/colour: expected one of the keys robot, variants, got "
                   "unknown key \"colour\"",
                   "s.json: /terrain/kind: expected one of \"flat\", \"uneven\", \"steps\", "
                   "\"ramp\", \"stairs\", got \"grass\"",
                   "s.json: /terrain/size_m: expected number in (0, 1000], got -8",
                   "s.json: /duration_s: expected number in (0, 3600], got \"long\"",
                   "s.json: /control_hz: expected a divisor of physics_hz (1000), got 300",
                   "s.json: /randomization/friction/uniform: expected [lo, hi] with lo <= hi, got "
                   "[2.5,0.2]",
                   "s.json: /randomization/preset: expected one of \"none\", \"paper_table_i\", "
                   "got \"table_1\"",
                   "s.json: /name: expected a name of letters, digits, '_', '.' and '-', got "
                   "missing key"}));
}

TEST_F(LoadTest, FileLevelErrors) {
  EXPECT_EQ(Errors("none.json", ""),
            Lines{"none.json: expected a readable scenario file, got no such file"});
  EXPECT_EQ(Errors("s.json", "[1, 2]"),
            Lines{"s.json: expected an object at the top level, got [1,2]"});
  EXPECT_EQ(Errors("s.json", R"({"name": "t",})"),
            Lines{"s.json: expected valid JSON, got parse error at line 1, column 14: syntax "
                  "error while parsing object key - unexpected '}'; expected string literal"});
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}], "name": "u"})"),
            Lines{"s.json: /name: expected each key once per object, got a duplicate key"});
}

TEST_F(LoadTest, LoadScenarioThrowsEveryLine) {
  Write("s.json", R"({"name": "t", "robots": [{"robot": "solo7"}], "episodes": 0})");
  try {
    LoadScenario(dir_ / "s.json", options_);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.lines().size(), 2u);
    EXPECT_NE(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST_F(LoadTest, PoliciesAreChosenPerRobotAndGait) {
  const ScenarioSpec spec = Load("s.json", R"({"name": "t",
    "robots": [{"robot": "solo8"}, {"robot": "solo9"}], "gaits": ["trot", "leap"],
    "policy": {"backend": "onnx", "file": "/nets/{robot}_{gait}.onnx"},
    "policies": [{"robot": "solo9", "gait": "leap", "backend": "replay", "file": "/rec.json"},
                 {"gait": "leap", "kp_Nm_per_rad": 4}]})")
                                .spec;
  EXPECT_EQ(PolicyFor(spec, "solo8", "trot").file, "/nets/solo8_trot.onnx");
  EXPECT_EQ(PolicyFor(spec, "solo9", "leap").backend, "replay");
  const episode::PolicySpec solo8_leap = PolicyFor(spec, "solo8", "leap");
  EXPECT_EQ(solo8_leap.backend, "onnx");  // inherited from policy
  EXPECT_EQ(solo8_leap.kp_Nm_per_rad, 4);
  EXPECT_EQ(solo8_leap.file, "/nets/solo8_leap.onnx");
}

TEST_F(LoadTest, PolicyEntriesNameTheScenariosRobotsAndGaits) {
  EXPECT_EQ(Errors("s.json", R"({"name": "t", "robots": [{"robot": "solo8"}], "gaits": ["trot"],
                                 "policies": [{"robot": "solo12", "gait": "pace"}]})"),
            (Lines{"s.json: /policies/0/robot: expected one of the scenario's robots \"solo8\" or "
                   "\"\" (any), got \"solo12\"",
                   "s.json: /policies/0/gait: expected one of the scenario's gaits \"trot\" or "
                   "\"\" (any), got \"pace\""}));
}

TEST_F(LoadTest, SimulationSpecFollowsTheRates) {
  const ScenarioSpec spec = Load("s.json", R"({"name": "t", "robots": [{"robot": "solo9"}],
    "physics_hz": 2000, "control_hz": 100, "solver_iterations": 30,
    "disturbances": [{"kind": "force", "x": {"symmetric": 3}}],
    "randomization": {"preset": "paper_table_i"}})")
                                .spec;
  const sim::SimulationSpec sim = SimulationSpecFor(spec, "free");
  EXPECT_DOUBLE_EQ(sim.physics_dt_s, 0.0005);
  EXPECT_EQ(sim.decimation, 20);
  EXPECT_EQ(sim.variant, "free");
  EXPECT_EQ(sim.solver_iterations, 30);
  ASSERT_EQ(sim.pushes.size(), 1u);
  EXPECT_EQ(sim.pushes[0].kind, sim::PushKind::kForce);
  EXPECT_EQ(sim.pushes[0].x.lo, -3);
  EXPECT_EQ(sim.randomization.friction.hi, 2.5);
}

}  // namespace
}  // namespace solobench::scenario

// ScenarioSpec: what a scenario file declares, as plain structs with in-class defaults.
//
// Sections reuse the specs of the layers they configure (sim::TerrainSpec, sim::PushSpec,
// episode::CommandSpec, ...) instead of mirroring them, so a field added there is one visitor
// line away from the file format (scenario_json.cc) and cannot be mapped wrongly in between.
// The file format, key by key, is scenarios/schema/scenario.schema.json; loading, `extends`,
// `--set` and validation are scenario_load.h; sweeps are sweep.h.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/episode/commands.h"
#include "harness/episode/policy.h"
#include "harness/sim/disturbance.h"
#include "harness/sim/randomization.h"
#include "harness/sim/termination.h"
#include "harness/sim/terrain.h"
#include "metrics/metric.h"

namespace solobench::scenario {

// One robot and the variants of it to run (robots/<robot>/robot.json names them).
struct RobotEntry {
  std::string robot;                                // folder under robots/ ("solo9")
  std::vector<std::string> variants = {"default"};  // run each of them
};

// A policy for some robots and gaits. Keys an entry leaves out come from the scenario's
// `policy` (the file format merges them before mapping), so `policy` holds what they share.
struct PolicyOverride {
  std::string robot;  // "" matches every robot
  std::string gait;   // "" matches every gait
  episode::PolicySpec policy;
};

// Named starting points for the randomization fields; fields given in the file override them.
enum class RandomizationPreset { kNone, kPaperTableI };
const std::vector<std::string>& RandomizationPresetNames();  // "none", "paper_table_i"

struct RandomizationSection {
  RandomizationPreset preset = RandomizationPreset::kNone;
  sim::RandomizationSpec values;  // the preset's values with the file's fields applied
};
// The values a preset stands for (kNone: sim::RandomizationSpec{}).
sim::RandomizationSpec PresetValues(RandomizationPreset preset);

// What a results table groups episodes by (the rest is averaged over).
enum class GroupKey { kRobot, kVariant, kGait, kCondition };
const std::vector<std::string>& GroupKeyNames();  // "robot", "variant", "gait", "condition"

// Which of the paper's tables a scenario's groups fill (paper_tables.tex, beside the published
// numbers): "II" (survival by terrain, gait and robot; `terrain` names this file's column) or
// "III" (survival under pushes); "" for none.
struct PaperTable {
  std::string table;
  std::string terrain;
};

struct OutputSpec {
  // Names as the schema allows (reports/formats.h: md, csv, json, latex, html, junit).
  std::vector<std::string> formats = {"md", "csv", "json"};
  std::vector<GroupKey> group_by = {GroupKey::kRobot, GroupKey::kVariant, GroupKey::kGait,
                                    GroupKey::kCondition};
  // The metrics of the table printed after a run, catalogue names; the files hold them all.
  std::vector<std::string> summary_metrics = {"forward_speed_error_m_s", "yaw_rate_error_rad_s"};
  PaperTable paper_table;
  // A sentence the reports print under this scenario's tables (what a reader must know to
  // read them right); empty: none.
  std::string table_note;
};

// One axis of a grid sweep: each value is written at every path (paths move together, so
// "push x and y at 0.5" is one axis, not a product of two).
struct GridAxis {
  std::vector<std::string> paths;              // JSON pointers into the scenario document
  std::vector<nlohmann::ordered_json> values;  // at least one
  std::string label;                           // label name; "" means the last path token
};

// One randomly drawn parameter: exactly one of uniform and choice is set.
struct RandomParam {
  std::vector<std::string> paths;                             // JSON pointers, set together
  std::optional<std::array<double, 2>> uniform;               // [lo, hi)
  std::optional<std::vector<nlohmann::ordered_json>> choice;  // one of these, equally likely
  std::string label;                                          // "" means the last path token
};

struct RandomSweep {
  int count = 1;      // samples
  uint64_t seed = 0;  // sample i draws from Rng(DeriveSeed({seed, i}))
  std::vector<RandomParam> params;
};

// Conditions to run: the grid's cartesian product, each point with every random sample.
struct SweepSpec {
  std::optional<std::vector<GridAxis>> grid;
  std::optional<RandomSweep> random;
};

// How `solobench render` and `run --render` draw this scenario's episodes; options given on
// the command line override these.
struct RenderSection {
  std::string camera = "follow";  // follow, fixed, top
  int width = 640;                // pixels of one picture
  int height = 480;
  double fps = 30;                         // video frame rate
  std::string terrain_shading = "height";  // height, checker
};

struct ScenarioSpec {
  std::string name;                           // identifies results; [A-Za-z0-9_.-]
  std::string description;                    // what it reproduces and which choices it makes
  std::vector<RobotEntry> robots;             // at least one
  std::vector<std::string> gaits = {"none"};  // labels; a policy is chosen per robot and gait
  episode::PolicySpec policy;                 // for every robot and gait without an override
  std::vector<PolicyOverride> policies;       // first match wins
  sim::TerrainSpec terrain;
  episode::CommandSpec commands;
  std::vector<sim::PushSpec> disturbances;
  RandomizationSection randomization;
  sim::TerminationSpec termination;
  double duration_s = 15.0;          // episode time limit (the paper's survival time)
  int physics_hz = 1000;             // physics steps per second
  int control_hz = 50;               // policy steps per second; divides physics_hz
  double spawn_clearance_m = 0.005;  // feet start this far above the ground below them
  int solver_iterations = 10;        // Bullet constraint solver iterations per step
  int episodes = 1;                  // episodes per repeat, per robot variant, gait, condition
  int repeats = 1;                   // repeats; reports give mean ± std over them
  uint64_t seed = 0;                 // episode seeds derive from it and the job index
  metrics::MetricOptions metrics;
  OutputSpec outputs;
  RenderSection render;
  std::optional<SweepSpec> sweep;  // absent: a single condition
};

}  // namespace solobench::scenario

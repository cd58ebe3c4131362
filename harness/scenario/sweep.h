// Sweeps: a scenario's conditions, each the scenario with some fields set.
//
//   grid    axes {path, values, label}; the cartesian product, first axis slowest. A path
//           may be a list: its fields take each value together (push x and y at ±0.5).
//   random  {count, seed, params: [{path, uniform: [lo, hi]} | {path, choice: [...]}]};
//           sample i draws its parameters in order from Rng(DeriveSeed({seed, i})), one draw
//           each, so a sample does not depend on count or on the grid.
// With both, every random sample runs at every grid point. Paths address number, boolean or
// enum fields of the scenario document as written (after extends and --set), by JSON pointer
// or dotted path; `uniform` only number (not integer) fields.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/scenario/scenario_load.h"
#include "harness/scenario/scenario_spec.h"
#include "harness/scenario/schema_check.h"

namespace solobench::scenario {

// One point of a sweep, before it is applied.
struct SweepPoint {
  // "push=0.5", "step=0.0275 friction=0.2", "#3 push=0.8123 kind=add_velocity" (random
  // samples: their index, then 4 significant digits); "" without a sweep.
  std::string label;
  // Canonical overrides, pointer -> value in axis and parameter order:
  // {"/disturbances/0/x/symmetric": 0.5, "/disturbances/0/y/symmetric": 0.5}.
  nlohmann::ordered_json overrides = nlohmann::ordered_json::object();
};

// A condition to run: the fully resolved spec at one sweep point.
struct Condition {
  int index = 0;  // in SweepPoints order
  std::string label;
  nlohmann::ordered_json overrides = nlohmann::ordered_json::object();
  ScenarioSpec spec;  // the document with the overrides set, mapped; spec.sweep is empty
};

// Every point: grid points, each with every random sample; one empty point without a sweep.
std::vector<SweepPoint> SweepPoints(const std::optional<SweepSpec>& sweep);

// One Condition per point of the document's sweep. Throws ScenarioError with a line per
// problem ("condition push=0.5: /pointer: expected ..., got ...") when a point is invalid.
// LoadScenario has checked every value alone, so only combinations can fail here.
std::vector<Condition> ExpandSweep(const nlohmann::ordered_json& document,
                                   const std::filesystem::path& robots_dir);
// The same for a loaded file, its lines prefixed with the file ("FILE: condition ...").
std::vector<Condition> ExpandSweep(const LoadedScenario& scenario);

// The loader's check of a document's sweep, after CheckDocument put the document's own issues
// in `issues`: each path names a number, boolean or enum field (array elements on the way must
// exist), and each value on its own (each uniform bound, each choice) adds no issue to the
// document. Issues about a value are placed at the value and end with where it landed ("got -1
// at /terrain/steps/max_height_m"). Malformed sweep entries are left to the schema's issues.
void CheckSweep(const nlohmann::ordered_json& document, const std::filesystem::path& robots_dir,
                std::vector<Issue>* issues);

}  // namespace solobench::scenario

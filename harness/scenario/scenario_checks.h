// A merged scenario document -> ScenarioSpec: the schema, then the rules the schema cannot
// express, then the mapping. Used by the loader for the file and by sweeps for each point.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/scenario/scenario_spec.h"
#include "harness/scenario/schema_check.h"

namespace solobench::scenario {

// Appends every issue of `document` (which has no "extends" left) and returns the spec only
// when there are none. Beyond the schema:
//   - each robot is a folder under robots_dir with a robot.json, listed once, and each of its
//     variants is one that robot.json declares;
//   - control_hz divides physics_hz; metrics.steady_start_s is before duration_s;
//   - schedule segments start in strictly increasing order; kind "schedule" needs a segment
//     and kind "waypoints" a point;
//   - every "uniform": [lo, hi] has lo <= hi;
//   - `policies` entries name robots and gaits of the scenario;
//   - each random sweep parameter has exactly one of uniform and choice;
//   - the terrain is one sim::GenerateTerrain accepts (sim::ValidateTerrainSpec).
// Sweep paths and values are checked by CheckSweep (sweep.h), which needs a valid document.
std::optional<ScenarioSpec> CheckDocument(const nlohmann::ordered_json& document,
                                          const std::filesystem::path& robots_dir,
                                          std::vector<Issue>* issues);

}  // namespace solobench::scenario

// Loading a scenario file: read it, resolve `extends`, apply `--set` overrides, validate
// (JSON Schema, then the rules of scenario_checks.h, then the sweep's points), map.
//
// Every problem is collected, none is thrown alone. Each is one line
//   FILE: /json/pointer: expected ..., got ...
// naming the file that wrote the offending value (a file the scenario extends, or
// "--set PATH=VALUE" for an override), the loaded file's lines first, then those of the files
// it extends (nearest first), then the overrides', each in file order; a missing key is placed
// after the last member of the object that lacks it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/episode/policy.h"
#include "harness/scenario/scenario_spec.h"
#include "harness/sim/simulation.h"
#include "robots/robot_spec.h"

namespace solobench::scenario {

struct LoadOptions {
  // `--set` arguments "PATH=VALUE", applied in order after `extends`. PATH is a JSON pointer
  // ("/terrain/kind") or a dotted path ("terrain.kind", "disturbances.0.x"); it must name a
  // key the schema allows, and array indexes must exist. VALUE is parsed as JSON, else taken
  // as a string (terrain.kind=steps).
  std::vector<std::string> sets;
  std::filesystem::path robots_dir = robots::DefaultRobotsDir();
};

struct LoadedScenario {
  std::filesystem::path file;                // as given
  std::vector<std::filesystem::path> chain;  // file, then each file it extends, nearest first
  // The merged document with the overrides applied, `extends` removed and relative policy
  // files made absolute (against the folder of the file that wrote them; the working folder
  // for --set). Sweeps set their paths in it.
  nlohmann::ordered_json document;
  std::filesystem::path robots_dir;
  ScenarioSpec spec;
};

class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> lines);
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

// Throws ScenarioError with every line when anything is wrong.
LoadedScenario LoadScenario(const std::filesystem::path& file, const LoadOptions& options = {});

// The lines LoadScenario would throw; empty when the file loads.
std::vector<std::string> CheckScenarioFile(const std::filesystem::path& file,
                                           const LoadOptions& options = {});

// What one robot variant's episodes simulate: physics_dt_s = 1 / physics_hz, decimation =
// physics_hz / control_hz, the terrain, pushes, randomization and termination.
sim::SimulationSpec SimulationSpecFor(const ScenarioSpec& spec, const std::string& variant);

// The policy for `robot` and `gait`: the first `policies` entry that matches, else `policy`,
// with "{robot}" and "{gait}" in its file replaced.
episode::PolicySpec PolicyFor(const ScenarioSpec& spec, const std::string& robot,
                              const std::string& gait);

// The JSON pointer of the entry PolicyFor takes: "/policies/2", or "/policy".
std::string PolicyPointer(const ScenarioSpec& spec, const std::string& robot,
                          const std::string& gait);

}  // namespace solobench::scenario

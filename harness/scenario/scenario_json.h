// ScenarioSpec <-> JSON, both ways, through one field visitor per section.
//
// ToJson writes the canonical form: every field, defaults included, constants as bare numbers,
// uniform distributions as {"uniform": [lo, hi]}, a single sweep path as a string. FromJson
// reads that form and the shorthands the schema allows ({"constant": v}, {"symmetric": m},
// missing keys keep their defaults). It is strict on its own (unknown keys, wrong types and
// unknown enum names throw std::invalid_argument "POINTER: expected ..., got ..."), but it
// reports only the first problem: files go through LoadScenario, which reports them all.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/scenario/scenario_spec.h"

namespace solobench::scenario {

// Defined for ScenarioSpec and each section and item type in it: RobotEntry, PolicyOverride,
// episode::PolicySpec, sim::TerrainSpec (and UnevenSpec, StepsSpec, RampSpec, StairsSpec),
// episode::CommandSpec (CommandSegment, WaypointSpec), sim::PushSpec, sim::Distribution,
// RandomizationSection, sim::TerminationSpec, metrics::MetricOptions, OutputSpec, SweepSpec,
// GridAxis, RandomSweep and RandomParam.
template <class Section>
nlohmann::ordered_json ToJson(const Section& section);

template <class Section>
Section FromJson(const nlohmann::ordered_json& json);

// A whole scenario document. Before mapping, each `policies` entry is merged over the `policy`
// object, so keys it leaves out come from there; "$schema" is ignored ("extends" is an error:
// LoadScenario resolves it).
template <>
ScenarioSpec FromJson<ScenarioSpec>(const nlohmann::ordered_json& json);

// The "got" half of a message: scalars as JSON, short containers as JSON, long ones by size.
std::string DescribeValue(const nlohmann::ordered_json& value);

// "terrain.steps.max_height_m" or "/terrain/steps/max_height_m" -> "/terrain/steps/max_height_m";
// "" when the text is neither (empty, a bad "~" escape, an empty dotted segment).
std::string NormalizePointer(const std::string& path);
// Tokens of a JSON pointer, unescaped ("/a/b~1c" -> {"a", "b/c"}); the pointer must be valid.
std::vector<std::string> PointerTokens(const std::string& pointer);
// The pointer of `tokens`, escaped.
std::string PointerOf(const std::vector<std::string>& tokens);

// Whether a pointer token is an array index RFC 6901 allows ("0", "12"; not "01", "-1"), and
// small enough to be one.
bool IsArrayIndex(const std::string& token);

// Writes `value` at `pointer` (valid, non-empty), creating missing objects on the way and
// turning a scalar on the way into an object (a bare-number distribution getting "uniform").
void SetAtPointer(nlohmann::ordered_json* doc, const std::string& pointer,
                  const nlohmann::ordered_json& value);

}  // namespace solobench::scenario

// A regression baseline: what `solobench check` compares a run against. Per group of episodes
// (scenario, robot, variant, gait, condition), the survival count and, for each checked metric,
// the survivors' mean, sample std and count; per metric, the tolerance and significance of its
// check; and where the numbers came from (commit, date, command, each scenario's protocol hash).
//
// The file is plain JSON meant for review in a diff: its header pretty-printed, then one group
// per line, in the aggregate's natural order:
//   {"format": "solobench-baseline", "version": 1,
//    "provenance": {"commit": ..., "date": ..., "command": ..., "episodes_per_group": 24},
//    "scenarios": {"ci_regression": "<protocol hash>"},
//    "significance": 0.05,
//    "checks": {"survival": {"kind": "rate", "abs": 0.05}, ...},
//    "groups": [
//      {"group": "ci_regression solo9 default trot terrain=flat", "episodes": 24, "survived": 24,
//       "metrics": {"forward_speed_error_m_s": [0.061, 0.02, 24], ...},
//       "checks": {...}},       // optional: this group's own tolerances
//      ...]}
// A metric's triple is [mean, std, n]; a NaN is written as null.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "metrics/comparison.h"
#include "metrics/metric.h"
#include "reports/aggregate.h"

namespace solobench::reports {

// How one metric is checked. A rate (survival, gait_match: fractions of episodes) regresses
// when it falls by more than `abs` and a two-proportion test finds the difference; a continuous
// metric when it worsens (its direction, or either way for a metric with none) by more than
// max(abs, rel · |baseline|) and Welch's test finds it (with fewer than kMinValues values on a
// side there is no judging it: skipped). "Finds" is at the baseline's significance as a false
// discovery rate over every test of the run (Benjamini-Hochberg): when nothing changed, a
// suite of hundreds of group × metric tests raises a false alarm at most that often, and a
// change that moves many groups is found with more power than a per-test correction gives.
// The same changes the better way are reported as improvements.
struct MetricCheck {
  bool rate = false;
  double abs = 0, rel = 0;  // the metric's unit; rates: a fraction (0.05 = 5 points)
};
inline constexpr long kMinValues = 3;

// The checks `check` makes when a baseline names none: survival and gait_match as rates, the
// tracking errors, turning radius and cost of transport as continuous metrics. Each docs/check.md
// row gives the reason for its numbers.
const std::map<std::string, MetricCheck>& DefaultChecks();

struct BaselineGroup {
  std::string key;  // the group's label: its key values joined by spaces
  long episodes = 0, survived = 0;
  std::map<std::string, metrics::SampleSummary> metrics;
  std::map<std::string, MetricCheck> checks;  // this group's own, over the file's
};

struct Baseline {
  std::string commit, date, command;
  int episodes_per_group = 0;
  std::map<std::string, std::string> scenarios;  // name -> protocol hash
  double significance = 0.05;                    // false discovery rate over a run's tests
  std::map<std::string, MetricCheck> checks;     // metric -> check, for every group
  std::vector<BaselineGroup> groups;

  const BaselineGroup* Find(const std::string& key) const;
  // The check for `metric` in `group`: the group's, else the file's.
  const MetricCheck* CheckFor(const BaselineGroup& group, const std::string& metric) const;
};

// The label of an aggregate row: its key values joined by spaces ("ci_regression solo9 default
// trot terrain=flat").
std::string GroupLabel(const AggregateRow& row);

// A baseline from aggregated rows (grouped by scenario, robot, variant, gait, condition_label)
// with `checks` for every group.
Baseline BaselineFromRows(const std::vector<AggregateRow>& rows,
                          const std::map<std::string, MetricCheck>& checks);

// Reads a baseline file strictly (unknown keys, wrong types, a triple that is not [number or
// null, number or null, whole number >= 0]); throws std::runtime_error with every problem, one
// line each, "FILE: /pointer: expected ..., got ...".
Baseline LoadBaseline(const std::filesystem::path& file);
Baseline ParseBaseline(const std::string& text, const std::string& file);
// The file's text, in the layout above.
std::string BaselineText(const Baseline& baseline);

}  // namespace solobench::reports

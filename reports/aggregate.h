// Aggregation: EpisodeRecords grouped by any columns into AggregateRows, the one input every
// reporter formats (google/benchmark's "aggregates are records too").
//
// Survival follows the paper's Tables II and III: per repeat, survived episodes / episodes of
// that repeat; the row's survival is the mean ± sample std of those rates across repeats, in
// percent (the std is undefined, NaN, for one repeat). Its interval is Wilson's score interval
// over all the group's episodes pooled: every episode has its own seed, so the repeats are
// draws of the same rate. Failed episodes are never dropped: every status is counted, and an
// episode that ended in error counts as not survived.
//
// Metric intervals are percentile bootstraps drawn from SplitMix64, not std::random
// distributions, whose output differs between standard libraries: the same records give the
// same intervals on every machine. Each interval restarts the generator from the same seed, so
// one interval can be recomputed from its values alone, whatever else was aggregated.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "metrics/metric.h"
#include "metrics/record.h"

namespace solobench::reports {

inline constexpr uint64_t kDefaultBootstrapSeed = 0x5eedb0075eedb007ULL;
inline constexpr int kDefaultBootstrapResamples = 2000;

struct BootstrapOptions {
  int resamples = kDefaultBootstrapResamples;  // number of resampled means per interval
  uint64_t seed = kDefaultBootstrapSeed;       // generator seed, restarted for each interval
  double confidence = 0.95;                    // central interval: quantiles (1 ∓ c) / 2
};

struct AggregateOptions {
  // Record columns that define a group (see RecordColumn); empty: one group of all records.
  std::vector<std::string> group_by;
  // Metrics to summarise, in report order, with units for the reporters. Empty: every metric
  // name found in the records, sorted, with no unit.
  std::vector<metrics::MetricInfo> metrics;
  BootstrapOptions bootstrap;
};

struct Interval {
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};

// The aggregation rule: the metrics of a group are those of its survivors. An episode that fell
// contributes to survival and end_time_s only (its window ends at the fall, and a partial
// window of a falling robot is not the gait's: 9 fallen episodes once doubled a group's roll
// RMS); one that diverged or ended in error likewise, since its numbers came from a physics or
// a policy that had blown up. Every row is still stored and exported.
bool EntersMetricAggregates(core::EpisodeStatus status, const std::string& metric);

// The rules above in one paragraph, which every report states beside its tables.
extern const char* const kAggregationRule;

struct MetricSummary {
  metrics::MetricInfo info;  // name, unit, direction, as given in AggregateOptions
  int count = 0;             // values that entered the statistics (survivors, not NaN)
  int nan_count = 0;         // survivors' values that were NaN or missing, excluded
  int fell_count = 0;        // episodes that fell, excluded (EntersMetricAggregates)
  int broken_count = 0;      // episodes that diverged or ended in error, excluded
  // Linear scale: mean, sample std over episodes (NaN below two values), median, bootstrap
  // interval of the mean. Circular (phases, cycles): circular mean in [0, 1) and circular std,
  // no median, the interval of the circular mean around it (it may run past 0 or 1).
  // Categorical: counts only, every statistic NaN.
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std = std::numeric_limits<double>::quiet_NaN();
  double median = std::numeric_limits<double>::quiet_NaN();
  Interval mean_ci;
};

struct StatusCounts {
  int survived = 0;
  int fell = 0;
  int diverged = 0;
  int error = 0;
};

struct AggregateRow {
  // (column, value) for each group_by column, in group_by order.
  std::vector<std::pair<std::string, std::string>> keys;
  int episodes = 0;
  int repeats = 0;  // distinct repeat indices
  StatusCounts status;
  double survival_mean_pct = std::numeric_limits<double>::quiet_NaN();  // mean over repeats
  double survival_std_pct = std::numeric_limits<double>::quiet_NaN();   // sample std, repeats
  Interval survival_ci_pct;            // Wilson interval of the pooled episodes' survival rate
  std::vector<MetricSummary> metrics;  // in AggregateOptions order, same in every row
  BootstrapOptions bootstrap;          // the settings the intervals came from

  // The value of a group column; throws std::invalid_argument naming the columns it has.
  const std::string& Key(const std::string& column) const;
  bool HasKey(const std::string& column) const;
  const MetricSummary* FindMetric(const std::string& name) const;  // nullptr when absent
};

// One column of a record as text: job_hash, scenario, robot, variant, gait, policy, condition,
// condition_label, repeat, episode, seed, status, reason; "condition.KEY" reads KEY (dots walk
// nested objects) from the condition JSON, "" when absent. Throws std::invalid_argument for an
// unknown column, listing the valid ones.
std::string RecordColumn(const metrics::EpisodeRecord& record, const std::string& column);

// Groups records and summarises each group. Rows are sorted by their key values in natural
// order (NaturalLess), so the result does not depend on the order records arrive in.
std::vector<AggregateRow> GroupBy(const std::vector<metrics::EpisodeRecord>& records,
                                  const AggregateOptions& options);

// The group columns shared by rows from one GroupBy; throws std::invalid_argument when rows
// disagree, which means they came from different groupings.
std::vector<std::string> GroupColumns(const std::vector<AggregateRow>& rows);

// "by robot, variant"; "all episodes" for an empty grouping.
std::string DefaultTitle(const std::vector<AggregateRow>& rows);

// Order for labels that embed numbers: "solo8" < "solo12", "push=0.7" < "push=1.0",
// "2.75 cm" < "2.9 cm". A run of digits with an optional fraction compares by value.
bool NaturalLess(const std::string& a, const std::string& b);

// Percentile bootstrap interval of the mean of x (NaN values must already be removed).
// Empty x gives NaN bounds; throws std::invalid_argument for resamples < 1 or a confidence
// outside (0, 1).
Interval BootstrapMeanInterval(const std::vector<double>& x, const BootstrapOptions& options);
// The same for the circular mean of phases in cycles: the resampled means as offsets from the
// sample's circular mean, in (−0.5, 0.5], so an interval across 0 stays one interval.
Interval BootstrapCircularMeanInterval(const std::vector<double>& x,
                                       const BootstrapOptions& options);

}  // namespace solobench::reports

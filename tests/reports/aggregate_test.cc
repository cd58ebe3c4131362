#include "reports/aggregate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tests/reports/fixtures.h"

namespace solobench::reports {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

metrics::EpisodeRecord Episode(int repeat, int episode, const std::string& status) {
  metrics::EpisodeRecord r;
  r.scenario = "flat";
  r.robot = "solo9";
  r.repeat = repeat;
  r.episode = episode;
  r.status = *core::ParseStatus(status);
  return r;
}

// repeats of 10 episodes with the given survivors each
std::vector<metrics::EpisodeRecord> Repeats(const std::vector<int>& survivors, int per_repeat) {
  std::vector<metrics::EpisodeRecord> records;
  for (int rep = 0; rep < static_cast<int>(survivors.size()); ++rep)
    for (int e = 0; e < per_repeat; ++e)
      records.push_back(Episode(rep, e, e < survivors[rep] ? "survived" : "fell"));
  return records;
}

TEST(Aggregate, SurvivalIsMeanAndStdOverRepeats) {
  // 90 %, 80 %, 100 %: the paper's "90 ± 10 %"
  const auto rows = GroupBy(Repeats({9, 8, 10}, 10), {});
  ASSERT_EQ(rows.size(), 1u);
  const AggregateRow& row = rows[0];
  EXPECT_TRUE(row.keys.empty());
  EXPECT_EQ(row.episodes, 30);
  EXPECT_EQ(row.repeats, 3);
  EXPECT_DOUBLE_EQ(row.survival_mean_pct, 90.0);
  EXPECT_DOUBLE_EQ(row.survival_std_pct, 10.0);
  EXPECT_EQ(row.status.survived, 27);
  EXPECT_EQ(row.status.fell, 3);
  EXPECT_LE(row.survival_ci_pct.low, 90.0);
  EXPECT_GE(row.survival_ci_pct.high, 90.0);
  EXPECT_LT(row.survival_ci_pct.low, row.survival_ci_pct.high);
}

TEST(Aggregate, OneRepeatHasNoSpread) {
  const auto rows = GroupBy(Repeats({3}, 4), {});
  EXPECT_DOUBLE_EQ(rows.at(0).survival_mean_pct, 75.0);
  EXPECT_TRUE(std::isnan(rows.at(0).survival_std_pct));  // undefined, not 0
}

// Wilson's interval over the pooled episodes does not collapse at 0 % and 100 %.
TEST(Aggregate, SurvivalIntervalIsWilsons) {
  const auto all3 = GroupBy(Repeats({3}, 3), {}).at(0).survival_ci_pct;
  EXPECT_NEAR(all3.low, 43.85, 0.01);
  EXPECT_EQ(all3.high, 100.0);
  const auto all500 = GroupBy(Repeats({500}, 500), {}).at(0).survival_ci_pct;
  EXPECT_NEAR(all500.low, 99.24, 0.01);
  const auto none = GroupBy(Repeats({0, 0}, 10), {}).at(0).survival_ci_pct;
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 16.11, 0.01);  // 0 of 20
  // repeats pool: 9 + 8 + 10 of 30 is Wilson's 27 of 30
  const auto pooled = GroupBy(Repeats({9, 8, 10}, 10), {}).at(0).survival_ci_pct;
  EXPECT_NEAR(pooled.low, 74.38, 0.01);
  EXPECT_NEAR(pooled.high, 96.54, 0.01);
}

// Tracking metrics are the survivors': a fallen episode's partial window stays out.
TEST(Aggregate, MetricsAreTheSurvivors) {
  std::vector<metrics::EpisodeRecord> records = {Episode(0, 0, "survived"),
                                                 Episode(0, 1, "survived"), Episode(0, 2, "fell"),
                                                 Episode(0, 3, "diverged")};
  const double roll[] = {0.1, 0.2, 0.9, 50};
  for (int i = 0; i < 4; ++i) {
    records[i].metrics["base_roll_rms_rad"] = roll[i];
    records[i].metrics["end_time_s"] = i < 2 ? 15 : 7;
  }
  const auto row = GroupBy(records, {}).at(0);
  const MetricSummary* m = row.FindMetric("base_roll_rms_rad");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->count, 2);
  EXPECT_EQ(m->fell_count, 1);
  EXPECT_EQ(m->broken_count, 1);
  EXPECT_DOUBLE_EQ(m->mean, 0.15);
  const MetricSummary* end = row.FindMetric("end_time_s");  // every episode's
  EXPECT_EQ(end->count, 4);
  EXPECT_DOUBLE_EQ(end->mean, 11.0);
}

// Phases average on the circle; a category is not averaged.
TEST(Aggregate, PhasesAreCircularAndCodesAreNotAveraged) {
  std::vector<metrics::EpisodeRecord> records(3, Episode(0, 0, "survived"));
  const double phase[] = {0.029, 0.038, 0.997};
  const double code[] = {2, 2, 5};
  for (int i = 0; i < 3; ++i) {
    records[i].metrics["phase_offset_hr_cycle"] = phase[i];
    records[i].metrics["gait_code"] = code[i];
  }
  const auto row = GroupBy(records, {}).at(0);
  const MetricSummary* p = row.FindMetric("phase_offset_hr_cycle");
  EXPECT_NEAR(p->mean, 0.0213, 1e-4);  // the linear mean would be 0.355
  EXPECT_NEAR(p->std, 0.0176, 1e-4);
  EXPECT_TRUE(std::isnan(p->median));
  EXPECT_LE(p->mean_ci.low, p->mean);  // an interval around 0.021, past 0 on its low side
  EXPECT_GE(p->mean_ci.high, p->mean);
  EXPECT_LT(p->mean_ci.low, 0.0);
  const MetricSummary* g = row.FindMetric("gait_code");
  EXPECT_EQ(g->count, 3);
  EXPECT_TRUE(std::isnan(g->mean));
  EXPECT_TRUE(std::isnan(g->std));
}

TEST(Aggregate, EveryStatusIsCountedAndOnlySurvivalSurvives) {
  std::vector<metrics::EpisodeRecord> records = {
      Episode(0, 0, "survived"),
      Episode(0, 1, "fell"),
      Episode(0, 2, "diverged"),
      Episode(0, 3, "error"),
  };
  const auto row = GroupBy(records, {}).at(0);
  EXPECT_EQ(row.episodes, 4);
  EXPECT_EQ(row.status.survived, 1);
  EXPECT_EQ(row.status.fell, 1);
  EXPECT_EQ(row.status.diverged, 1);
  EXPECT_EQ(row.status.error, 1);
  EXPECT_DOUBLE_EQ(row.survival_mean_pct, 25.0);  // an error is not a survival
}

TEST(Aggregate, NanMetricsAreExcludedAndCounted) {
  std::vector<metrics::EpisodeRecord> records(4, Episode(0, 0, "survived"));
  records[0].metrics["slip_pct"] = 1;
  records[1].metrics["slip_pct"] = kNaN;
  records[2].metrics["slip_pct"] = 3;
  // records[3] lacks the metric: missing counts as NaN
  AggregateOptions options;
  options.metrics = {{"slip_pct", "%", metrics::Direction::kLowerIsBetter, ""}};
  const auto row = GroupBy(records, options).at(0);
  const MetricSummary* m = row.FindMetric("slip_pct");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->info.unit, "%");
  EXPECT_EQ(m->count, 2);
  EXPECT_EQ(m->nan_count, 2);
  EXPECT_DOUBLE_EQ(m->mean, 2.0);
  EXPECT_DOUBLE_EQ(m->median, 2.0);
  EXPECT_DOUBLE_EQ(m->std, std::sqrt(2.0));
  EXPECT_GE(m->mean_ci.low, 1.0);
  EXPECT_LE(m->mean_ci.high, 3.0);
  EXPECT_EQ(row.FindMetric("other"), nullptr);
}

TEST(Aggregate, AllNanMetricHasNoStatistics) {
  std::vector<metrics::EpisodeRecord> records(2, Episode(0, 0, "survived"));
  for (auto& r : records) r.metrics["slip_pct"] = kNaN;
  const auto m = GroupBy(records, {}).at(0).metrics.at(0);
  EXPECT_EQ(m.info.name, "slip_pct");  // found in the records when no list is given
  EXPECT_EQ(m.count, 0);
  EXPECT_EQ(m.nan_count, 2);
  EXPECT_TRUE(std::isnan(m.mean));
  EXPECT_TRUE(std::isnan(m.mean_ci.low));
}

TEST(Aggregate, GroupsSortNaturallyWhateverTheRecordOrder) {
  auto records = fixtures::Records();
  for (auto& r : records)
    if (r.robot == "solo9") r.robot = "solo12";
  AggregateOptions options;
  options.group_by = {"robot", "condition_label"};
  const auto rows = GroupBy(records, options);
  std::reverse(records.begin(), records.end());
  const auto reversed = GroupBy(records, options);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].Key("robot"), "solo8");
  EXPECT_EQ(rows[0].Key("condition_label"), "push=0.5");
  EXPECT_EQ(rows[1].Key("condition_label"), "push=1.0");
  EXPECT_EQ(rows[2].Key("robot"), "solo12");  // after solo8, by number
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].keys, reversed[i].keys);
    EXPECT_EQ(rows[i].survival_ci_pct.low, reversed[i].survival_ci_pct.low);
  }
}

TEST(Aggregate, FixtureGroupsHaveKnownSurvival) {
  const auto rows = fixtures::ByRobotAndPush();
  ASSERT_EQ(rows.size(), 4u);
  // solo8, push=1.0: repeat 0 keeps 2 of 3, repeat 1 keeps 1 of 3
  EXPECT_NEAR(rows[1].survival_mean_pct, 50.0, 1e-12);
  EXPECT_NEAR(rows[1].survival_std_pct, 100.0 / 3.0 * std::sqrt(0.5), 1e-12);
  EXPECT_EQ(rows[1].status.fell, 2);
  EXPECT_EQ(rows[1].status.diverged, 1);
  EXPECT_EQ(rows[3].status.error, 1);
  EXPECT_EQ(GroupColumns(rows), (std::vector<std::string>{"robot", "condition_label"}));
  EXPECT_EQ(DefaultTitle(rows), "by robot, condition_label");
}

TEST(Aggregate, ConditionKeysAndColumns) {
  auto r = Episode(3, 7, "fell");
  r.condition = R"({"push":{"x_m_s":0.5},"terrain":"steps"})";
  r.seed = 42;
  EXPECT_EQ(RecordColumn(r, "condition.terrain"), "steps");
  EXPECT_EQ(RecordColumn(r, "condition.push.x_m_s"), "0.5");
  EXPECT_EQ(RecordColumn(r, "condition.absent"), "");
  EXPECT_EQ(RecordColumn(r, "repeat"), "3");
  EXPECT_EQ(RecordColumn(r, "seed"), "42");
  EXPECT_EQ(RecordColumn(r, "status"), "fell");
  try {
    RecordColumn(r, "terrain");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'terrain'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("condition_label"), std::string::npos) << e.what();
  }
  AggregateRow row;
  row.keys = {{"robot", "solo9"}};
  EXPECT_THROW(row.Key("gait"), std::invalid_argument);
}

TEST(Aggregate, MixedGroupingsAreRejected) {
  AggregateRow a, b;
  a.keys = {{"robot", "solo8"}};
  b.keys = {{"gait", "trot"}};
  EXPECT_THROW(GroupColumns({a, b}), std::invalid_argument);
}

TEST(NaturalLess, NumbersCompareByValue) {
  EXPECT_TRUE(NaturalLess("solo8", "solo12"));
  EXPECT_FALSE(NaturalLess("solo12", "solo8"));
  EXPECT_TRUE(NaturalLess("push=0.7", "push=1.0"));
  EXPECT_TRUE(NaturalLess("step 2.75 cm", "step 2.9 cm"));
  EXPECT_TRUE(NaturalLess("solo9", "solo9 fixed"));
  EXPECT_TRUE(NaturalLess("crawl", "leap"));
  EXPECT_FALSE(NaturalLess("a", "a"));
  EXPECT_NE(NaturalLess("01", "1"), NaturalLess("1", "01"));  // still a strict order
}

TEST(Bootstrap, DeterministicAndPinned) {
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const Interval a = BootstrapMeanInterval(x, {});
  const Interval b = BootstrapMeanInterval(x, {});
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  // pinned: a change here changes every published interval (seed, resamples or algorithm)
  EXPECT_DOUBLE_EQ(a.low, 1.8);
  EXPECT_DOUBLE_EQ(a.high, 4.2);
  // values that make every resample distinct; the bounds were cross-checked against a
  // separate Python transcription of SplitMix64, the multiply-shift map and numpy's quantile
  const Interval c = BootstrapMeanInterval({0.3, 1.1, 2.9, 4.7, 5.3, 8.05, 9.2}, {});
  EXPECT_DOUBLE_EQ(c.low, 2.235178571428572);
  EXPECT_DOUBLE_EQ(c.high, 6.878749999999999);
}

TEST(Bootstrap, NarrowsWithMoreData) {
  const auto small = GroupBy(Repeats({5}, 10), {}).at(0).survival_ci_pct;
  const auto large = GroupBy(Repeats({500}, 1000), {}).at(0).survival_ci_pct;
  EXPECT_LE(small.low, 50.0);
  EXPECT_GE(small.high, 50.0);
  EXPECT_LE(large.low, 50.0);
  EXPECT_GE(large.high, 50.0);
  EXPECT_LT(large.high - large.low, (small.high - small.low) / 3);
}

TEST(Bootstrap, EdgeCases) {
  EXPECT_TRUE(std::isnan(BootstrapMeanInterval({}, {}).low));
  const Interval one = BootstrapMeanInterval({2.5}, {});
  EXPECT_EQ(one.low, 2.5);
  EXPECT_EQ(one.high, 2.5);
  BootstrapOptions bad;
  bad.resamples = 0;
  EXPECT_THROW(BootstrapMeanInterval({1}, bad), std::invalid_argument);
  bad = {};
  bad.confidence = 1.0;
  EXPECT_THROW(BootstrapMeanInterval({1}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::reports

#include "reports/regression.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/reports/check_fixtures.h"

namespace solobench::reports {
namespace {

using fixtures::CheckEpisodes;

std::vector<AggregateRow> Rows(const std::vector<metrics::EpisodeRecord>& records) {
  AggregateOptions o;
  o.group_by = {"scenario", "robot", "variant", "gait", "condition_label"};
  o.metrics = {{"forward_speed_error_m_s", "m/s", metrics::Direction::kLowerIsBetter, ""}};
  return GroupBy(records, o);
}

Baseline BaselineOf(const std::vector<metrics::EpisodeRecord>& records) {
  std::map<std::string, MetricCheck> checks = DefaultChecks();
  for (auto it = checks.begin(); it != checks.end();)
    it = it->first == "survival" || it->first == "forward_speed_error_m_s" ? std::next(it)
                                                                           : checks.erase(it);
  return BaselineFromRows(Rows(records), checks);
}

const CheckResult& Find(const CheckSummary& s, const std::string& metric) {
  for (const auto& r : s.results)
    if (r.metric == metric) return r;
  throw std::runtime_error("no result for " + metric);
}

// The examples: 93 % against 95 % over 100 episodes holds, 80 % against 95 % fails.
TEST(Regression, SurvivalNeedsADropBeyondToleranceThatATestFinds) {
  const Baseline b = BaselineOf(CheckEpisodes("flat", 100, 95, 0.05));
  const CheckSummary close = CompareWithBaseline(Rows(CheckEpisodes("flat", 100, 93, 0.05)), b);
  EXPECT_EQ(Find(close, "survival").verdict, Verdict::kWithin);
  EXPECT_EQ(close.regressions, 0);
  const CheckSummary far = CompareWithBaseline(Rows(CheckEpisodes("flat", 100, 80, 0.05)), b);
  const CheckResult& r = Find(far, "survival");
  EXPECT_EQ(r.verdict, Verdict::kRegressed);
  EXPECT_NEAR(r.p_value, 0.0013406411172294875, 1e-9);
  EXPECT_EQ(r.message,
            "ci solo9 default trot flat survival 80 % [71, 87] < baseline 95 % [89, 98] (p = "
            "0.001, adjusted 0.00268, 100 vs 100 episodes; regressed)");
  EXPECT_EQ(far.regressions, 1);
  EXPECT_EQ(far.results.front().verdict, Verdict::kRegressed);  // worst first
  // the other way round it is an improvement, not a failure
  const CheckSummary better = CompareWithBaseline(Rows(CheckEpisodes("flat", 100, 95, 0.05)),
                                                  BaselineOf(CheckEpisodes("flat", 100, 80, 0.05)));
  EXPECT_EQ(Find(better, "survival").verdict, Verdict::kImproved);
  EXPECT_EQ(better.regressions, 0);
  EXPECT_EQ(better.improvements, 1);
}

// A continuous metric regresses only when it worsens beyond its tolerance and Welch's test
// finds the change: a large change in few noisy episodes, or a small significant one, holds.
TEST(Regression, AContinuousMetricNeedsBothToleranceAndSignificance) {
  const Baseline b = BaselineOf(CheckEpisodes("flat", 30, 30, 0.05));
  EXPECT_EQ(Find(CompareWithBaseline(Rows(CheckEpisodes("flat", 30, 30, 0.09)), b),
                 "forward_speed_error_m_s")
                .verdict,
            Verdict::kRegressed);
  // significant but within 0.02 m/s
  EXPECT_EQ(Find(CompareWithBaseline(Rows(CheckEpisodes("flat", 30, 30, 0.065, 0.001)), b),
                 "forward_speed_error_m_s")
                .verdict,
            Verdict::kWithin);
  // beyond the tolerance but too noisy to tell
  EXPECT_EQ(Find(CompareWithBaseline(Rows(CheckEpisodes("flat", 3, 3, 0.09, 0.2)), b),
                 "forward_speed_error_m_s")
                .verdict,
            Verdict::kWithin);
  // lower is better: a big drop is an improvement
  EXPECT_EQ(Find(CompareWithBaseline(Rows(CheckEpisodes("flat", 30, 30, 0.01)), b),
                 "forward_speed_error_m_s")
                .verdict,
            Verdict::kImproved);
}

// Every test of a run counts against one significance (Benjamini-Hochberg): alone among m, the
// smallest p-value is multiplied by m, so a change one test alone would call significant is
// not, among many.
TEST(Regression, SignificanceIsOverEveryTestOfTheRun) {
  std::vector<metrics::EpisodeRecord> base, run;
  for (int g = 0; g < 20; ++g) {
    const std::string label = "g" + std::to_string(g);
    const auto b = CheckEpisodes(label, 20, 20, 0.05);
    // group 0 worsens by 0.03 m/s: beyond the 0.02 tolerance, p about 0.01 alone
    const auto r = CheckEpisodes(label, 20, 20, g == 0 ? 0.08 : 0.05, g == 0 ? 0.033 : 0.01);
    base.insert(base.end(), b.begin(), b.end());
    run.insert(run.end(), r.begin(), r.end());
  }
  const CheckSummary s = CompareWithBaseline(Rows(run), BaselineOf(base));
  const CheckResult& worst = s.results.front();
  EXPECT_EQ(worst.group, "ci solo9 default trot g0");
  EXPECT_LT(worst.p_value, 0.05);
  EXPECT_GT(worst.p_adjusted, 0.05);
  EXPECT_DOUBLE_EQ(worst.p_adjusted, std::min(1.0, 40 * worst.p_value));  // 20 groups × 2 tests
  EXPECT_EQ(worst.verdict, Verdict::kWithin);
  EXPECT_EQ(s.regressions, 0);
}

// Fewer than three values on a side cannot tell a change from the spread: not judged.
TEST(Regression, AMetricWithTooFewValuesIsNotJudged) {
  const CheckSummary s = CompareWithBaseline(Rows(CheckEpisodes("flat", 2, 2, 0.5)),
                                             BaselineOf(CheckEpisodes("flat", 30, 30, 0.05)));
  const CheckResult& r = Find(s, "forward_speed_error_m_s");
  EXPECT_EQ(r.verdict, Verdict::kSkipped);
  EXPECT_EQ(r.message,
            "ci solo9 default trot flat forward_speed_error_m_s not judged: 2 values against 30 "
            "(at least 3 a side)");
}

TEST(Regression, ABaselineGroupTheRunLacksIsBadInputNamingIt) {
  auto base = CheckEpisodes("flat", 10, 10, 0.05);
  const auto uneven = CheckEpisodes("uneven", 10, 10, 0.05);
  base.insert(base.end(), uneven.begin(), uneven.end());
  try {
    CompareWithBaseline(Rows(CheckEpisodes("flat", 10, 10, 0.05)), BaselineOf(base));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"ci solo9 default trot uneven\""), std::string::npos)
        << e.what();
  }
  // a group the baseline lacks is compared with nothing, and said so
  const CheckSummary s =
      CompareWithBaseline(Rows(base), BaselineOf(CheckEpisodes("flat", 10, 10, 0.05)));
  EXPECT_EQ(s.regressions, 0);
  EXPECT_EQ(s.results.back().verdict, Verdict::kSkipped);
}

TEST(Regression, JUnitHasATestCasePerGroupAndMetricWithTheNumbers) {
  const Baseline b = BaselineOf(CheckEpisodes("flat", 100, 95, 0.05));
  const CheckSummary s = CompareWithBaseline(Rows(CheckEpisodes("flat", 100, 80, 0.05)), b);
  std::ostringstream junit, md;
  WriteCheckJUnit(s, "ci", junit);
  EXPECT_NE(junit.str().find("tests=\"2\" failures=\"1\""), std::string::npos) << junit.str();
  EXPECT_NE(junit.str().find("<testcase classname=\"ci solo9 default trot flat\" name=\"survival\">"
                             "<failure message=\"ci solo9 default trot flat survival 80 % [71, 87] "
                             "&lt; baseline 95 % [89, 98] (p = 0.001"),
            std::string::npos)
      << junit.str();
  WriteCheckMarkdown(s, b, md);
  EXPECT_NE(md.str().find("## solobench check: 1 regression"), std::string::npos) << md.str();
  EXPECT_LT(md.str().find("| regressed"), md.str().find("| within tolerance")) << md.str();
}

}  // namespace
}  // namespace solobench::reports

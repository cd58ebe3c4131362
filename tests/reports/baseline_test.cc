#include "reports/baseline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/reports/check_fixtures.h"

namespace solobench::reports {
namespace {

// A group of a straight walk: its speed errors, and no turning radius.
std::vector<metrics::EpisodeRecord> Group(const std::string& label, int n, int survived,
                                          double speed_error) {
  auto out = fixtures::CheckEpisodes(label, n, survived, speed_error);
  for (auto& r : out) r.metrics["turning_radius_m"] = metrics::kNaN;
  return out;
}

std::vector<AggregateRow> Rows(const std::vector<metrics::EpisodeRecord>& records) {
  AggregateOptions o;
  o.group_by = {"scenario", "robot", "variant", "gait", "condition_label"};
  o.metrics = {{"forward_speed_error_m_s", "m/s", metrics::Direction::kLowerIsBetter, ""},
               {"turning_radius_m", "m", metrics::Direction::kNeither, ""}};
  return GroupBy(records, o);
}

TEST(Baseline, FromRowsRoundTripsThroughItsText) {
  auto records = Group("terrain=flat", 10, 9, 0.05);
  const auto more = Group("terrain=uneven", 10, 10, 0.08);
  records.insert(records.end(), more.begin(), more.end());
  Baseline b = BaselineFromRows(Rows(records), DefaultChecks());
  b.commit = "abc123";
  b.date = "2026-12-24";
  b.command = "solobench check suite.json --update-baseline";
  b.scenarios = {{"ci", "0123abcd"}};
  b.groups[1].checks["forward_speed_error_m_s"] = {false, 0.05, 0};
  b.significance = 0.1;
  ASSERT_EQ(b.groups.size(), 2u);
  EXPECT_EQ(b.groups[0].key, "ci solo9 default trot terrain=flat");
  EXPECT_EQ(b.groups[0].survived, 9);
  EXPECT_EQ(b.groups[0].metrics.at("forward_speed_error_m_s").n, 9);  // survivors only
  EXPECT_TRUE(std::isnan(b.groups[0].metrics.at("turning_radius_m").mean));
  EXPECT_EQ(b.episodes_per_group, 10);

  const std::string text = BaselineText(b);
  // one group per line, for a diff
  EXPECT_NE(text.find("\n    {\"group\":\"ci solo9 default trot terrain=flat\""), std::string::npos)
      << text;
  EXPECT_NE(text.find("\"turning_radius_m\":[null,null,0]"), std::string::npos) << text;
  const Baseline back = ParseBaseline(text, "b.json");
  EXPECT_EQ(back.commit, "abc123");
  EXPECT_EQ(back.significance, 0.1);
  EXPECT_EQ(back.scenarios.at("ci"), "0123abcd");
  EXPECT_EQ(back.groups.size(), 2u);
  EXPECT_DOUBLE_EQ(back.groups[1].metrics.at("forward_speed_error_m_s").mean,
                   b.groups[1].metrics.at("forward_speed_error_m_s").mean);
  EXPECT_EQ(back.CheckFor(back.groups[1], "forward_speed_error_m_s")->abs, 0.05);
  EXPECT_EQ(back.CheckFor(back.groups[0], "forward_speed_error_m_s")->abs, 0.02);
  EXPECT_TRUE(back.CheckFor(back.groups[0], "survival")->rate);
  EXPECT_EQ(BaselineText(back), text);
}

TEST(Baseline, ReadingIsStrictAndNamesEveryProblem) {
  const std::string text = R"({"format": "solobench-baseline", "version": 1,
    "provenance": {"commit": "x", "when": "today"},
    "scenarios": {"ci": 3},
    "significance": 2,
    "checks": {"survival": {"kind": "ratio", "alpha": 0.01}},
    "groups": [
      {"group": "a", "episodes": 5, "survived": 6, "metrics": {"m": [1, 2]}},
      {"group": "a", "episodes": 5, "survived": 5, "metrics": {}}
    ]})";
  try {
    ParseBaseline(text, "b.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    for (const char* line :
         {"b.json: /provenance/when: expected one of the keys commit, date, command, "
          "episodes_per_group",
          "b.json: /scenarios/ci: expected a non-empty string",
          "b.json: /checks/survival/kind: expected one of \"rate\", \"continuous\"",
          "b.json: /significance: expected number in (0, 1)",
          "b.json: /checks/survival/alpha: expected one of the keys kind, abs, rel",
          "b.json: /groups/0/metrics/m: expected [mean, std, n]",
          "b.json: /groups/0/survived: expected at most the group's episodes, got 6 of 5",
          "b.json: /groups/1/group: expected a group not listed before, got \"a\""})
      EXPECT_NE(m.find(line), std::string::npos) << line << "\n" << m;
  }
  EXPECT_THROW(ParseBaseline("{\"format\": \"other\"}", "b.json"), std::runtime_error);
  EXPECT_THROW(LoadBaseline("/nonexistent/baseline.json"), std::runtime_error);
}

}  // namespace
}  // namespace solobench::reports

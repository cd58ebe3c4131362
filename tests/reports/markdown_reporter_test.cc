#include "reports/markdown_reporter.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/reports/fixtures.h"
#include "tests/reports/golden.h"

namespace solobench::reports {
namespace {

TEST(MarkdownReporter, MatchesGolden) {
  std::ostringstream out;
  MarkdownReporter reporter(out);
  reporter.Begin(fixtures::Context());
  reporter.Add(fixtures::ByRobotAndPush());
  AggregateOptions by_robot;
  by_robot.group_by = {"robot"};
  by_robot.metrics = fixtures::Metrics();
  reporter.Add(GroupBy(fixtures::Records(), by_robot), "Survival per robot");
  reporter.Add({}, "Nothing ran");
  reporter.AddRecords(fixtures::Records());
  reporter.End();
  EXPECT_TRUE(golden::MatchesGolden(out.str(), "markdown.md"));
}

TEST(MarkdownReporter, MetricHeaderCarriesUnitAndDirection) {
  EXPECT_EQ(
      MarkdownMetricHeader({"yaw_rate_mae_rad_s", "rad/s", metrics::Direction::kLowerIsBetter, ""}),
      "yaw_rate_mae_rad_s (rad/s, ↓)");
  EXPECT_EQ(MarkdownMetricHeader({"distance_m", "m", metrics::Direction::kHigherIsBetter, ""}),
            "distance_m (m, ↑)");
  EXPECT_EQ(MarkdownMetricHeader({"count", "", metrics::Direction::kNeither, ""}), "count");
}

TEST(MarkdownReporter, PipesInLabelsDoNotSplitCells) {
  auto records = fixtures::Records();
  for (auto& r : records) r.condition_label = "a|b";
  AggregateOptions options;
  options.group_by = {"condition_label"};
  std::ostringstream out;
  MarkdownOptions plain;
  plain.provenance = false;
  plain.metrics = false;
  MarkdownReporter reporter(out, plain);
  reporter.Begin({});
  reporter.Add(GroupBy(records, options));
  reporter.End();
  EXPECT_NE(out.str().find("| a\\|b "), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("solobench unknown"), std::string::npos);  // no provenance list
}

}  // namespace
}  // namespace solobench::reports

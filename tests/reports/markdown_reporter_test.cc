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

// A scenario's table note follows every table, in the console's brief form too.
TEST(MarkdownReporter, ScenarioNotesFollowEveryTable) {
  RunContext context = fixtures::Context();
  context.scenarios.push_back({"steps", "abc", {}, "II", "irregular steps", "one terrain"});
  context.scenarios.push_back({"flat", "def", {}, "", "", ""});
  for (bool brief : {false, true}) {
    std::ostringstream out;
    MarkdownOptions options;
    options.brief = brief;
    MarkdownReporter reporter(out, options);
    reporter.Begin(context);
    reporter.Add(fixtures::ByRobotAndPush());
    reporter.Add(fixtures::ByRobotAndPush(), "again");
    reporter.End();
    const std::string text = out.str();
    const size_t first = text.find("Note (steps: one terrain)");
    ASSERT_NE(first, std::string::npos) << text;
    EXPECT_NE(text.find("Note (steps: one terrain)", first + 1), std::string::npos) << text;
    EXPECT_EQ(text.find("Note (flat"), std::string::npos) << text;
  }
  EXPECT_EQ(TableNotes(context), std::vector<std::string>{"steps: one terrain"});
}

}  // namespace
}  // namespace solobench::reports

#include "reports/csv_reporter.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/reports/fixtures.h"
#include "tests/reports/golden.h"

namespace solobench::reports {
namespace {

TEST(CsvReporter, AggregatesMatchGolden) {
  std::ostringstream out;
  CsvReporter reporter(out);
  reporter.Begin(fixtures::Context());
  reporter.Add(fixtures::ByRobotAndPush());
  reporter.End();
  EXPECT_TRUE(golden::MatchesGolden(out.str(), "aggregates.csv"));
}

TEST(CsvReporter, EpisodesMatchGolden) {
  auto records = fixtures::Records();
  records.resize(2);
  records[1].condition_label = "push, \"hard\"";  // a comma and a quote
  records[1].metrics.erase("slip_pct");           // a missing metric is an empty cell
  std::ostringstream out;
  CsvOptions options;
  options.provenance_columns = false;
  CsvReporter reporter(out, options);
  reporter.Begin(fixtures::Context());
  reporter.AddRecords(records);
  reporter.End();
  EXPECT_TRUE(golden::MatchesGolden(out.str(), "episodes.csv"));
}

TEST(CsvReporter, QuotesLikeRfc4180) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("push, \"hard\""), "\"push, \"\"hard\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField(""), "");
}

TEST(CsvReporter, LabelWithCommaAndQuoteInAGroupRow) {
  auto records = fixtures::Records();
  for (auto& r : records) r.condition_label = "push, \"hard\"";
  AggregateOptions options;
  options.group_by = {"condition_label"};
  std::ostringstream out;
  CsvReporter reporter(out, {.provenance_columns = false});
  reporter.Begin({});
  reporter.Add(GroupBy(records, options));
  reporter.End();
  const std::string text = out.str();
  const std::string row = text.substr(text.find("\r\n") + 2);
  EXPECT_EQ(row.rfind("\"push, \"\"hard\"\"\",24,2,", 0), 0u) << row;
}

TEST(CsvReporter, OneTablePerStream) {
  std::ostringstream out;
  CsvReporter reporter(out);
  reporter.Begin({});
  reporter.Add(fixtures::ByRobotAndPush());
  reporter.Add(fixtures::ByRobotAndPush());  // same columns: more rows of the same table
  AggregateOptions by_gait;
  by_gait.group_by = {"gait"};
  EXPECT_THROW(reporter.Add(GroupBy(fixtures::Records(), by_gait)), std::logic_error);
  EXPECT_THROW(reporter.AddRecords(fixtures::Records()), std::logic_error);
}

}  // namespace
}  // namespace solobench::reports

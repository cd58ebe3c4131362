#include "reports/json_reporter.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/reports/fixtures.h"
#include "tests/reports/golden.h"

namespace solobench::reports {
namespace {

std::string Report() {
  AggregateOptions by_robot;
  by_robot.group_by = {"robot"};
  by_robot.metrics = {fixtures::Metrics()[0], fixtures::Metrics()[2]};
  auto records = fixtures::Records();
  std::ostringstream out;
  JsonReporter reporter(out);
  reporter.Begin(fixtures::Context());
  reporter.Add(GroupBy(records, by_robot));
  records.erase(records.begin() + 1, records.begin() + 7);  // keep one survivor, one fall
  records.resize(2);
  reporter.AddRecords(records);
  reporter.End();
  return out.str();
}

TEST(JsonReporter, MatchesGolden) { EXPECT_TRUE(golden::MatchesGolden(Report(), "report.json")); }

TEST(JsonReporter, StableKeyOrderAndNullForNaN) {
  const auto j = nlohmann::ordered_json::parse(Report());
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"schema_version", "provenance", "tables", "episodes"}));
  EXPECT_EQ(j["schema_version"], kReportSchemaVersion);
  EXPECT_EQ(j["provenance"]["seeds"][1], 2000);
  EXPECT_TRUE(j["episodes"][1]["metrics"]["slip_pct"].is_null());  // the fall has no slip
  const auto& solo8 = j["tables"][0]["groups"][0];
  EXPECT_EQ(solo8["keys"]["robot"], "solo8");
  EXPECT_EQ(solo8["status"]["fell"], 2);
  // the metrics are the survivors': the two falls and the diverged episode are counted apart
  EXPECT_EQ(solo8["metrics"]["slip_pct"]["nan_count"], 0);
  EXPECT_EQ(solo8["metrics"]["slip_pct"]["fell_count"], 2);
  EXPECT_EQ(solo8["metrics"]["slip_pct"]["broken_count"], 1);
  EXPECT_EQ(j["tables"][0]["aggregation_rule"], kAggregationRule);
  EXPECT_EQ(solo8["metrics"]["yaw_rate_mae_rad_s"]["direction"], "lower");
  EXPECT_EQ(j["tables"][0]["bootstrap"]["resamples"], kDefaultBootstrapResamples);
}

TEST(JsonReporter, SameInputSameBytes) {
  // provenance aside (time may tick between calls), the document is a function of its input
  auto strip = [](std::string s) { return s.substr(s.find("\"tables\"")); };
  EXPECT_EQ(strip(Report()), strip(Report()));
}

}  // namespace
}  // namespace solobench::reports

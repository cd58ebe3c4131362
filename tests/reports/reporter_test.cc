#include "reports/reporter.h"

#include <gtest/gtest.h>

#include <sstream>

#include "reports/csv_reporter.h"
#include "reports/json_reporter.h"
#include "reports/markdown_reporter.h"
#include "tests/reports/fixtures.h"

namespace solobench::reports {
namespace {

// Writes one letter per call, so the order of calls can be read back.
class Trace : public Reporter {
 public:
  std::string calls;

 protected:
  void OnBegin(const RunContext&) override { calls += "B"; }
  void OnAdd(const std::vector<AggregateRow>&, const std::string& title) override {
    calls += "A(" + title + ")";
  }
  void OnRecords(const std::vector<metrics::EpisodeRecord>& r) override {
    calls += "R" + std::to_string(r.size());
  }
  void OnEnd() override { calls += "E"; }
};

TEST(Reporter, LifecycleIsEnforced) {
  Trace t;
  EXPECT_THROW(t.Add({}), std::logic_error);
  EXPECT_THROW(t.End(), std::logic_error);
  t.Begin({});
  EXPECT_THROW(t.Begin({}), std::logic_error);
  t.Add(fixtures::ByRobotAndPush());
  t.Add({}, "mine");
  t.AddRecords(fixtures::Records());
  t.End();
  EXPECT_THROW(t.Add({}), std::logic_error);
  EXPECT_THROW(t.End(), std::logic_error);
  EXPECT_EQ(t.calls, "BA(by robot, condition_label)A(mine)R24E");
}

TEST(Reporter, NumberFormatting) {
  EXPECT_EQ(FormatFull(0.1), "0.10000000000000001");
  EXPECT_EQ(FormatFull(std::nan("")), "nan");
  EXPECT_EQ(FormatFull(-HUGE_VAL), "-inf");
  EXPECT_EQ(FormatFixed(2.345, 1), "2.3");
  EXPECT_EQ(DisplayDecimals(0.1234, 0.0456), 3);  // two significant digits of the spread
  EXPECT_EQ(DisplayDecimals(1234.5, 56), 0);
  EXPECT_EQ(DisplayDecimals(0.1234, 0), 3);    // no spread: three of the value
  EXPECT_EQ(DisplayDecimals(1e-9, 1e-10), 6);  // capped
}

}  // namespace
}  // namespace solobench::reports

#include "reports/plots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/reports/fixtures.h"
#include "tests/reports/plots_fixtures.h"

namespace solobench::reports {
namespace {

TEST(AggregateFigures, SurvivalBarsPerRobotAndCondition) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  AggregateOptions by;
  by.group_by = {"robot", "condition_label"};
  const auto rows = GroupBy(fixtures::Records(), by);
  const PlotResult r = PlotSurvival(rows, "condition_label", dir, "survival");
  EXPECT_EQ(r.series, (std::vector<std::string>{"solo8", "solo9"}));
  ExpectPlot(r, dir, "survival", {"solo8", "solo9", "push=0.5", "push=1.0", "survival (%)"});
  // push=1.0: solo8 2/3 and 1/3 over the two repeats, solo9 2/3 and 3/3
  const std::string dat = Slurp(r.data);
  EXPECT_TRUE(Contains(dat, "\"push=1.0\" 50 23.570226 83.3333333 23.570226")) << dat;
  EXPECT_THROW(PlotSurvival(rows, "gait", dir, "x"), std::invalid_argument);
}

TEST(AggregateFigures, SweepDrawsAMetricAgainstTheNumberInTheLabel) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  AggregateOptions by;
  by.group_by = {"robot", "condition_label"};
  by.metrics = fixtures::Metrics();
  const auto rows = GroupBy(fixtures::Records(), by);
  SweepSpec spec;
  spec.metric = "distance_m";
  spec.x_label = "push (m/s)";
  const PlotResult r = PlotSweep(rows, spec, dir, "sweep");
  ExpectPlot(r, dir, "sweep", {"solo8", "solo9", "push (m/s)", "distance_m (m)"});
  const std::string dat = Slurp(r.data);
  // distance 10 - 2 push + 0.5 episode: a mean of 9.5 at 0.5, and 8.4 at 1.0, where each robot
  // has one episode 2 (9 m) that diverged or ended in error, whose distance is left out
  EXPECT_TRUE(Contains(dat, "0.5 9.5 ")) << dat;
  EXPECT_TRUE(Contains(dat, "\n1 8.4 ")) << dat;

  spec = SweepSpec{};  // survival, the default
  const PlotResult s = PlotSweep(rows, spec, dir, "sweep_survival");
  EXPECT_TRUE(Contains(Slurp(s.svg), "survival (%)"));
}

TEST(AggregateFigures, SweepReadsTheNamedAxisAndKeepsTheOthersInTheSeries) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  auto records = fixtures::Records();
  for (auto& r : records)
    r.condition_label = "mu=" + std::to_string(r.episode) + " " + r.condition_label;
  AggregateOptions by;
  by.group_by = {"robot", "condition_label"};
  SweepSpec spec;
  spec.label_key = "push";
  const PlotResult r = PlotSweep(GroupBy(records, by), spec, dir, "grid");
  EXPECT_EQ(r.series.size(), 6u);  // 2 robots x 3 values of mu
  ExpectPlot(r, dir, "grid", {"solo8 mu=0", "solo9 mu=2", "push"});
}

}  // namespace
}  // namespace solobench::reports

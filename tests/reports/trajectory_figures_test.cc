#include "reports/plots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/reports/plots_fixtures.h"

namespace solobench::reports {
namespace {

TEST(TrajectoryFigures, YawRateHasCommandedAndActualPerRobot) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  const PlotResult r = PlotYawRate(ThreeRobots(), dir, "yaw");
  EXPECT_EQ(r.series, (std::vector<std::string>{"solo8", "solo9", "solo12"}));
  ExpectPlot(r, dir, "yaw",
             {"solo8 actual", "solo8 commanded", "solo9 actual", "solo12 commanded", "time (s)",
              "yaw rate (rad/s)", "commanded vs actual yaw rate"});
  const std::string dat = Slurp(r.data);
  EXPECT_TRUE(Contains(dat, "# series: solo9")) << dat;
  EXPECT_TRUE(Contains(dat, "\n\n\n")) << "blocks separated by two blank lines";
}

TEST(TrajectoryFigures, BasePathsShowTheFittedRadiiAtEqualScale) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  auto series = ThreeRobots();
  series.push_back({"solo9 fixed", Circle(1e9, 1e-9, 0)});  // a straight line
  const PlotResult r = PlotBasePaths(series, dir, "paths", /*steady_start_s=*/0.5);
  ExpectPlot(r, dir, "paths",
             {"solo9 fit r = 0.5 m", "solo12 fit r = 0.8 m", "solo9 fixed (no circle: turned",
              "x (m)", "y (m)"});
  // solo8 turns 0.4 rad/s for the 2.48 s after steady_start_s: 0.992 rad, less than the
  // quarter turn that turning_radius_m asks of a path, so no circle is drawn
  const std::string svg = Slurp(r.svg);
  EXPECT_TRUE(Contains(svg, "solo8 (no circle: turned 0.992 rad)")) << r.svg;
  EXPECT_FALSE(Contains(svg, "solo8 fit r")) << r.svg;
  EXPECT_TRUE(Contains(Slurp(r.script), "set size ratio -1"));
}

TEST(TrajectoryFigures, StandingStillDrawsWithoutTheEmptyRangeWarning) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  const std::vector<TrajectorySeries> still = {{"solo8", Circle(0, 0, 0, 20)}};
  // every value equal: gnuplot would warn "empty y range" and the plot would fail
  EXPECT_NO_THROW(PlotYawRate(still, dir, "yaw"));
  const PlotResult r = PlotBasePaths(still, dir, "paths");
  EXPECT_TRUE(Contains(Slurp(r.svg), "solo8 (no fit: path &lt; 0.1 m)"));
}

}  // namespace
}  // namespace solobench::reports

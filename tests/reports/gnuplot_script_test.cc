#include "reports/plots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/reports/plots_fixtures.h"

namespace solobench::reports {
namespace {

TEST(GnuplotScript, AnythingGnuplotSaysOnStderrIsAnError) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  // a stand-in that draws nothing and only warns, as gnuplot does with exit status 0
  const std::filesystem::path fake = dir / "fake_gnuplot";
  std::ofstream(fake)
      << "#!/bin/sh\necho 'Warning: empty y range [0:0], adjusting to [-1:1]' >&2\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  PlotOptions options;
  options.gnuplot = fake.string();
  try {
    PlotYawRate(ThreeRobots(), dir, "yaw", options);
    FAIL() << "a warning must fail the plot";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "empty y range")) << e.what();
  }
  options.gnuplot = (dir / "no_such_gnuplot").string();
  EXPECT_THROW(PlotYawRate(ThreeRobots(), dir, "yaw", options), std::runtime_error);
}

TEST(GnuplotScript, NothingToPlotAndUnsafeNamesAreRefused) {
  const std::filesystem::path dir = TestDir();
  SeriesTable empty;
  EXPECT_THROW(PlotYawRate({{"solo9", empty}}, dir, "yaw"), std::invalid_argument);
  EXPECT_THROW(PlotLearningCurves({}, dir, "lc"), std::invalid_argument);
  EXPECT_THROW(PlotYawRate(ThreeRobots(), dir, "../yaw"), std::invalid_argument);
  EXPECT_EQ(PlotFileName("ci quick none terrain=flat"), "ci_quick_none_terrain_flat");
  EXPECT_EQ(PlotFileName("push=0.5/../x"), "push_0.5_.._x");
}

TEST(GnuplotScript, TitlesAndLabelsAreQuotedForGnuplot) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  PlotOptions options;
  options.title = "a \"quoted\" \\ title with <tags> & _under_scores";
  const PlotResult r = PlotYawRate({{"solo9 \"x\"", Circle(0.5, 1.2, 1.2)}}, dir, "yaw", options);
  const std::string svg = Slurp(r.svg);
  EXPECT_TRUE(Contains(svg, "_under_scores")) << "noenhanced: underscores stay";
  // gnuplot escapes < and & for XML (> may stay); the quote and backslash arrive as written
  EXPECT_TRUE(Contains(svg, "a \"quoted\" \\ title with &lt;tags")) << r.svg;
  EXPECT_TRUE(Contains(svg, "&amp; _under_scores")) << r.svg;
  EXPECT_TRUE(Contains(svg, "solo9 \"x\" actual"));
}

}  // namespace
}  // namespace solobench::reports

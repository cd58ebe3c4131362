#include "reports/plots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "tests/reports/plots_fixtures.h"

namespace solobench::reports {
namespace {

TEST(LearningFigures, LearningCurvesWithAndWithoutBestReward) {
  REQUIRE_GNUPLOT();
  const std::filesystem::path dir = TestDir();
  std::istringstream a(
      "iteration,mean_reward,best_reward,episode_length\n0,1,1,10\n1,2,2.5,20\n2,2.4,2.5,30\n");
  std::istringstream b("iteration,mean_reward\n0,0.5\n1,1.5\n2,1.9\n");
  const PlotResult r = PlotLearningCurves(
      {{"solo9 trot", ReadSeriesCsv(a)}, {"solo8 trot", ReadSeriesCsv(b)}}, dir, "learning");
  ExpectPlot(r, dir, "learning",
             {"solo9 trot mean reward", "solo9 trot best reward", "solo8 trot mean reward",
              "iteration", "reward"});
  EXPECT_FALSE(Contains(Slurp(r.svg), "solo8 trot best reward"));
}

}  // namespace
}  // namespace solobench::reports

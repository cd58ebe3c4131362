#include "reports/plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/reports/fixtures.h"
#include "tests/reports/plots_fixtures.h"

namespace solobench::reports {
namespace {

namespace fs = std::filesystem;

TEST(Plots, ResultsFolderGivesSurvivalSweepAndTrajectoryFigures) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
  auto records = fixtures::Records();
  const fs::path traj = dir / "trajectories";
  fs::create_directories(traj);
  std::ofstream index(traj / "index.csv");
  WriteTrajectoryIndexHeader(index);
  for (size_t i = 0; i < records.size(); i += 3) {  // first episode of each repeat kept
    auto& r = records[i];
    r.job_hash = "hash" + std::to_string(i);
    metrics::Trajectory t;
    for (int k = 0; k < 50; ++k) {
      metrics::TrajectorySample s;
      s.t_s = 0.02 * k;
      s.p_WR = Eigen::Vector3d(std::sin(0.02 * k), 1 - std::cos(0.02 * k), 0.24);
      s.w_WB_W.z() = 1 + 0.01 * k;
      s.cmd_yaw_rate_rad_s = 1;
      t.samples.push_back(s);
    }
    std::ofstream csv(traj / (r.job_hash + ".csv"));
    WriteTrajectoryCsv(t, csv);
    WriteTrajectoryIndexLine(r, r.job_hash + ".csv", index);
  }
  index.close();
  const fs::path curve = dir / "learning_curve.csv";
  std::ofstream(curve) << "iteration,mean_reward\n0,1\n1,2\n";

  ResultPlotsRequest request;
  request.trajectories_dir = traj;
  request.learning_curves = {{"solo9 trot", curve}, {"solo8 trot", dir / "missing.csv"}};
  const auto plots = PlotResults(records, request, dir / "plots");
  std::vector<std::string> names;
  for (const auto& p : plots) names.push_back(p.svg.stem().string());
  EXPECT_EQ(names, (std::vector<std::string>{
                       "survival_push_sweep", "sweep_survival_push_sweep",
                       "yaw_rate_push_sweep_trot_push_0.5", "base_path_push_sweep_trot_push_0.5",
                       "yaw_rate_push_sweep_trot_push_1.0", "base_path_push_sweep_trot_push_1.0",
                       "learning_curves"}));
  // one series per robot: the first kept episode of each
  EXPECT_EQ(plots[2].series, (std::vector<std::string>{"solo8", "solo9"}));
  for (const auto& p : plots)
    for (const auto& f : p.Files()) EXPECT_TRUE(fs::exists(f)) << f;
}

// A grid over two axes: the sweep figure runs along the axis with more values ("mu", 3 against
// push's 2), push's words join the series names, and a scenario with two gaits keeps them apart.
TEST(Plots, GridSweepRunsAlongItsLongestAxisWithGaitsApart) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
  auto records = fixtures::Records();
  for (auto& r : records) {
    r.condition_label += " mu=" + std::to_string(r.episode);
    r.gait = r.repeat == 0 ? "trot" : "crawl";
  }
  const auto plots = PlotResults(records, ResultPlotsRequest{}, dir / "plots");
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[1].svg.stem().string(), "sweep_survival_push_sweep");
  ASSERT_EQ(plots[1].series.size(), 8u);  // 2 robots x 2 gaits x 2 pushes
  EXPECT_EQ(plots[1].series.front(), "solo8 default crawl push=0.5");
  const std::string script = Slurp(plots[1].script);
  EXPECT_TRUE(Contains(script, "set xlabel \"mu\"")) << script;
  // mu = 0, 1, 2 along x for each series
  const std::string dat = Slurp(plots[1].data);
  EXPECT_TRUE(Contains(dat, "solo9 default trot push=1.0 (x mean std)")) << dat;
  EXPECT_EQ(plots[0].series.size(), 4u);  // survival: robot x gait
}

}  // namespace
}  // namespace solobench::reports

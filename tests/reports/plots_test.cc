#include "reports/plots.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "tests/reports/fixtures.h"

namespace solobench::reports {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A fresh folder per test, named after it.
fs::path TestDir() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("solobench_plots_" + std::string(info->test_suite_name()) + "_" +
                                   info->name() + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

#define REQUIRE_GNUPLOT() \
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (apt install gnuplot-nox)"

// A robot walking a circle of radius_m at yaw rate w (commanded w_cmd), through the CSV writer
// and reader, as the plots get it from a results folder.
SeriesTable Circle(double radius_m, double w, double w_cmd, int samples = 150) {
  metrics::Trajectory t;
  for (int i = 0; i < samples; ++i) {
    metrics::TrajectorySample s;
    s.t_s = 0.02 * i;
    const double a = w * s.t_s;
    s.p_WR = Eigen::Vector3d(radius_m * std::sin(a), radius_m * (1 - std::cos(a)), 0.24);
    s.q_WR = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ());
    s.w_WB_W = Eigen::Vector3d(0, 0, w + 0.02 * std::sin(7 * s.t_s));
    s.foot_contact = {true, false, false, true};
    s.cmd_vx_m_s = 0.6;
    s.cmd_yaw_rate_rad_s = w_cmd;
    t.samples.push_back(s);
  }
  std::stringstream io;
  WriteTrajectoryCsv(t, io);
  return ReadSeriesCsv(io);
}

std::vector<TrajectorySeries> ThreeRobots() {
  return {{"solo8", Circle(1.5, 0.4, 0.4)},
          {"solo9", Circle(0.5, 1.2, 1.2)},
          {"solo12", Circle(0.8, 0.75, 0.75)}};
}

// Files beside the plot, and the SVG a real one: the series' paths and the given texts.
void ExpectPlot(const PlotResult& r, const fs::path& dir, const std::string& base,
                const std::vector<std::string>& texts) {
  EXPECT_EQ(r.script, dir / (base + ".gp"));
  EXPECT_EQ(r.data, dir / (base + ".dat"));
  EXPECT_EQ(r.svg, dir / (base + ".svg"));
  EXPECT_EQ(r.png, dir / (base + ".png"));
  for (const auto& f : r.Files()) EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_EQ(r.Files().size(), 4u);
  const std::string svg = Slurp(r.svg);
  EXPECT_TRUE(Contains(svg, "<svg")) << r.svg;
  EXPECT_TRUE(Contains(svg, "<path")) << r.svg;
  for (const auto& t : texts)
    EXPECT_TRUE(Contains(svg, t)) << "missing \"" << t << "\" in " << r.svg;
  EXPECT_EQ(Slurp(r.png).substr(0, 8), "\x89PNG\r\n\x1a\n");
  // the script reads its data by relative name, so the folder can be moved and restyled
  const std::string gp = Slurp(r.script);
  EXPECT_TRUE(Contains(gp, "\"" + base + ".dat\"")) << gp;
  EXPECT_FALSE(Contains(gp, dir.string())) << gp;
  fs::remove(r.svg);
  const ProcessResult again = RunProcess({"gnuplot", base + ".gp"}, dir);
  EXPECT_EQ(again.exit_status, 0);
  EXPECT_EQ(again.err, "");
  EXPECT_TRUE(fs::exists(r.svg));
}

TEST(Plots, YawRateHasCommandedAndActualPerRobot) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
  const PlotResult r = PlotYawRate(ThreeRobots(), dir, "yaw");
  EXPECT_EQ(r.series, (std::vector<std::string>{"solo8", "solo9", "solo12"}));
  ExpectPlot(r, dir, "yaw",
             {"solo8 actual", "solo8 commanded", "solo9 actual", "solo12 commanded", "time (s)",
              "yaw rate (rad/s)", "commanded vs actual yaw rate"});
  const std::string dat = Slurp(r.data);
  EXPECT_TRUE(Contains(dat, "# series: solo9")) << dat;
  EXPECT_TRUE(Contains(dat, "\n\n\n")) << "blocks separated by two blank lines";
}

TEST(Plots, BasePathsShowTheFittedRadiiAtEqualScale) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
  auto series = ThreeRobots();
  series.push_back({"solo9 fixed", Circle(1e9, 1e-9, 0)});  // a straight line
  const PlotResult r = PlotBasePaths(series, dir, "paths", /*steady_start_s=*/0.5);
  ExpectPlot(r, dir, "paths",
             {"solo8 fit r = 1.5 m", "solo9 fit r = 0.5 m", "solo12 fit r = 0.8 m",
              "solo9 fixed (straight)", "x (m)", "y (m)"});
  EXPECT_TRUE(Contains(Slurp(r.script), "set size ratio -1"));
}

TEST(Plots, StandingStillDrawsWithoutTheEmptyRangeWarning) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
  const std::vector<TrajectorySeries> still = {{"solo8", Circle(0, 0, 0, 20)}};
  // every value equal: gnuplot would warn "empty y range" and the plot would fail
  EXPECT_NO_THROW(PlotYawRate(still, dir, "yaw"));
  const PlotResult r = PlotBasePaths(still, dir, "paths");
  EXPECT_TRUE(Contains(Slurp(r.svg), "solo8 (no fit: path &lt; 0.1 m)"));
}

TEST(Plots, SurvivalBarsPerRobotAndCondition) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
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

TEST(Plots, SweepDrawsAMetricAgainstTheNumberInTheLabel) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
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
  // mean distance 10 - 2 push + 0.5 mean(episode) = 9.5 at 0.5, 8.5 at 1.0
  EXPECT_TRUE(Contains(dat, "0.5 9.5 ")) << dat;
  EXPECT_TRUE(Contains(dat, "\n1 8.5 ")) << dat;

  spec = SweepSpec{};  // survival, the default
  const PlotResult s = PlotSweep(rows, spec, dir, "sweep_survival");
  EXPECT_TRUE(Contains(Slurp(s.svg), "survival (%)"));
}

TEST(Plots, SweepReadsTheNamedAxisAndKeepsTheOthersInTheSeries) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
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

TEST(Plots, LearningCurvesWithAndWithoutBestReward) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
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

TEST(Plots, AnythingGnuplotSaysOnStderrIsAnError) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
  // a stand-in that draws nothing and only warns, as gnuplot does with exit status 0
  const fs::path fake = dir / "fake_gnuplot";
  std::ofstream(fake)
      << "#!/bin/sh\necho 'Warning: empty y range [0:0], adjusting to [-1:1]' >&2\n";
  fs::permissions(fake, fs::perms::owner_all);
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

TEST(Plots, NothingToPlotAndUnsafeNamesAreRefused) {
  const fs::path dir = TestDir();
  SeriesTable empty;
  EXPECT_THROW(PlotYawRate({{"solo9", empty}}, dir, "yaw"), std::invalid_argument);
  EXPECT_THROW(PlotLearningCurves({}, dir, "lc"), std::invalid_argument);
  EXPECT_THROW(PlotYawRate(ThreeRobots(), dir, "../yaw"), std::invalid_argument);
  EXPECT_EQ(PlotFileName("ci quick none terrain=flat"), "ci_quick_none_terrain_flat");
  EXPECT_EQ(PlotFileName("push=0.5/../x"), "push_0.5_.._x");
}

TEST(Plots, TitlesAndLabelsAreQuotedForGnuplot) {
  REQUIRE_GNUPLOT();
  const fs::path dir = TestDir();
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

}  // namespace
}  // namespace solobench::reports

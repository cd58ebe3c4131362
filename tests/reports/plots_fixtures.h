// Helpers shared by the plot tests (plots_test.cc, gnuplot_script_test.cc and the
// *_figures_test.cc files): scratch folders, a robot walking a circle, and the checks every drawn
// figure must pass.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "reports/plots.h"
#include "reports/process.h"
#include "reports/trajectory_csv.h"

namespace solobench::reports {

inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A fresh folder per test, named after it.
inline std::filesystem::path TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("solobench_plots_" + std::string(info->test_suite_name()) +
                                     "_" + info->name() + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

#define REQUIRE_GNUPLOT() \
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed (apt install gnuplot-nox)"

// A robot walking a circle of radius_m at yaw rate w (commanded w_cmd), through the CSV writer
// and reader, as the plots get it from a results folder.
inline SeriesTable Circle(double radius_m, double w, double w_cmd, int samples = 150) {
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

inline std::vector<TrajectorySeries> ThreeRobots() {
  return {{"solo8", Circle(1.5, 0.4, 0.4)},
          {"solo9", Circle(0.5, 1.2, 1.2)},
          {"solo12", Circle(0.8, 0.75, 0.75)}};
}

// Files beside the plot, and the SVG a real one: the series' paths and the given texts.
inline void ExpectPlot(const PlotResult& r, const std::filesystem::path& dir,
                       const std::string& base, const std::vector<std::string>& texts) {
  EXPECT_EQ(r.script, dir / (base + ".gp"));
  EXPECT_EQ(r.data, dir / (base + ".dat"));
  EXPECT_EQ(r.svg, dir / (base + ".svg"));
  EXPECT_EQ(r.png, dir / (base + ".png"));
  for (const auto& f : r.Files()) EXPECT_TRUE(std::filesystem::exists(f)) << f;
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
  std::filesystem::remove(r.svg);
  const ProcessResult again = RunProcess({"gnuplot", base + ".gp"}, dir);
  EXPECT_EQ(again.exit_status, 0);
  EXPECT_EQ(again.err, "");
  EXPECT_TRUE(std::filesystem::exists(r.svg));
}

}  // namespace solobench::reports

#include "reports/trajectory_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace solobench::reports {
namespace {

metrics::Trajectory Turning() {
  metrics::Trajectory t;
  t.waist_joint = 0;
  for (int i = 0; i < 3; ++i) {
    metrics::TrajectorySample s;
    s.t_s = 0.02 * i;
    s.p_WR = Eigen::Vector3d(0.1 * i, -0.05 * i, 0.24);
    s.q_WR = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
    s.v_WB_W = Eigen::Vector3d(0.6 * std::cos(0.3), 0.6 * std::sin(0.3), 0);
    s.w_WB_W = Eigen::Vector3d(0, 0, -0.4);
    s.q = Eigen::VectorXd::Constant(1, 0.05 * i);
    s.foot_contact = {true, false, false, true};
    s.cmd_vx_m_s = 0.6;
    s.cmd_yaw_rate_rad_s = -0.4;
    t.samples.push_back(s);
  }
  return t;
}

TEST(TrajectoryCsv, WritesTheDocumentedColumnsAndReadsThemBack) {
  std::stringstream io;
  WriteTrajectoryCsv(Turning(), io);
  const SeriesTable t = ReadSeriesCsv(io);
  EXPECT_EQ(t.columns, TrajectoryCsvColumns());
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_NEAR(t.at("x_m")[2], 0.2, 1e-9);
  EXPECT_NEAR(t.at("yaw_rad")[1], 0.3, 1e-9);
  EXPECT_NEAR(t.at("forward_speed_m_s")[0], 0.6, 1e-9);  // along the heading
  EXPECT_NEAR(t.at("yaw_rate_rad_s")[0], -0.4, 1e-9);
  EXPECT_NEAR(t.at("waist_rad")[2], 0.1, 1e-9);
  EXPECT_EQ(t.at("contact_FL")[0], 1.0);
  EXPECT_EQ(t.at("contact_FR")[0], 0.0);
  EXPECT_THROW(t.at("nope"), std::invalid_argument);
}

TEST(TrajectoryCsv, NoWaistIsAnEmptyCellReadAsNan) {
  metrics::Trajectory t = Turning();
  t.waist_joint = -1;
  std::stringstream io;
  WriteTrajectoryCsv(t, io);
  EXPECT_TRUE(std::isnan(ReadSeriesCsv(io).at("waist_rad")[0]));
}

TEST(TrajectoryCsv, MalformedRowNamesItsLine) {
  std::stringstream io("a,b\n1,2\n3\n");
  try {
    ReadSeriesCsv(io);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "series CSV line 3: 1 cells, header has 2");
  }
}

}  // namespace
}  // namespace solobench::reports

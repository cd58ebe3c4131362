#include "metrics/metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "metrics/gait.h"
#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

// Fig. 5's turn on solo9: trot, 0.6 m/s, −0.4 rad/s, the waist swinging ±0.2 rad at 0.5 Hz.
Trajectory Solo9Turn() {
  Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    synthetic::OnCircle(s, 0.6, -0.4);
    synthetic::Gait(s, 0.4, {0.6, 0.6, 0.6, 0.6}, {0.0, 0.5, 0.5, 0.0});
    s.q = s.dq = s.tau = Eigen::VectorXd::Constant(9, 1.0);  // 9 W
    s.drive_work_j = 9.0 * s.t_s;
    s.q(0) = 0.2 * std::sin(std::numbers::pi * s.t_s);
  });
  traj.waist_joint = 0;
  return traj;
}

std::set<std::string> Keys(const std::map<std::string, double>& m) {
  std::set<std::string> keys;
  for (const auto& [name, value] : m) keys.insert(name);
  return keys;
}

TEST(MetricCatalog, NamesAreUniqueAndEndInTheirUnit) {
  const std::map<std::string, std::string> suffix = {
      {"s", "_s"},     {"m", "_m"},         {"m/s", "_m_s"}, {"rad", "_rad"}, {"rad/s", "_rad_s"},
      {"1/m", "_1_m"}, {"cycle", "_cycle"}, {"W", "_w"},     {"", ""}};
  std::set<std::string> names;
  for (const MetricInfo& m : MetricCatalog()) {
    EXPECT_TRUE(names.insert(m.name).second) << "duplicate " << m.name;
    ASSERT_TRUE(suffix.count(m.unit)) << m.name << ": unexpected unit " << m.unit;
    const std::string& end = suffix.at(m.unit);
    EXPECT_TRUE(m.name.size() > end.size() && m.name.ends_with(end)) << m.name << " / " << m.unit;
    EXPECT_FALSE(m.description.empty()) << m.name;
  }
  EXPECT_EQ(MetricCatalog().front().name, "survived");  // report order starts with survival
  EXPECT_EQ(MetricCatalog()[1].name, "end_time_s");
}

TEST(MetricCatalog, FindAndDirections) {
  ASSERT_NE(FindMetric("survived"), nullptr);
  EXPECT_EQ(FindMetric("survived")->direction, Direction::kHigherIsBetter);
  EXPECT_EQ(FindMetric("yaw_rate_mae_rad_s")->direction, Direction::kLowerIsBetter);
  EXPECT_EQ(FindMetric("yaw_rate_mean_rad_s")->direction, Direction::kNeither);
  EXPECT_EQ(FindMetric("yaw_rate_mae_rad_s")->unit, "rad/s");
  EXPECT_EQ(FindMetric("reason"), nullptr);  // the reason is the record's, not a metric
  EXPECT_STREQ(ToString(Direction::kHigherIsBetter), "higher");
  EXPECT_STREQ(ToString(Direction::kLowerIsBetter), "lower");
  EXPECT_STREQ(ToString(Direction::kNeither), "neither");
}

TEST(ComputeMetrics, EveryCatalogueMetricAndNoOther) {
  std::set<std::string> catalogue;
  for (const MetricInfo& m : MetricCatalog()) catalogue.insert(m.name);
  EXPECT_EQ(Keys(ComputeMetrics(Solo9Turn(), {})), catalogue);
  EXPECT_EQ(Keys(ComputeMetrics(MakeTrajectory(2.0), {})), catalogue);
  EXPECT_EQ(Keys(ComputeMetrics(Trajectory{}, {})), catalogue);
}

TEST(ComputeMetrics, PaperTurn) {
  const auto m = ComputeMetrics(Solo9Turn(), {});
  EXPECT_EQ(m.at("survived"), 1.0);
  EXPECT_NEAR(m.at("end_time_s"), 15.0, 1e-9);
  EXPECT_NEAR(m.at("yaw_rate_cmd_mean_rad_s"), -0.4, 1e-12);
  EXPECT_NEAR(m.at("yaw_rate_mean_rad_s"), -0.4, 1e-12);
  EXPECT_NEAR(m.at("yaw_rate_mae_rad_s"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("yaw_rate_filtered_mae_rad_s"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("tracking_filter_s"), 0.4, 1e-12);  // one stride
  EXPECT_NEAR(m.at("forward_speed_mean_m_s"), 0.6, 1e-5);
  EXPECT_NEAR(m.at("turning_radius_m"), 1.5, 1e-6);
  EXPECT_NEAR(m.at("turning_radius_path_m"), 1.5, 1e-5);
  EXPECT_NEAR(m.at("turning_swept_angle_rad"), -4.0, 1e-9);
  EXPECT_NEAR(m.at("turning_curvature_1_m"), -1 / 1.5, 1e-5);
  EXPECT_NEAR(m.at("base_roll_rms_rad"), 0.0, 1e-12);
  EXPECT_NEAR(m.at("distance_xy_m"), 6.0, 1e-4);
  EXPECT_NEAR(m.at("distance_made_good_m"), 6.0, 1e-4);
  EXPECT_NEAR(m.at("mech_power_mean_w"), 9.0, 1e-9);
  EXPECT_NEAR(m.at("cost_of_transport"), 9.0 * 10.0 / (2.5 * 9.81 * 6.0), 1e-4);
  EXPECT_NEAR(m.at("waist_angle_range_rad"), 0.4, 1e-9);
  EXPECT_EQ(GaitTypeFromCode(m.at("gait_code")), GaitType::kTrot);
  EXPECT_NEAR(m.at("gait_period_s"), 0.4, 1e-9);
  EXPECT_NEAR(m.at("duty_factor_hl"), 0.6, 0.02);
  EXPECT_NEAR(m.at("phase_offset_fr_cycle"), 0.5, 0.02);
}

TEST(ComputeMetrics, ErrorsOfTheWindowMeans) {
  Trajectory traj = Solo9Turn();
  for (auto& s : traj.samples) {
    s.cmd_vx_m_s = 0.7;            // 0.1 m/s faster than the base goes
    s.cmd_yaw_rate_rad_s = -0.25;  // 0.15 rad/s less than it turns
  }
  const auto m = ComputeMetrics(traj, {});
  EXPECT_NEAR(m.at("forward_speed_error_m_s"), 0.1, 1e-5);  // 20 ms chords: 0.6 · 0.999997
  EXPECT_NEAR(m.at("yaw_rate_error_rad_s"), 0.15, 1e-12);
  EXPECT_NEAR(ComputeMetrics(Solo9Turn(), {}).at("yaw_rate_error_rad_s"), 0.0, 1e-12);
}

TEST(ComputeMetrics, GaitMatchAgainstThePolicysGait) {
  MetricOptions o;
  o.expected_gait = "trot";
  EXPECT_EQ(ComputeMetrics(Solo9Turn(), o).at("gait_match"), 1.0);
  o.expected_gait = "leap";  // a bound was expected, the feet trot
  EXPECT_EQ(ComputeMetrics(Solo9Turn(), o).at("gait_match"), 0.0);
  o.expected_gait = "none";  // no expectation (pd_hold)
  EXPECT_TRUE(std::isnan(ComputeMetrics(Solo9Turn(), o).at("gait_match")));
  EXPECT_TRUE(std::isnan(ComputeMetrics(Solo9Turn(), {}).at("gait_match")));
}

TEST(ComputeMetrics, StandingRobot) {
  const auto m = ComputeMetrics(MakeTrajectory(15.0), {});
  EXPECT_EQ(m.at("foot_slip_m_s"), 0.0);
  EXPECT_EQ(GaitTypeFromCode(m.at("gait_code")), GaitType::kStand);
  EXPECT_EQ(m.at("yaw_rate_mae_rad_s"), 0.0);
  EXPECT_EQ(m.at("distance_xy_m"), 0.0);
  EXPECT_TRUE(std::isnan(m.at("turning_radius_m")));     // a point has no circle
  EXPECT_TRUE(std::isnan(m.at("cost_of_transport")));    // nor a cost per metre
  EXPECT_TRUE(std::isnan(m.at("waist_angle_rms_rad")));  // no waist
  EXPECT_TRUE(std::isnan(m.at("gait_period_s")));
}

TEST(ComputeMetrics, EpisodeThatFellBeforeTheWindow) {
  Trajectory traj = Solo9Turn();
  traj.samples.resize(151);  // fell at 3 s
  traj.end_time_s = traj.samples.back().t_s;
  traj.status = core::EpisodeStatus::kFell;
  const auto m = ComputeMetrics(traj, {});
  EXPECT_EQ(m.at("survived"), 0.0);
  EXPECT_NEAR(m.at("end_time_s"), 3.0, 1e-9);
  for (const MetricInfo& info : MetricCatalog()) {
    if (info.name == "survived" || info.name == "end_time_s") continue;
    EXPECT_TRUE(std::isnan(m.at(info.name))) << info.name;
  }
  // an earlier window makes them apply again
  MetricOptions early;
  early.steady_start_s = 1.0;
  EXPECT_NEAR(ComputeMetrics(traj, early).at("yaw_rate_mean_rad_s"), -0.4, 1e-12);
}

}  // namespace
}  // namespace solobench::metrics

#include "metrics/turning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

std::vector<Eigen::Vector2d> Arc(const Eigen::Vector2d& center, double radius, double from_rad,
                                 double to_rad, int n) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double a = from_rad + (to_rad - from_rad) * i / (n - 1);
    points.push_back(center + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

std::vector<Eigen::Vector2d> AddNoise(std::vector<Eigen::Vector2d> points, double sigma_m,
                                      unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  for (auto& p : points) p += Eigen::Vector2d(noise(rng), noise(rng));
  return points;
}

TEST(FitCircle, ExactCircle) {
  const CircleFit fit = FitCircle(Arc({2.0, -1.0}, 1.5, 0.3, 4.0, 200));
  EXPECT_FALSE(fit.straight);
  EXPECT_NEAR(fit.radius_m, 1.5, 1e-9);
  EXPECT_NEAR(fit.center_W.x(), 2.0, 1e-9);
  EXPECT_NEAR(fit.center_W.y(), -1.0, 1e-9);
  EXPECT_NEAR(fit.rms_residual_m, 0.0, 1e-9);
}

TEST(FitCircle, NoisyCircleWithinOneCentimetre) {
  const auto points = AddNoise(Arc({0.5, 0.5}, 1.5, 0.0, 4.0, 500), 0.01, 7);
  const CircleFit fit = FitCircle(points);
  EXPECT_NEAR(fit.radius_m, 1.5, 0.01);
  EXPECT_NEAR((fit.center_W - Eigen::Vector2d(0.5, 0.5)).norm(), 0.0, 0.01);
  EXPECT_NEAR(fit.rms_residual_m, 0.01, 0.003);  // residuals are the noise
}

TEST(FitCircle, GeometricRefinementImprovesOnKasaForAShortNoisyArc) {
  // a quarter circle with 2 cm noise: Kåsa's fit is biased, Gauss–Newton must not do worse
  const auto points = AddNoise(Arc({0, 0}, 1.5, 0.0, std::numbers::pi / 2, 100), 0.02, 3);
  const CircleFit algebraic = FitCircleAlgebraic(points);
  const CircleFit geometric = FitCircle(points);
  EXPECT_EQ(algebraic.iterations, 0);
  EXPECT_GT(geometric.iterations, 0);
  EXPECT_NE(geometric.radius_m, algebraic.radius_m);
  EXPECT_LT(geometric.rms_residual_m, algebraic.rms_residual_m);
  EXPECT_NEAR(geometric.radius_m, 1.5, 0.05);
}

TEST(FitCircle, StraightPathIsFlaggedWithInfiniteRadius) {
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 100; ++i)
    line.push_back(Eigen::Vector2d(3.0, -2.0) + 0.05 * i * Eigen::Vector2d(0.6, 0.8));
  for (const CircleFit& fit : {FitCircle(line), FitCircleAlgebraic(line)}) {
    EXPECT_TRUE(fit.straight);
    EXPECT_TRUE(std::isinf(fit.radius_m));
    EXPECT_GT(fit.radius_m, 0);
    EXPECT_TRUE(std::isnan(fit.center_W.x()));
    EXPECT_NEAR(fit.rms_residual_m, 0.0, 1e-9);
  }
}

TEST(FitCircle, NaNWithoutEnoughDistinctPoints) {
  const std::vector<std::vector<Eigen::Vector2d>> degenerate = {
      {}, {{0, 0}, {1, 1}}, std::vector<Eigen::Vector2d>(10, Eigen::Vector2d(1, 2))};
  for (const auto& points : degenerate) {
    const CircleFit fit = FitCircle(points);
    EXPECT_FALSE(fit.straight) << points.size();
    EXPECT_TRUE(std::isnan(fit.radius_m)) << points.size();
    EXPECT_TRUE(std::isnan(fit.rms_residual_m)) << points.size();
  }
}

TEST(Turning, PaperTurnGivesRadiusOnePointFive) {
  // Fig. 5: 0.6 m/s forward at −0.4 rad/s, so a clockwise circle of 1.5 m
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    synthetic::OnCircle(s, 0.6, -0.4, {1.0, 2.0});
  });
  const TurningMetrics m = ComputeTurning(traj, 5.0);
  EXPECT_TRUE(m.circle);
  EXPECT_NEAR(m.radius_m, 1.5, 1e-6);
  EXPECT_NEAR(m.swept_angle_rad, -4.0, 1e-9);
  // the path is the polygon of 20 ms chords: 2 sin(θ/2)/θ of the arc
  const double chord = std::sin(0.004) / 0.004;
  EXPECT_NEAR(m.path_length_m, 6.0 * chord, 1e-9);
  EXPECT_NEAR(m.radius_path_m, 1.5 * chord, 1e-9);
  EXPECT_NEAR(m.curvature_1_m, -1 / (1.5 * chord), 1e-9);
  EXPECT_NEAR(m.fit.center_W.x(), 1.0, 1e-6);
  EXPECT_NEAR(m.fit.center_W.y(), 2.0, 1e-6);
  EXPECT_NEAR(m.fit_rms_m, 0.0, 1e-6);
}

TEST(Turning, LeftTurnHasPositiveCurvature) {
  const Trajectory traj =
      MakeTrajectory(15.0, [](TrajectorySample& s) { synthetic::OnCircle(s, 0.5, 0.25); });
  const TurningMetrics m = ComputeTurning(traj, 5.0);
  EXPECT_NEAR(m.curvature_1_m, 0.5, 1e-5);
  EXPECT_NEAR(m.swept_angle_rad, 2.5, 1e-9);
  EXPECT_NEAR(m.radius_m, 2.0, 1e-6);
}

TEST(Turning, StraightWalkHasZeroCurvatureAndNoRadius) {
  const Trajectory traj =
      MakeTrajectory(15.0, [](TrajectorySample& s) { s.p_WR.x() = 0.5 * s.t_s; });
  const TurningMetrics m = ComputeTurning(traj, 5.0);
  EXPECT_TRUE(m.fit.straight);
  EXPECT_FALSE(m.circle);
  EXPECT_TRUE(std::isnan(m.radius_m));
  EXPECT_TRUE(std::isnan(m.radius_path_m));
  EXPECT_EQ(m.curvature_1_m, 0.0);
  EXPECT_EQ(m.swept_angle_rad, 0.0);
}

// A straight-commanded push episode: the heading wanders by a few tenths of a radian and the
// path bends with it. A circle can be fitted through it; it is not a turn.
TEST(Turning, WanderingStraightPathGivesNoRadius) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    // a quarter-circle of 0.15 m radius swept by 0.6 rad, then straight on
    const double u = std::min(std::max(s.t_s - 6.0, 0.0), 1.0);
    const double yaw = 0.6 * u;
    const double r = 0.15;
    s.p_WR.head<2>() = Eigen::Vector2d(r * std::sin(yaw), r * (1 - std::cos(yaw)));
    s.p_WR.head<2>() +=
        std::max(s.t_s - 7.0, 0.0) * 0.1 * Eigen::Vector2d(std::cos(0.6), std::sin(0.6));
    synthetic::Heading(s, yaw, 0);
  });
  const TurningMetrics m = ComputeTurning(traj, 5.0);
  EXPECT_NEAR(m.swept_angle_rad, 0.6, 1e-9);
  EXPECT_TRUE(std::isnan(m.radius_m));       // swept 0.6 rad < π/2
  EXPECT_TRUE(std::isnan(m.radius_path_m));  // likewise
  EXPECT_NEAR(m.curvature_1_m, 0.6 / m.path_length_m, 1e-12);
  EXPECT_TRUE(std::isfinite(m.fit.radius_m));  // the fit itself exists, for plots
}

// A loop whose centre drifts at 0.15 m/s (a slope, a push): the path sweeps plenty of heading
// but is no circle, so the fitted radius is withheld; path length over heading still gives
// the mean radius of curvature, between that of the loop at (v − drift) and at (v + drift).
TEST(Turning, DriftingLoopHasAPathRadiusButNoFit) {
  constexpr double kV = 0.6, kRate = -0.4, kDrift = 0.15;
  const Trajectory traj = MakeTrajectory(15.0, [&](TrajectorySample& s) {
    synthetic::OnCircle(s, kV, kRate);
    s.p_WR.x() += kDrift * s.t_s;
  });
  const TurningMetrics m = ComputeTurning(traj, 5.0);
  EXPECT_NEAR(m.swept_angle_rad, -4.0, 1e-9);
  EXPECT_FALSE(m.circle);
  EXPECT_TRUE(std::isnan(m.radius_m));
  EXPECT_GT(m.fit_rms_m, kMaxFitResidualRatio * m.fit.radius_m);
  EXPECT_GT(m.radius_path_m, (kV - kDrift) / 0.4);
  EXPECT_LT(m.radius_path_m, (kV + kDrift) / 0.4);
}

// An inward spiral (radius 1.5 m → 0.5 m over the window's 1.6 turns) also sweeps heading
// without being a circle: its best circle misses it by 28 % of the radius (RMS).
TEST(Turning, SpiralIsNoCircle) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    const double yaw = -1.0 * s.t_s;
    const double r = 2.0 - 0.1 * s.t_s;
    s.p_WR.head<2>() = r * Eigen::Vector2d(std::sin(-yaw), std::cos(-yaw));
    synthetic::Heading(s, yaw, -1.0);
  });
  const TurningMetrics m = ComputeTurning(traj, 5.0);
  EXPECT_NEAR(m.swept_angle_rad, -10.0, 1e-9);
  EXPECT_GT(m.fit_rms_m, 0.25 * m.fit.radius_m);
  EXPECT_TRUE(std::isnan(m.radius_m));
  EXPECT_GT(m.radius_path_m, 0.5);
  EXPECT_LT(m.radius_path_m, 1.5);
}

TEST(Turning, NaNWhenStandingOrEndedEarly) {
  for (const Trajectory& traj : {MakeTrajectory(15.0), MakeTrajectory(4.0)}) {
    const TurningMetrics m = ComputeTurning(traj, 5.0);
    EXPECT_TRUE(std::isnan(m.radius_m));
    EXPECT_TRUE(std::isnan(m.curvature_1_m));
    EXPECT_TRUE(std::isnan(m.swept_angle_rad));
    EXPECT_TRUE(std::isnan(m.fit_rms_m));
  }
  EXPECT_THROW(AnalyzeTurn({{0, 0}, {1, 0}, {2, 0}}, {0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::metrics

namespace solobench::metrics {
namespace {

// A standing robot sways by millimetres: a circle through that noise would claim a radius.
TEST(Turning, NaNForASwayingRobotButNotForAShortRealArc) {
  const Trajectory sway = synthetic::MakeTrajectory(15.0, [](TrajectorySample& s) {
    s.p_WR.x() = 0.002 * std::sin(3.0 * s.t_s);
    s.p_WR.y() = 0.002 * std::cos(2.0 * s.t_s);
  });
  EXPECT_TRUE(std::isnan(ComputeTurning(sway, 5.0).radius_m));
  EXPECT_TRUE(std::isnan(ComputeTurning(sway, 5.0).curvature_1_m));
  // 0.2 m of a 0.1 m circle in the window (two radians) is a turn
  const Trajectory arc = synthetic::MakeTrajectory(15.0, [](TrajectorySample& s) {
    const double a = 0.2 * std::max(0.0, s.t_s - 5.0);
    s.p_WR.x() = 0.1 * std::sin(a);
    s.p_WR.y() = 0.1 * (1.0 - std::cos(a));
    synthetic::Heading(s, a, 0);
  });
  EXPECT_NEAR(ComputeTurning(arc, 5.0).radius_m, 0.1, 1e-6);
}

}  // namespace
}  // namespace solobench::metrics

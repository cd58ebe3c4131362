// Turning: a circle fitted to the base's xy path over the steady window (the paper's Fig. 5(a–c)
// compares turning radii of solo8, solo9 and solo12 at 0.6 m/s and −0.4 rad/s).
//
// The fit is least squares in two steps: Kåsa's algebraic fit (linear, closed form, biased
// towards small radii on short noisy arcs) gives the start for Gauss–Newton on the geometric
// residuals |p − c| − r, which is the fit reported.
//
// A straight path has no finite circle: the fit then says straight = true, radius_m = +inf,
// center_W = NaN and rms_residual_m is the RMS distance to the best-fit line; the metrics
// report turning_radius_m = +inf and turning_curvature_1_m = 0. Too few points (< 3) or points
// that do not spread (a robot standing still) give NaN everywhere and straight = false.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <span>
#include <vector>

#include "metrics/trajectory.h"

namespace solobench::metrics {

struct CircleFit {
  Eigen::Vector2d center_W = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double radius_m = std::numeric_limits<double>::quiet_NaN();        // +inf when straight
  double rms_residual_m = std::numeric_limits<double>::quiet_NaN();  // distance to the fit
  bool straight = false;  // the points lie on a line as far as the fit can tell
  int iterations = 0;     // Gauss–Newton iterations taken; 0 for the algebraic fit
};

// Kåsa's algebraic fit alone: minimizes Σ (|p − c|² − r²)².
CircleFit FitCircleAlgebraic(const std::vector<Eigen::Vector2d>& points_W);

// The geometric fit: minimizes Σ (|p − c| − r)², started from FitCircleAlgebraic.
CircleFit FitCircle(const std::vector<Eigen::Vector2d>& points_W);

// The root's xy positions, one per sample, m.
std::vector<Eigen::Vector2d> BasePathXY(std::span<const TrajectorySample> samples);

struct TurningMetrics {
  double radius_m = std::numeric_limits<double>::quiet_NaN();  // fit.radius_m
  // Signed 1 / radius: positive turning left (counter-clockwise seen from above, positive yaw
  // rate), 0 when straight. Averages over repeats where radii cannot (a straight run's +inf).
  double curvature_1_m = std::numeric_limits<double>::quiet_NaN();
  double fit_rms_m = std::numeric_limits<double>::quiet_NaN();  // fit.rms_residual_m
  CircleFit fit;  // for plots: centre and radius over the path
};

// The fit of the base path over the steady window [steady_start_s, end]; NaN when the window
// holds fewer than 3 samples.
// Below this base path length in the window (m) the turning metrics are NaN: standing and
// swaying paths are noise, not turns.
inline constexpr double kMinTurningPathLength_m = 0.1;

TurningMetrics ComputeTurning(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

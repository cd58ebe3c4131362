// Turning: a circle fitted to the base's xy path over the steady window (the paper's Fig. 5(a–c)
// compares turning radii of solo8, solo9 and solo12 at 0.6 m/s and −0.4 rad/s).
//
// The fit is least squares in two steps: Kåsa's algebraic fit (linear, closed form, biased
// towards small radii on short noisy arcs) gives the start for Gauss–Newton on the geometric
// residuals |p − c| − r, which is the fit reported.
//
// A straight path has no finite circle: the fit then says straight = true, radius_m = +inf,
// center_W = NaN and rms_residual_m is the RMS distance to the best-fit line. Too few points
// (< 3) or points that do not spread (a robot standing still) give NaN everywhere and
// straight = false. The metrics report a fitted radius only through the gates below.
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

// The gates a fitted circle must pass before its radius is reported: a path that sweeps less
// heading than this is not a turn (a straight-commanded push episode wanders by a few tenths
// of a radian; a quarter turn already fixes a circle well) ...
inline constexpr double kMinSweptAngle_rad = 1.5707963267948966;  // π/2
// ... and a path further from its circle than this fraction of the radius (RMS) is no circle
// (a spiral, a drifting loop, a fall).
inline constexpr double kMaxFitResidualRatio = 0.1;
// Below this base path length in the window (m) the turning metrics are NaN: standing and
// swaying paths are noise, not turns.
inline constexpr double kMinTurningPathLength_m = 0.1;

struct TurningMetrics {
  // The fitted circle's radius, m, when the path passes both gates; NaN otherwise ("none").
  double radius_m = std::numeric_limits<double>::quiet_NaN();
  // Path length / |heading change|, m, when the heading changed by kMinSweptAngle_rad or more:
  // the mean radius of curvature, which stays meaningful when the circle drifts.
  double radius_path_m = std::numeric_limits<double>::quiet_NaN();
  // Signed heading change / path length, 1/m: + turning left (counter-clockwise seen from
  // above), about 0 when straight. Defined for every path of kMinTurningPathLength_m or more,
  // and averages over episodes where radii cannot.
  double curvature_1_m = std::numeric_limits<double>::quiet_NaN();
  double swept_angle_rad = std::numeric_limits<double>::quiet_NaN();  // signed heading change
  double path_length_m = std::numeric_limits<double>::quiet_NaN();    // xy, over the window
  double fit_rms_m = std::numeric_limits<double>::quiet_NaN();        // fit.rms_residual_m
  bool circle = false;  // the fit passed the gates: radius_m is fit.radius_m
  CircleFit fit;        // for plots: centre and radius over the path, gated or not
};

// The turn of an xy path whose base headings (rad, unwrapped: UnwrapAngles) are known at the
// same samples. The one place the gates are applied: ComputeTurning and the path plots use it.
TurningMetrics AnalyzeTurn(const std::vector<Eigen::Vector2d>& path_W,
                           const std::vector<double>& heading_rad);

// AnalyzeTurn over the steady window [steady_start_s, end]; NaN when the window holds fewer
// than 3 samples.
TurningMetrics ComputeTurning(const Trajectory& trajectory, double steady_start_s);

}  // namespace solobench::metrics

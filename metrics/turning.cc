#include "metrics/turning.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/tracking.h"
#include "metrics/window.h"

namespace solobench::metrics {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A radius this many times the path's spread bends the path by less than rounding noise.
constexpr double kStraightRadius = 1e6;  // in normalized units (see Normalized)
// Relative singular value below which Kåsa's system is rank deficient: collinear points.
constexpr double kRankTolerance = 1e-10;
constexpr int kMaxIterations = 100;
constexpr double kStepTolerance = 1e-12;  // relative to the radius, normalized units
constexpr double kCostTolerance = 1e-15;  // relative decrease of the summed squared residuals
constexpr int kMaxStepHalvings = 30;

// Points centred on their mean and scaled to unit RMS spread, so that the fits' conditioning
// does not depend on where in the world the path lies or how large it is.
struct Normalized {
  std::vector<Eigen::Vector2d> u;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double scale = 0;  // RMS distance of the points from their mean, m
};

Normalized Normalize(const std::vector<Eigen::Vector2d>& points) {
  Normalized n;
  for (const auto& p : points) n.mean += p;
  n.mean /= static_cast<double>(points.size());
  double ss = 0;
  for (const auto& p : points) ss += (p - n.mean).squaredNorm();
  n.scale = std::sqrt(ss / static_cast<double>(points.size()));
  if (!(n.scale > 0) || !std::isfinite(n.scale)) return n;
  for (const auto& p : points) n.u.push_back((p - n.mean) / n.scale);
  return n;
}

double SumSquaredResiduals(const std::vector<Eigen::Vector2d>& u, const Eigen::Vector2d& c,
                           double r) {
  double ss = 0;
  for (const auto& p : u) ss += std::pow((p - c).norm() - r, 2);
  return ss;
}

// RMS distance of the (centred) points to their principal axis.
double LineRms(const std::vector<Eigen::Vector2d>& u) {
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : u) cov += p * p.transpose();
  // the line's normal is the direction of least spread; project on it rather than take the
  // root of the smallest eigenvalue, whose rounding would show as 1e-8 of residual
  const Eigen::Vector2d normal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(0);
  double ss = 0;
  for (const auto& p : u) ss += std::pow(p.dot(normal), 2);
  return std::sqrt(ss / static_cast<double>(u.size()));
}

// Kåsa: |u|² + a·u + b = 0 solved for (a, b) by linear least squares; c = −a/2,
// r² = |c|² − b. False when the points are collinear.
bool Kasa(const std::vector<Eigen::Vector2d>& u, Eigen::Vector2d* c, double* r) {
  const int n = static_cast<int>(u.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) {
    A.row(i) << u[i].x(), u[i].y(), 1.0;
    rhs(i) = -u[i].squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sigma = svd.singularValues();
  if (sigma(2) < kRankTolerance * sigma(0)) return false;
  const Eigen::Vector3d x = svd.solve(rhs);
  *c = -0.5 * x.head<2>();
  const double r2 = c->squaredNorm() - x(2);
  if (!(r2 > 0)) return false;
  *r = std::sqrt(r2);
  return true;
}

// Gauss–Newton on the geometric residuals, the step halved until the cost does not rise (full
// steps can overshoot on short noisy arcs). Returns the iterations taken.
int GaussNewton(const std::vector<Eigen::Vector2d>& u, Eigen::Vector2d* c, double* r) {
  const int n = static_cast<int>(u.size());
  double cost = SumSquaredResiduals(u, *c, *r);
  for (int it = 0; it < kMaxIterations; ++it) {
    // residuals and their Jacobian in (cx, cy, r)
    Eigen::MatrixXd J(n, 3);
    Eigen::VectorXd residual(n);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d d = u[i] - *c;
      const double dist = d.norm();
      const Eigen::Vector2d dir = dist > 0 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d::Zero();
      J.row(i) << -dir.x(), -dir.y(), -1.0;
      residual(i) = dist - *r;
    }
    const Eigen::Vector3d step = J.colPivHouseholderQr().solve(-residual);
    // take the longest step of 1, 1/2, 1/4, … that does not raise the cost
    const double cost_before = cost;
    double t = 1;
    int halvings = 0;
    double cost_try = SumSquaredResiduals(u, *c + step.head<2>(), *r + step(2));
    while (cost_try > cost && ++halvings < kMaxStepHalvings) {
      t *= 0.5;
      cost_try = SumSquaredResiduals(u, *c + t * step.head<2>(), *r + t * step(2));
    }
    if (cost_try > cost) return it + 1;  // no step helps: at the minimum
    *c += t * step.head<2>();
    *r += t * step(2);
    cost = cost_try;
    // converged: the step or the cost change is down to rounding
    const bool tiny_step = t * step.norm() < kStepTolerance * (1 + std::abs(*r));
    const bool flat = cost_before - cost <= kCostTolerance * cost_before;
    if (tiny_step || flat) return it + 1;
  }
  return kMaxIterations;
}

CircleFit Straight(const Normalized& n) {
  CircleFit fit;
  fit.straight = true;
  fit.radius_m = kInf;
  fit.rms_residual_m = n.scale * LineRms(n.u);
  return fit;
}

CircleFit Fit(const std::vector<Eigen::Vector2d>& points, bool geometric) {
  if (points.size() < 3) return {};
  const Normalized n = Normalize(points);
  if (n.u.empty()) return {};  // the points do not spread: no circle, no line
  Eigen::Vector2d c;
  double r = 0;
  if (!Kasa(n.u, &c, &r) || r > kStraightRadius) return Straight(n);
  CircleFit fit;
  if (geometric) fit.iterations = GaussNewton(n.u, &c, &r);
  r = std::abs(r);
  if (r > kStraightRadius) return Straight(n);
  fit.center_W = n.mean + n.scale * c;
  fit.radius_m = n.scale * r;
  fit.rms_residual_m =
      n.scale * std::sqrt(SumSquaredResiduals(n.u, c, r) / static_cast<double>(n.u.size()));
  return fit;
}

}  // namespace

CircleFit FitCircleAlgebraic(const std::vector<Eigen::Vector2d>& points_W) {
  return Fit(points_W, /*geometric=*/false);
}

CircleFit FitCircle(const std::vector<Eigen::Vector2d>& points_W) {
  return Fit(points_W, /*geometric=*/true);
}

std::vector<Eigen::Vector2d> BasePathXY(std::span<const TrajectorySample> samples) {
  std::vector<Eigen::Vector2d> path;
  path.reserve(samples.size());
  for (const TrajectorySample& s : samples) path.push_back(s.p_WR.head<2>());
  return path;
}

TurningMetrics AnalyzeTurn(const std::vector<Eigen::Vector2d>& path_W,
                           const std::vector<double>& heading_rad) {
  if (heading_rad.size() != path_W.size())
    throw std::invalid_argument("AnalyzeTurn: " + std::to_string(heading_rad.size()) +
                                " headings for " + std::to_string(path_W.size()) + " points");
  TurningMetrics m;
  if (path_W.size() < 3) return m;
  // a robot that stands or sways traces millimetres of noise: a circle through it says nothing
  double length = 0;
  for (size_t i = 0; i + 1 < path_W.size(); ++i) length += (path_W[i + 1] - path_W[i]).norm();
  if (length < kMinTurningPathLength_m) return m;
  m.path_length_m = length;
  m.swept_angle_rad = heading_rad.back() - heading_rad.front();
  m.curvature_1_m = m.swept_angle_rad / length;
  const bool turned = std::abs(m.swept_angle_rad) >= kMinSweptAngle_rad;
  if (turned) m.radius_path_m = length / std::abs(m.swept_angle_rad);
  m.fit = FitCircle(path_W);
  m.fit_rms_m = m.fit.rms_residual_m;
  m.circle = turned && !m.fit.straight && std::isfinite(m.fit.radius_m) &&
             m.fit.rms_residual_m <= kMaxFitResidualRatio * m.fit.radius_m;
  if (m.circle) m.radius_m = m.fit.radius_m;
  return m;
}

TurningMetrics ComputeTurning(const Trajectory& trajectory, double steady_start_s) {
  const auto window = SteadyWindow(trajectory, steady_start_s);
  return AnalyzeTurn(BasePathXY(window), UnwrappedHeading(window));
}

}  // namespace solobench::metrics

#include "metrics/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace solobench::metrics {

double Mean(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double StdDev(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  if (x.size() == 1) return 0.0;
  const double m = Mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double Quantile(std::vector<double> x, double p) {
  if (x.empty()) return kNaN;
  if (!(p >= 0 && p <= 1)) throw std::invalid_argument("Quantile: p must be in [0, 1]");
  std::sort(x.begin(), x.end());
  const double pos = p * static_cast<double>(x.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  if (i + 1 >= x.size()) return x.back();
  return x[i] + (pos - static_cast<double>(i)) * (x[i + 1] - x[i]);
}

double Median(std::vector<double> x) { return Quantile(std::move(x), 0.5); }

double Min(const std::vector<double>& x) {
  return x.empty() ? kNaN : *std::min_element(x.begin(), x.end());
}

double Max(const std::vector<double>& x) {
  return x.empty() ? kNaN : *std::max_element(x.begin(), x.end());
}

}  // namespace solobench::metrics

namespace solobench::metrics {

double NormalQuantile(double p) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("NormalQuantile: p must be in (0, 1)");
  // Acklam's rational approximations: a central one and one for each tail
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x;
  if (p < kLow || p > 1 - kLow) {
    const double q = std::sqrt(-2 * std::log(p < kLow ? p : 1 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (p > 1 - kLow) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  // one Halley step on Φ(x) − p, Φ from erfc (accurate in both tails)
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

RateInterval WilsonInterval(long k, long n, double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("WilsonInterval: confidence must be in (0, 1)");
  if (n < 0 || k < 0 || k > n)
    throw std::invalid_argument("WilsonInterval: expected 0 <= k <= n, got k = " +
                                std::to_string(k) + ", n = " + std::to_string(n));
  if (n == 0) return {};
  const double z = NormalQuantile(1 - (1 - confidence) / 2), z2 = z * z;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denom = 1 + z2 / nn;
  const double centre = (p + z2 / (2 * nn)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / denom;
  // at k = 0 and k = n the bound is exactly 0 or 1; rounding would leave it a hair inside
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

namespace {
std::pair<double, double> ResultantCycle(const std::vector<double>& x) {
  double s = 0, c = 0;
  for (double v : x) {
    s += std::sin(2 * M_PI * v);
    c += std::cos(2 * M_PI * v);
  }
  return {s / static_cast<double>(x.size()), c / static_cast<double>(x.size())};
}
}  // namespace

double CircularMeanCycle(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  const auto [s, c] = ResultantCycle(x);
  const double m = std::atan2(s, c) / (2 * M_PI);
  const double wrapped = m < 0 ? m + 1 : m;
  return wrapped < 1 ? wrapped : 0.0;  // −1e-17 + 1 rounds to 1: that phase is 0
}

double CircularStdCycle(const std::vector<double>& x) {
  if (x.size() < 2) return kNaN;
  const auto [s, c] = ResultantCycle(x);
  const double R = std::min(1.0, std::hypot(s, c));
  return std::sqrt(-2 * std::log(R)) / (2 * M_PI);
}

}  // namespace solobench::metrics

#include "metrics/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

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

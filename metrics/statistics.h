// Summary statistics: pure functions over samples. Used for aggregate tables over repeats and
// for benchmark figures (medians, since the shared machines are noisy).
#pragma once

#include <limits>
#include <vector>

namespace solobench::metrics {

// What a metric or statistic is when it has nothing to measure.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Mean(const std::vector<double>& x);    // NaN for no samples
double StdDev(const std::vector<double>& x);  // sample std (n − 1); 0 for one sample
double Median(std::vector<double> x);         // NaN for no samples
// Linear-interpolated quantile, p in [0, 1] (numpy's default "linear" method).
double Quantile(std::vector<double> x, double p);
double Min(const std::vector<double>& x);
double Max(const std::vector<double>& x);

}  // namespace solobench::metrics

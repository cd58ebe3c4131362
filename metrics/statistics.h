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

// The standard normal quantile: z with Φ(z) = p, p in (0, 1) (1.959964 for 0.975). Acklam's
// rational approximation refined by one Halley step on erfc: ~1e-15 relative.
double NormalQuantile(double p);

struct RateInterval {
  double low = kNaN, high = kNaN;  // fractions in [0, 1]
};
// Wilson's score interval for k successes in n trials at the given two-sided confidence:
// never collapses at 0 or n (3/3 at 95 %: [0.4385, 1]; 500/500: [0.9924, 1]). NaN bounds for
// n = 0; throws std::invalid_argument for k outside [0, n] or a confidence outside (0, 1).
RateInterval WilsonInterval(long k, long n, double confidence);

// Circular statistics of phases in cycles (period 1), NaN values not allowed: the mean
// direction in [0, 1), and the circular standard deviation sqrt(−2 ln R) / 2π in cycles
// (R the mean resultant length). NaN for no samples; the std is NaN for fewer than two.
double CircularMeanCycle(const std::vector<double>& x);
double CircularStdCycle(const std::vector<double>& x);

}  // namespace solobench::metrics

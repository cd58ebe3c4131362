// Statistical comparison of a run against a baseline: the core of regression checks (`solobench
// check`). Success rates are compared with a two-proportion test, continuous metrics over
// repeats with Welch's t test (the repeats of two runs need not share a variance), and single
// values with an absolute/relative tolerance. Pure functions, no I/O; a p-value is reported
// two-sided with the sign of the difference beside it, so the caller decides which direction
// counts as a regression. Rates and p-values are fractions in [0, 1]; means, differences and
// tolerances are in the metric's own units.
#pragma once

#include <vector>

#include "metrics/statistics.h"

namespace solobench::metrics {

// Φ(z), the standard normal CDF, from erfc so that the lower tail keeps its relative accuracy
// (Φ(−10) ≈ 7.6e-24, not 0). NaN for NaN.
double NormalCdf(double z);

// The regularized incomplete beta function I_x(a, b) for x in [0, 1] and a, b > 0, from its
// continued fraction evaluated by the modified Lentz method (the form that converges fast on the
// side of x < (a + 1) / (a + b + 2); the other side by I_x(a, b) = 1 − I_{1−x}(b, a)). Relative
// error against mpmath: < 1e-13 for a, b <= 10, < 1e-12 up to 300, ~5e-12 at 2000 (the lgamma
// terms of B(a, b) cancel). NaN for a NaN argument; throws std::invalid_argument for x outside
// [0, 1] or a, b <= 0.
double RegularizedIncompleteBeta(double x, double a, double b);

// The CDF of Student's t distribution with df > 0 degrees of freedom (real df, as Welch's test
// needs), via I_x(df / 2, 1 / 2); df = +inf is the normal distribution. The lower tail keeps its
// relative accuracy (within ~4e-12 of mpmath out to df = 5000), the upper tail absolute accuracy
// (it is 1 − the lower one): two-sided p-values should be taken as 2 · StudentTCdf(−|t|, df). NaN
// for a NaN t or df; throws std::invalid_argument for df <= 0.
double StudentTCdf(double t, double df);

// The quantile of Student's t: t with StudentTCdf(t, df) = p, p in (0, 1), by bisection on the
// CDF to ~1e-15, so ~3e-12 relative from the CDF's own error (enough for confidence intervals; it
// runs once per comparison, so speed does not matter). The upper half comes from symmetry, so that
// the CDF is only evaluated where it has full relative accuracy. NaN for a NaN df; throws
// std::invalid_argument for p outside (0, 1) or df <= 0.
double StudentTQuantile(double p, double df);

// A comparison of two success rates k1/n1 (the candidate, say) and k2/n2 (the baseline).
struct ProportionTest {
  double p1 = kNaN, p2 = kNaN;               // the observed rates
  double diff = kNaN;                        // p1 − p2
  double z = kNaN;                           // the pooled-variance z statistic, sign of diff
  double p_value = kNaN;                     // two-sided
  RateInterval ci1, ci2;                     // Wilson intervals of p1 and p2
  double diff_low = kNaN, diff_high = kNaN;  // interval for p1 − p2 (Newcombe's hybrid score)
};

// The two-proportion z test under the null p1 = p2, with the pooled rate in the variance; the
// two-sided p-value from the normal distribution (the test is the uncorrected χ² test of the 2×2
// table). Each rate gets its Wilson interval at `confidence`, and the difference gets Newcombe's
// hybrid score interval (method 10 of Newcombe 1998, Stat. Med. 17:873) built from those two:
// unlike the Wald interval it stays inside [−1, 1] and keeps its coverage near rates of 0 and 1,
// where a robot's success rates live. n = 0 on either side: that rate and its interval are NaN,
// and so are diff, z, p_value and the difference interval. Both rates 0 or both 1 (pooled
// variance 0: nothing can tell them apart): z = 0, p_value = 1. Throws std::invalid_argument for
// k outside [0, n] (on either side) or a confidence outside (0, 1).
ProportionTest TwoProportionTest(long k1, long n1, long k2, long n2, double confidence);

// A comparison of the means of two samples a (the candidate) and b (the baseline).
struct MeanTest {
  double mean1 = kNaN, mean2 = kNaN;
  double diff = kNaN;                        // mean1 − mean2
  double t = kNaN;                           // Welch's t, sign of diff
  double df = kNaN;                          // Welch–Satterthwaite degrees of freedom (real)
  double p_value = kNaN;                     // two-sided
  double diff_low = kNaN, diff_high = kNaN;  // interval for mean1 − mean2 at the confidence
};

// Welch's unequal-variance t test of mean(a) = mean(b), with Welch–Satterthwaite degrees of
// freedom, the two-sided p-value from Student's t, and the interval diff ± t_q · se with t_q the
// t quantile at 1 − (1 − confidence) / 2. Fewer than 2 samples in either group: no variance, so
// t, df, p_value and the interval are NaN (the means, and diff, are still given where they
// exist). Both sample variances zero: the data show no spread, so the interval is [diff, diff]
// and df is NaN; equal means give t = 0, p_value = 1, different means t = ±inf (sign of diff),
// p_value = 0. A NaN sample makes every derived field NaN. Throws std::invalid_argument for a
// confidence outside (0, 1).
MeanTest WelchTest(const std::vector<double>& a, const std::vector<double>& b, double confidence);

// A sample as a baseline file keeps it: mean, sample standard deviation (n − 1; NaN below two
// values) and size.
struct SampleSummary {
  double mean = kNaN, std = kNaN;
  long n = 0;
};
// Welch's test from the two samples' summaries alone, the same numbers as WelchTest on the
// samples themselves. A NaN mean or std (with n >= 2) makes every derived field NaN.
MeanTest WelchTestFromSummary(const SampleSummary& a, const SampleSummary& b, double confidence);

// How far a single continuous value may move from its baseline, in the metric's units (abs) and
// as a fraction of |baseline| (rel). Both 0: exact equality.
struct Tolerance {
  double abs = 0, rel = 0;
};

// Whether |value − baseline| <= max(tol.abs, tol.rel · |baseline|): the larger of the two
// allowances wins, so an absolute floor keeps a relative tolerance meaningful near a baseline of
// 0. NaN means "not measured" (see kNaN): within only when both are NaN, since a metric that
// appears or disappears is a change. Equal values are always within, and an infinite value is
// within only of the same infinity. Throws std::invalid_argument for a negative or NaN tolerance.
bool WithinTolerance(double baseline, double value, const Tolerance& tol);

}  // namespace solobench::metrics

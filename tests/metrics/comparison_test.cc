#include "metrics/comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

// Reference values marked "scipy" were computed with SciPy 1.10.1 (Debian python3-scipy):
// scipy.stats.norm / scipy.stats.t / scipy.special.betainc / scipy.stats.ttest_ind; those marked
// "mpmath" with mpmath 1.2.1 at 40 digits (mp.betainc, mp.findroot on the t CDF). SciPy's t.ppf
// is only good to ~1e-9 for real df (t.ppf(0.995, 2.5) = 7.16372813402, whose t.cdf is
// 0.995 − 8e-12), so the quantiles are checked against mpmath.

namespace solobench::metrics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Comparison, NormalCdfKnownValues) {
  EXPECT_NEAR(NormalCdf(1.959964), 0.97500000090355765, 1e-15);  // scipy norm.cdf
  EXPECT_EQ(NormalCdf(0), 0.5);
  EXPECT_NEAR(NormalCdf(-1), 1 - NormalCdf(1), 1e-16);
  EXPECT_GT(NormalCdf(-10), 0.0);  // erfc keeps the lower tail: Φ(−10) ≈ 7.6e-24
  EXPECT_NEAR(NormalCdf(-10) / 7.6198530241605261e-24, 1, 1e-12);  // mpmath ncdf
  EXPECT_TRUE(std::isnan(NormalCdf(std::nan(""))));
}

TEST(Beta, RegularizedIncompleteBetaKnownValues) {
  // I_0.5(2, 3) = Σ_{j=2}^{4} C(4, j) / 16 = (6 + 4 + 1) / 16, exactly
  EXPECT_NEAR(RegularizedIncompleteBeta(0.5, 2, 3), 0.6875, 1e-14);
  // I_x(1, 1) = x; I_x(a, 1) = x^a
  EXPECT_NEAR(RegularizedIncompleteBeta(0.3, 1, 1), 0.3, 1e-15);
  EXPECT_NEAR(RegularizedIncompleteBeta(0.7, 3.5, 1), std::pow(0.7, 3.5), 1e-14);
  // scipy special.betainc(a, b, x), each side of the (a + 1) / (a + b + 2) switch
  EXPECT_NEAR(RegularizedIncompleteBeta(0.2, 0.5, 7.3), 0.92408998246178919, 1e-12);
  EXPECT_NEAR(RegularizedIncompleteBeta(0.9, 2.5, 1.5), 0.90211935705862023, 1e-12);
  EXPECT_NEAR(RegularizedIncompleteBeta(0.41, 200, 300), 0.67762816477217935, 1e-12);  // mpmath
  EXPECT_EQ(RegularizedIncompleteBeta(0, 2, 3), 0.0);
  EXPECT_EQ(RegularizedIncompleteBeta(1, 2, 3), 1.0);
}

TEST(Beta, RegularizedIncompleteBetaSymmetry) {
  for (double x : {0.01, 0.2, 0.5, 0.77, 0.999})
    for (auto [a, b] : {std::pair{2.0, 3.0}, std::pair{0.5, 4.5}, std::pair{12.5, 0.5}})
      EXPECT_NEAR(RegularizedIncompleteBeta(x, a, b), 1 - RegularizedIncompleteBeta(1 - x, b, a),
                  1e-13)
          << "x = " << x << ", a = " << a << ", b = " << b;
}

TEST(Beta, RegularizedIncompleteBetaRejectsBadArguments) {
  EXPECT_THROW(RegularizedIncompleteBeta(1.5, 2, 3), std::invalid_argument);
  EXPECT_THROW(RegularizedIncompleteBeta(0.5, 0, 3), std::invalid_argument);
  EXPECT_THROW(RegularizedIncompleteBeta(0.5, 2, -1), std::invalid_argument);
  EXPECT_TRUE(std::isnan(RegularizedIncompleteBeta(std::nan(""), 2, 3)));
}

TEST(StudentT, CdfKnownValues) {
  // the two-sided 95 % critical value for df = 10 in every t table; scipy t.cdf
  EXPECT_NEAR(StudentTCdf(2.228138852, 10), 0.97500000000058173, 1e-12);
  // df = 1 is the Cauchy distribution: 1/2 + atan(t)/π, so t = 1 gives 3/4 exactly
  EXPECT_NEAR(StudentTCdf(1.0, 1), 0.75, 1e-15);
  EXPECT_NEAR(StudentTCdf(-3.0, 1), 0.5 + std::atan(-3.0) / M_PI, 1e-15);
  // df = 2 in closed form: 1/2 + t / (2 sqrt(2 + t²))
  EXPECT_NEAR(StudentTCdf(0.7, 2), 0.5 + 0.7 / (2 * std::sqrt(2 + 0.49)), 1e-15);
  // real df, as Welch's test produces; scipy t.cdf
  EXPECT_NEAR(StudentTCdf(2.0, 3.5), 0.93693073871204324, 1e-12);
  EXPECT_NEAR(StudentTCdf(-0.3, 7.25), 0.38629841688197364, 1e-12);
  EXPECT_NEAR(StudentTCdf(1e-3, 30), 0.50039563211675753, 1e-14);
  // the far lower tail keeps its relative accuracy; scipy t.sf(50, 4)
  EXPECT_NEAR(StudentTCdf(-50, 4) / 4.7872268284848463e-07, 1, 1e-11);
  EXPECT_EQ(StudentTCdf(0, 5), 0.5);
}

// Large df with |t| < sqrt(df) is still far in the tail: a form that computes 1/2 − P(|T| < |t|)
// there loses ~5 digits (it gave 6.5653e-13 for the second value). References by mpmath.
TEST(StudentT, CdfLowerTailAtLargeDf) {
  EXPECT_NEAR(StudentTCdf(-5, 5000) / 2.9644737295606599e-7, 1, 1e-11);
  EXPECT_NEAR(StudentTCdf(-7.9, 123.4) / 6.5654135971353358e-13, 1, 1e-11);
  EXPECT_NEAR(StudentTQuantile(1e-12, 123.4), -7.8208905549795152, 1e-11);
}

TEST(StudentT, CdfLimits) {
  EXPECT_EQ(StudentTCdf(kInf, 3), 1.0);
  EXPECT_EQ(StudentTCdf(-kInf, 3), 0.0);
  EXPECT_EQ(StudentTCdf(1.3, kInf), NormalCdf(1.3));
  EXPECT_NEAR(StudentTCdf(1.3, 1e6), NormalCdf(1.3), 1e-6);  // converges to the normal
  EXPECT_TRUE(std::isnan(StudentTCdf(std::nan(""), 3)));
  EXPECT_TRUE(std::isnan(StudentTCdf(1, std::nan(""))));
  EXPECT_THROW(StudentTCdf(1, 0), std::invalid_argument);
  EXPECT_THROW(StudentTCdf(1, -2), std::invalid_argument);
}

TEST(StudentT, QuantileKnownValues) {
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.2281388519862747, 1e-12);    // mpmath
  EXPECT_NEAR(StudentTQuantile(0.995, 2.5), 7.1637281389487855, 1e-11);   // mpmath
  EXPECT_NEAR(StudentTQuantile(0.025, 2.5), -3.5746548420036832, 1e-11);  // mpmath
  EXPECT_NEAR(StudentTQuantile(0.75, 1), 1.0, 1e-12);                     // Cauchy
  // Cauchy far tail: tan(π (p − 1/2)) ≈ −3.18e7, by mpmath
  EXPECT_NEAR(StudentTQuantile(1e-8, 1) / -31830988.618379057, 1, 1e-10);
  EXPECT_EQ(StudentTQuantile(0.5, 4), 0.0);
  EXPECT_NEAR(StudentTQuantile(0.975, kInf), 1.959963984540054, 1e-14);
}

TEST(StudentT, QuantileInvertsCdf) {
  for (double df : {1.0, 2.0, 3.5, 9.904, 30.0, 250.0})
    for (double p : {1e-6, 0.01, 0.025, 0.3, 0.5, 0.6, 0.95, 0.999}) {
      const double t = StudentTQuantile(p, df);
      EXPECT_NEAR(StudentTCdf(t, df), p, 1e-12 * std::max(1.0, p))
          << "p = " << p << ", df = " << df;
      EXPECT_NEAR(StudentTQuantile(1 - p, df), -t, 1e-10 * std::max(1.0, std::fabs(t)));
    }
  EXPECT_THROW(StudentTQuantile(0, 3), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(1, 3), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.5, 0), std::invalid_argument);
  EXPECT_TRUE(std::isnan(StudentTQuantile(0.9, std::nan(""))));
}

TEST(Proportion, CloseRatesAreNotSignificant) {
  const ProportionTest r = TwoProportionTest(93, 100, 95, 100, 0.95);
  EXPECT_DOUBLE_EQ(r.p1, 0.93);
  EXPECT_DOUBLE_EQ(r.p2, 0.95);
  EXPECT_NEAR(r.diff, -0.02, 1e-15);
  EXPECT_GT(r.p_value, 0.05);
  EXPECT_LT(r.diff_low, 0.0);  // the interval of the difference straddles 0
  EXPECT_GT(r.diff_high, 0.0);
}

TEST(Proportion, DistantRatesAreSignificant) {
  const ProportionTest r = TwoProportionTest(80, 100, 95, 100, 0.95);
  EXPECT_LT(r.p_value, 0.01);
  EXPECT_LT(r.z, 0.0);  // the sign says which side is worse
  EXPECT_LT(r.diff_high, 0.0);
}

// By hand: pooled 175/200 = 0.875, se = sqrt(0.875 · 0.125 · 0.02), z = −0.15 / se; the p-value
// 2 Φ(−|z|) by scipy norm.sf, which agrees with scipy chi2_contingency(correction=False) to 2e-15.
TEST(Proportion, ZAndPValueMatchReference) {
  const ProportionTest r = TwoProportionTest(80, 100, 95, 100, 0.95);
  EXPECT_NEAR(r.z, -3.2071349029490905, 1e-9);
  EXPECT_NEAR(r.p_value, 0.0013406411172294875, 1e-9);
  const ProportionTest s = TwoProportionTest(93, 100, 95, 100, 0.95);
  EXPECT_NEAR(s.z, -0.59549133417541067, 1e-9);
  EXPECT_NEAR(s.p_value, 0.55151509001187549, 1e-9);
}

// Newcombe (1998), Stat. Med. 17:873, Table II example: 56/70 vs 48/80, method 10 gives
// 0.0524 to 0.3339; the 1e-9 values are the same formula in double precision (python3).
TEST(Proportion, NewcombeIntervalMatchesPaper) {
  const ProportionTest r = TwoProportionTest(56, 70, 48, 80, 0.95);
  EXPECT_NEAR(r.diff, 0.2, 1e-15);
  EXPECT_NEAR(r.diff_low, 0.0524, 5e-5);
  EXPECT_NEAR(r.diff_high, 0.3339, 5e-5);
  EXPECT_NEAR(r.diff_low, 0.052431472402, 1e-9);
  EXPECT_NEAR(r.diff_high, 0.333872654037, 1e-9);
  EXPECT_NEAR(r.z, 2.6501719512585336, 1e-9);  // scipy, as above
  EXPECT_NEAR(r.p_value, 0.0080450813681965608, 1e-9);
  EXPECT_EQ(r.ci1.low, WilsonInterval(56, 70, 0.95).low);
  EXPECT_EQ(r.ci2.high, WilsonInterval(48, 80, 0.95).high);
}

TEST(Proportion, NoTrialsGivesNaN) {
  const ProportionTest r = TwoProportionTest(0, 0, 5, 10, 0.95);
  EXPECT_TRUE(std::isnan(r.p1));
  EXPECT_TRUE(std::isnan(r.ci1.low));
  EXPECT_DOUBLE_EQ(r.p2, 0.5);  // the side that has trials still has its rate
  EXPECT_FALSE(std::isnan(r.ci2.low));
  EXPECT_TRUE(std::isnan(r.diff));
  EXPECT_TRUE(std::isnan(r.z));
  EXPECT_TRUE(std::isnan(r.p_value));
  EXPECT_TRUE(std::isnan(r.diff_low));
  EXPECT_TRUE(std::isnan(TwoProportionTest(0, 0, 0, 0, 0.95).p_value));
}

TEST(Proportion, ZeroPooledVarianceIsNotSignificant) {
  for (const ProportionTest& r :
       {TwoProportionTest(0, 100, 0, 100, 0.95), TwoProportionTest(100, 100, 50, 50, 0.95)}) {
    EXPECT_EQ(r.z, 0.0);
    EXPECT_EQ(r.p_value, 1.0);
    EXPECT_EQ(r.diff, 0.0);
    EXPECT_LT(r.diff_low, 0.0);  // Wilson never collapses, so neither does the difference
    EXPECT_GT(r.diff_high, 0.0);
  }
}

TEST(Proportion, RejectsBadArguments) {
  EXPECT_THROW(TwoProportionTest(101, 100, 5, 10, 0.95), std::invalid_argument);
  EXPECT_THROW(TwoProportionTest(5, 10, -1, 10, 0.95), std::invalid_argument);
  EXPECT_THROW(TwoProportionTest(5, 10, 1, -1, 0.95), std::invalid_argument);
  EXPECT_THROW(TwoProportionTest(5, 10, 5, 10, 0.0), std::invalid_argument);
  EXPECT_THROW(TwoProportionTest(5, 10, 5, 10, 1.0), std::invalid_argument);
}

// Wikipedia, "Welch's t-test", Examples, the first pair of samples (t = −2.46, df ≈ 24.99,
// p = 0.021); full precision by scipy stats.ttest_ind(a, b, equal_var=False), the interval by
// diff ± t.ppf(0.975, df) · se.
TEST(Welch, TextbookExampleMatchesReference) {
  const std::vector<double> a = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> b = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const MeanTest r = WelchTest(a, b, 0.95);
  EXPECT_NEAR(r.diff, -2.1666666666666679, 1e-12);
  EXPECT_NEAR(r.t, -2.455356398286006, 1e-10);
  EXPECT_NEAR(r.df, 24.988529290231416, 1e-10);
  EXPECT_NEAR(r.p_value, 0.021378001462866985, 1e-10);
  EXPECT_NEAR(r.diff_low, -3.9840962671409264, 1e-9);
  EXPECT_NEAR(r.diff_high, -0.34923706619240935, 1e-9);
}

// Wikipedia's second example: unequal sizes and variances (t = −1.57, df ≈ 9.90, p = 0.149);
// scipy as above.
TEST(Welch, UnequalSizesMatchReference) {
  const std::vector<double> a = {17.2, 20.9, 22.6, 18.1, 21.7, 21.4, 23.5, 24.2, 14.7, 21.8};
  const std::vector<double> b = {21.5, 22.8, 21.0, 23.0, 21.6, 23.6, 22.5, 20.7, 23.4, 21.8,
                                 20.7, 21.7, 21.5, 22.5, 23.6, 21.5, 22.5, 23.5, 21.5, 21.8};
  const MeanTest r = WelchTest(a, b, 0.95);
  EXPECT_NEAR(r.t, -1.5654335235985037, 1e-10);
  EXPECT_NEAR(r.df, 9.9047412486508311, 1e-10);
  EXPECT_NEAR(r.p_value, 0.14884169660532834, 1e-10);
  EXPECT_LT(r.diff_low, 0.0);  // not significant at 5 %: the interval straddles 0
  EXPECT_GT(r.diff_high, 0.0);
}

// The interval's coverage, by simulation: normal samples of unequal sizes and variances with a
// true difference of 1.5; the 95 % interval must contain it in ~95 % of 4000 draws (binomial
// standard error 0.0034, the bounds are ±4.4 of them).
TEST(Welch, IntervalCoversTrueDifference) {
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> ga(11.5, 2.0), gb(10.0, 0.5);
  int covered = 0;
  constexpr int kDraws = 4000;
  for (int i = 0; i < kDraws; ++i) {
    std::vector<double> a(6), b(15);
    for (double& v : a) v = ga(rng);
    for (double& v : b) v = gb(rng);
    const MeanTest r = WelchTest(a, b, 0.95);
    ASSERT_LE(r.diff_low, r.diff);
    ASSERT_GE(r.diff_high, r.diff);
    covered += r.diff_low <= 1.5 && 1.5 <= r.diff_high;
  }
  const double coverage = static_cast<double>(covered) / kDraws;
  EXPECT_GT(coverage, 0.935);
  EXPECT_LT(coverage, 0.965);
}

TEST(Welch, FewerThanTwoSamplesGivesNaN) {
  const MeanTest r = WelchTest({1.0}, {1.0, 2.0, 3.0}, 0.95);
  EXPECT_DOUBLE_EQ(r.mean1, 1.0);
  EXPECT_DOUBLE_EQ(r.mean2, 2.0);
  EXPECT_DOUBLE_EQ(r.diff, -1.0);
  EXPECT_TRUE(std::isnan(r.t));
  EXPECT_TRUE(std::isnan(r.df));
  EXPECT_TRUE(std::isnan(r.p_value));
  EXPECT_TRUE(std::isnan(r.diff_low));
  EXPECT_TRUE(std::isnan(r.diff_high));
  const MeanTest e = WelchTest({}, {1.0, 2.0}, 0.95);
  EXPECT_TRUE(std::isnan(e.mean1));
  EXPECT_TRUE(std::isnan(e.diff));
  EXPECT_TRUE(std::isnan(e.p_value));
}

TEST(Welch, ZeroVariances) {
  const MeanTest same = WelchTest({2.0, 2.0, 2.0}, {2.0, 2.0}, 0.95);
  EXPECT_EQ(same.t, 0.0);
  EXPECT_EQ(same.p_value, 1.0);
  EXPECT_EQ(same.diff_low, 0.0);
  EXPECT_EQ(same.diff_high, 0.0);
  EXPECT_TRUE(std::isnan(same.df));
  const MeanTest lower = WelchTest({1.0, 1.0}, {3.0, 3.0, 3.0}, 0.95);
  EXPECT_EQ(lower.t, -kInf);
  EXPECT_EQ(lower.p_value, 0.0);
  EXPECT_EQ(lower.diff_low, -2.0);
  EXPECT_EQ(lower.diff_high, -2.0);
  EXPECT_EQ(WelchTest({4.0, 4.0}, {3.0, 3.0}, 0.95).t, kInf);
  // one side without spread: df is the other side's n − 1, and t is the one-sample t
  const MeanTest one = WelchTest({0.0, 0.0, 0.0}, {1.0, 2.0, 3.0}, 0.95);
  EXPECT_NEAR(one.df, 2.0, 1e-12);
  EXPECT_NEAR(one.t, -2.0 / (1.0 / std::sqrt(3.0)), 1e-12);
}

TEST(Welch, NaNSampleAndBadConfidence) {
  const MeanTest r = WelchTest({1.0, std::nan("")}, {1.0, 2.0}, 0.95);
  EXPECT_TRUE(std::isnan(r.diff));
  EXPECT_TRUE(std::isnan(r.t));
  EXPECT_TRUE(std::isnan(r.p_value));
  EXPECT_TRUE(std::isnan(r.diff_low));
  EXPECT_THROW(WelchTest({1.0, 2.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(WelchTest({1.0, 2.0}, {1.0, 2.0}, -0.5), std::invalid_argument);
}

TEST(Tolerance, AbsoluteOnly) {
  const Tolerance tol{.abs = 0.25};              // binary fractions, so the boundary is exact
  EXPECT_TRUE(WithinTolerance(1.0, 1.25, tol));  // the boundary is within (<=)
  EXPECT_TRUE(WithinTolerance(1.0, 0.75, tol));
  EXPECT_FALSE(WithinTolerance(1.0, 1.26, tol));
  EXPECT_FALSE(WithinTolerance(100.0, 100.5, tol));  // absolute: the baseline's size is irrelevant
  EXPECT_TRUE(WithinTolerance(0.0, -0.25, tol));
}

TEST(Tolerance, RelativeOnly) {
  const Tolerance tol{.rel = 0.05};
  EXPECT_TRUE(WithinTolerance(100.0, 104.0, tol));
  EXPECT_TRUE(WithinTolerance(-100.0, -96.0, tol));  // relative to |baseline|
  EXPECT_FALSE(WithinTolerance(100.0, 106.0, tol));
  EXPECT_FALSE(WithinTolerance(0.0, 1e-12, tol));  // a baseline of 0 allows nothing but 0
  EXPECT_TRUE(WithinTolerance(0.0, 0.0, tol));
  EXPECT_FALSE(WithinTolerance(1.0, 1.0 + 1e-12, Tolerance{}));  // no tolerance: exact only
}

TEST(Tolerance, LargerAllowanceWins) {
  const Tolerance tol{.abs = 0.5, .rel = 0.1};
  EXPECT_TRUE(WithinTolerance(1.0, 1.4, tol));  // abs 0.5 beats rel 0.1
  EXPECT_FALSE(WithinTolerance(1.0, 1.6, tol));
  EXPECT_TRUE(WithinTolerance(100.0, 109.0, tol));  // rel 10 beats abs 0.5
  EXPECT_FALSE(WithinTolerance(100.0, 111.0, tol));
}

TEST(Tolerance, NaNAndInfinity) {
  const Tolerance tol{.abs = 1, .rel = 1};
  EXPECT_TRUE(WithinTolerance(kNaN, kNaN, tol));  // both unmeasured: unchanged
  EXPECT_FALSE(WithinTolerance(kNaN, 1.0, tol));  // a metric that disappears or appears
  EXPECT_FALSE(WithinTolerance(1.0, kNaN, tol));
  EXPECT_TRUE(WithinTolerance(kInf, kInf, tol));
  EXPECT_FALSE(WithinTolerance(kInf, 5.0, tol));  // rel · |inf| must not let 5 through
  EXPECT_FALSE(WithinTolerance(-kInf, kInf, tol));
  EXPECT_THROW(WithinTolerance(1, 1, Tolerance{.abs = -1}), std::invalid_argument);
  EXPECT_THROW(WithinTolerance(1, 1, Tolerance{.rel = kNaN}), std::invalid_argument);
}

}  // namespace
// A baseline keeps mean, std and n: the test from those is the test from the samples.
TEST(Welch, FromSummaryEqualsFromSamples) {
  const std::vector<double> a = {0.61, 0.58, 0.66, 0.59, 0.63, 0.60}, b = {0.55, 0.57, 0.52, 0.58};
  const MeanTest s = WelchTest(a, b, 0.95);
  const MeanTest f = WelchTestFromSummary({Mean(a), StdDev(a), 6}, {Mean(b), StdDev(b), 4}, 0.95);
  EXPECT_DOUBLE_EQ(f.t, s.t);
  EXPECT_DOUBLE_EQ(f.df, s.df);
  EXPECT_DOUBLE_EQ(f.p_value, s.p_value);
  EXPECT_DOUBLE_EQ(f.diff_low, s.diff_low);
  EXPECT_TRUE(std::isnan(WelchTestFromSummary({0.5, kNaN, 1}, {0.4, 0.1, 9}, 0.95).p_value));
}

}  // namespace solobench::metrics

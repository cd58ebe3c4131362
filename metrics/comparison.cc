#include "metrics/comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace solobench::metrics {

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

namespace {

// The continued fraction of I_x(a, b) (Numerical Recipes' betacf), by the modified Lentz method:
// each convergent is built as a product of ratios C_m D_m, and a denominator that reaches 0 is
// nudged to kTiny instead of dividing by it. It converges quickly for x < (a + 1) / (a + b + 2),
// in O(sqrt(max(a, b))) terms; the caller makes sure x is on that side.
double BetaContinuedFraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300, kEps = 1e-16;
  constexpr int kMaxTerms = 100000;  // enough for a, b up to ~1e9; the degrees of freedom here
                                     // are at most the number of repeats
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= kMaxTerms; ++m) {
    const double m2 = 2.0 * m;
    // the even term d_{2m}
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    h *= d * c;
    // the odd term d_{2m+1}
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < kEps) break;
  }
  return h;
}

// I_x(a, b) given both x and y = 1 − x, so that a caller who knows 1 − x more exactly than the
// rounded x can say so (StudentTCdf: x = df / (df + t²) rounds towards 1 for a small t, while
// y = t² / (df + t²) keeps every digit). Arguments already checked.
double IncompleteBeta(double x, double y, double a, double b) {
  if (x == 0) return 0;
  if (y == 0) return 1;
  // x^a y^b / B(a, b), in logs so that large a, b do not overflow
  const double log_front =
      a * std::log(x) + b * std::log(y) - std::lgamma(a) - std::lgamma(b) + std::lgamma(a + b);
  const double front = std::exp(log_front);
  if (x < (a + 1) / (a + b + 2)) return front * BetaContinuedFraction(x, a, b) / a;
  // the other side converges slowly: evaluate 1 − I_y(b, a) there instead. I is not small on
  // this side (for Student's b = 1/2 it stays above ~0.08), so the subtraction costs about a digit
  // at most
  return 1 - front * BetaContinuedFraction(y, b, a) / b;
}

}  // namespace

double RegularizedIncompleteBeta(double x, double a, double b) {
  if (std::isnan(x) || std::isnan(a) || std::isnan(b)) return kNaN;
  if (!(x >= 0 && x <= 1))
    throw std::invalid_argument("RegularizedIncompleteBeta: x must be in [0, 1]");
  if (!(a > 0 && b > 0))
    throw std::invalid_argument("RegularizedIncompleteBeta: a and b must be > 0");
  return IncompleteBeta(x, 1 - x, a, b);
}

double StudentTCdf(double t, double df) {
  if (std::isnan(t) || std::isnan(df)) return kNaN;
  if (!(df > 0)) throw std::invalid_argument("StudentTCdf: df must be > 0");
  if (std::isinf(df)) return NormalCdf(t);
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(T < −|t|) = I_x(df/2, 1/2) / 2 with x = df / (df + t²), 1 − x = t² / (df + t²) passed
  // exactly. In the lower tail it comes straight from the continued fraction, at full relative
  // accuracy (a regression p-value of 1e-12 is still 1e-12); near the centre it is 1/2 minus a
  // small term that keeps the digits of a tiny t. The upper tail is 1 − that: absolute accuracy.
  const double t2 = t * t;
  const double tail = 0.5 * IncompleteBeta(df / (df + t2), t2 / (df + t2), df / 2, 0.5);
  return t > 0 ? 1 - tail : tail;
}

double StudentTQuantile(double p, double df) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("StudentTQuantile: p must be in (0, 1)");
  if (std::isnan(df)) return kNaN;
  if (!(df > 0)) throw std::invalid_argument("StudentTQuantile: df must be > 0");
  if (std::isinf(df)) return NormalQuantile(p);
  if (p == 0.5) return 0;
  // the upper half by symmetry (1 − p is exact for p >= 1/2), so the bisection below only ever
  // compares against the lower tail, which StudentTCdf gives at full relative accuracy
  if (p > 0.5) return -StudentTQuantile(1 - p, df);
  // bracket the root in [lo, hi] <= 0, doubling outwards: df = 1 and p = 1e-10 is t ≈ −3e9
  double lo = -1, hi = 0;
  while (StudentTCdf(lo, df) > p) {
    hi = lo;
    lo *= 2;
  }
  // bisect to ~1e-15 relative; the CDF is monotonic, so this cannot fail to converge
  for (int i = 0; i < 4000 && hi - lo > 4e-16 * std::fabs(lo); ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (StudentTCdf(mid, df) > p ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

ProportionTest TwoProportionTest(long k1, long n1, long k2, long n2, double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("TwoProportionTest: confidence must be in (0, 1)");
  for (auto [k, n] : {std::pair{k1, n1}, std::pair{k2, n2}})
    if (n < 0 || k < 0 || k > n)
      throw std::invalid_argument("TwoProportionTest: expected 0 <= k <= n, got k = " +
                                  std::to_string(k) + ", n = " + std::to_string(n));
  ProportionTest r;
  r.ci1 = WilsonInterval(k1, n1, confidence);
  r.ci2 = WilsonInterval(k2, n2, confidence);
  if (n1 > 0) r.p1 = static_cast<double>(k1) / static_cast<double>(n1);
  if (n2 > 0) r.p2 = static_cast<double>(k2) / static_cast<double>(n2);
  if (n1 == 0 || n2 == 0) return r;  // one side has no trials: nothing to compare
  r.diff = r.p1 - r.p2;
  const long k = k1 + k2, n = n1 + n2;
  if (k == 0 || k == n) {
    // pooled variance 0: every trial on both sides had the same outcome, so the rates are equal
    // and nothing argues against the null
    r.z = 0;
    r.p_value = 1;
  } else {
    const double pooled = static_cast<double>(k) / static_cast<double>(n);
    const double se = std::sqrt(pooled * (1 - pooled) *
                                (1 / static_cast<double>(n1) + 1 / static_cast<double>(n2)));
    r.z = r.diff / se;
    r.p_value = std::erfc(std::fabs(r.z) / std::sqrt(2.0));  // 2 Φ(−|z|)
  }
  // Newcombe's hybrid score interval: each side's Wilson distance from its rate, combined in
  // quadrature, the lower bound from p1's lower and p2's upper distance and vice versa
  r.diff_low = r.diff - std::hypot(r.p1 - r.ci1.low, r.ci2.high - r.p2);
  r.diff_high = r.diff + std::hypot(r.ci1.high - r.p1, r.p2 - r.ci2.low);
  return r;
}

MeanTest WelchTest(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("WelchTest: confidence must be in (0, 1)");
  return WelchTestFromSummary(
      {Mean(a), a.size() < 2 ? kNaN : StdDev(a), static_cast<long>(a.size())},
      {Mean(b), b.size() < 2 ? kNaN : StdDev(b), static_cast<long>(b.size())}, confidence);
}

MeanTest WelchTestFromSummary(const SampleSummary& a, const SampleSummary& b, double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("WelchTest: confidence must be in (0, 1)");
  MeanTest r;
  r.mean1 = a.n > 0 ? a.mean : kNaN;
  r.mean2 = b.n > 0 ? b.mean : kNaN;
  r.diff = r.mean1 - r.mean2;  // NaN when either side is empty
  if (a.n < 2 || b.n < 2) return r;
  const double n1 = static_cast<double>(a.n), n2 = static_cast<double>(b.n);
  const double v1 = a.std * a.std / n1, v2 = b.std * b.std / n2;  // squared standard errors
  const double v = v1 + v2;
  if (std::isnan(v) || std::isnan(r.diff)) {
    r.diff = r.t = r.df = r.p_value = r.diff_low = r.diff_high = kNaN;
    return r;
  }
  if (v == 0) {
    // no spread on either side: the observed means are the means, exactly
    r.t = r.diff == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), r.diff);
    r.p_value = r.diff == 0 ? 1.0 : 0.0;
    r.diff_low = r.diff_high = r.diff;
    return r;
  }
  const double se = std::sqrt(v);
  r.t = r.diff / se;
  // Welch–Satterthwaite, with the variances as fractions of their sum so that tiny variances
  // do not underflow when squared
  const double f1 = v1 / v, f2 = v2 / v;
  r.df = 1 / (f1 * f1 / (n1 - 1) + f2 * f2 / (n2 - 1));
  r.p_value = 2 * StudentTCdf(-std::fabs(r.t), r.df);  // the lower tail is the accurate one
  const double q = StudentTQuantile(1 - (1 - confidence) / 2, r.df);
  r.diff_low = r.diff - q * se;
  r.diff_high = r.diff + q * se;
  return r;
}

bool WithinTolerance(double baseline, double value, const Tolerance& tol) {
  if (!(tol.abs >= 0 && tol.rel >= 0))
    throw std::invalid_argument("WithinTolerance: tolerances must be >= 0");
  if (std::isnan(baseline) || std::isnan(value)) return std::isnan(baseline) && std::isnan(value);
  if (value == baseline) return true;
  // an infinite side that is not equal is never within: rel · |inf| would let anything through
  if (std::isinf(baseline) || std::isinf(value)) return false;
  return std::fabs(value - baseline) <= std::max(tol.abs, tol.rel * std::fabs(baseline));
}

}  // namespace solobench::metrics

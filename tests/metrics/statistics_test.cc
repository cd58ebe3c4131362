#include "metrics/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace solobench::metrics {
namespace {

TEST(Statistics, KnownValues) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Mean(x), 5.0);
  EXPECT_NEAR(StdDev(x), std::sqrt(32.0 / 7.0), 1e-12);  // sample std, n − 1
  EXPECT_DOUBLE_EQ(Median(x), 4.5);
  EXPECT_DOUBLE_EQ(Min(x), 2);
  EXPECT_DOUBLE_EQ(Max(x), 9);
}

TEST(Statistics, QuantileInterpolatesLikeNumpy) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Quantile(x, 0.0), 1);
  EXPECT_DOUBLE_EQ(Quantile(x, 1.0), 4);
  EXPECT_DOUBLE_EQ(Quantile(x, 0.25), 1.75);  // numpy.quantile([1,2,3,4], 0.25)
  EXPECT_THROW(Quantile(x, 1.5), std::invalid_argument);
}

TEST(Statistics, EmptyAndSingle) {
  EXPECT_TRUE(std::isnan(Mean({})));
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_EQ(StdDev({3.0}), 0.0);
}

}  // namespace
TEST(Statistics, NormalQuantileKnownValues) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.995), 2.5758293035489004, 1e-13);
  EXPECT_NEAR(NormalQuantile(1e-6), -4.753424308822899, 1e-11);  // the lower tail branch
  EXPECT_THROW(NormalQuantile(0), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(1), std::invalid_argument);
}

// Wilson's score interval, by hand: p = 7/10, z = 1.96: centre (0.7 + 0.19207) / 1.38415,
// half 1.96 sqrt(0.021 + 0.0096) / 1.38415.
TEST(Statistics, WilsonInterval) {
  const RateInterval i = WilsonInterval(7, 10, 0.95);
  EXPECT_NEAR(i.low, 0.396778, 1e-6);
  EXPECT_NEAR(i.high, 0.892209, 1e-6);
  EXPECT_EQ(WilsonInterval(0, 5, 0.95).low, 0.0);
  EXPECT_EQ(WilsonInterval(5, 5, 0.95).high, 1.0);
  EXPECT_TRUE(std::isnan(WilsonInterval(0, 0, 0.95).low));
  EXPECT_THROW(WilsonInterval(6, 5, 0.95), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(1, 5, 1.0), std::invalid_argument);
}

TEST(Statistics, CircularMeanAndStd) {
  EXPECT_NEAR(CircularMeanCycle({0.9, 0.1}), 0.0, 1e-12);  // in [0, 1): never 1
  EXPECT_NEAR(CircularMeanCycle({0.2, 0.3}), 0.25, 1e-12);
  EXPECT_NEAR(CircularMeanCycle({0.75}), 0.75, 1e-12);
  EXPECT_NEAR(CircularStdCycle({0.25, 0.25, 0.25}), 0.0, 1e-7);
  // two phases 0.1 apart: R = cos(0.1π), std = sqrt(−2 ln R) / 2π
  EXPECT_NEAR(CircularStdCycle({0.0, 0.1}),
              std::sqrt(-2 * std::log(std::cos(0.1 * M_PI))) / (2 * M_PI), 1e-12);
  EXPECT_TRUE(std::isnan(CircularStdCycle({0.5})));
  EXPECT_TRUE(std::isnan(CircularMeanCycle({})));
}

}  // namespace solobench::metrics

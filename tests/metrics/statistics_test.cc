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
}  // namespace solobench::metrics
